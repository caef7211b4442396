cmake_minimum_required(VERSION 3.18)
project(dlsm LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DLSM_OPENMP "Build the engine with OpenMP" ON)
option(DLSM_NATIVE "Tune for the build machine (-march=native); results stay bitwise equal across thread counts" ON)
option(DLSM_BUILD_TESTS "Build the GoogleTest unit tests of core/" OFF)
option(DLSM_BUILD_PYTHON "Build the pybind11 module" ON)

# Eigen: the system copy first, else the headers shipped by cmeel-eigen on PyPI.
find_package(Eigen3 3.3 CONFIG QUIET)
if(NOT Eigen3_FOUND)
  find_package(Python COMPONENTS Interpreter QUIET)
  if(Python_FOUND)
    execute_process(COMMAND "${Python_EXECUTABLE}" -c "import cmeel; print(cmeel.__path__[0])"
                    OUTPUT_VARIABLE _cmeel_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND "${Python_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])"
                    OUTPUT_VARIABLE _purelib OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    # cmeel packages install next to the `cmeel` module (a build-isolation prefix under pip).
    if(_cmeel_dir)
      get_filename_component(_cmeel_site "${_cmeel_dir}" DIRECTORY)
      list(APPEND CMAKE_PREFIX_PATH "${_cmeel_site}/cmeel.prefix")
    endif()
    list(APPEND CMAKE_PREFIX_PATH "${_purelib}/cmeel.prefix")
  endif()
  find_package(Eigen3 3.3 CONFIG REQUIRED)
endif()

add_subdirectory(core)

if(DLSM_BUILD_PYTHON AND SKBUILD)
  add_subdirectory(bindings)
endif()

if(DLSM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  add_subdirectory(tests/bench)
endif()
