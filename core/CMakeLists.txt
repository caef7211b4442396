# The engine: plain C++17, no Python, no files, no YAML.
# dlsm_core_library(name native): the engine as a static library, tuned for the build machine
# (-march=native) when native is ON. The tests build a second, generic copy (cross_build_bits).
function(dlsm_core_library name native)
  set(DLSM_CORE_SOURCES
    src/build_target.cpp
    src/calibration.cpp
    src/drying_schedule.cpp
    src/lattice.cpp
    src/bond_network.cpp
    src/local_strain.cpp
    src/portable_math.cpp
    src/strain_inverse.cpp
    src/moisture.cpp
    src/moisture_step.cpp
    src/retention_curve.cpp
    src/restraint.cpp
    src/gather_plan.cpp
    src/parameters.cpp
    src/model.cpp
    src/sweep_choice.cpp
    src/integrator.cpp
    src/failure_events.cpp
    src/forces.cpp
    src/diagnostics.cpp
    src/stable_step.cpp
  )
  list(TRANSFORM DLSM_CORE_SOURCES PREPEND ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/)
  add_library(${name} STATIC ${DLSM_CORE_SOURCES})
  # strain_inverse.cpp (A^-1, set-up only) is not auto-vectorised: GCC's vectoriser fuses
  # multiply-adds there despite -ffp-contract=off, which changes the last bits by instruction set.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/src/strain_inverse.cpp
      ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/src/moisture.cpp
      TARGET_DIRECTORY ${name} PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
  endif()
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include)
  # PRIVATE: Eigen is for strain_inverse.cpp and moisture.cpp alone, built with EIGEN_DONT_VECTORIZE; another file
  # instantiating the same Eigen templates vectorised could have the linker keep that copy.
  target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  # -fno-math-errno: sqrt need not set errno, so it compiles to one instruction without a
  # branch; results are unchanged (IEEE sqrt is exactly rounded either way). -ffp-contract=off:
  # no fused multiply-adds, so the vector lanes and the scalar loops give the same bits on every
  # target. -Wno-psabi: the lanes' vector type is internal, never passed across a library boundary.
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-psabi -O3 -fno-math-errno -ffp-contract=off)
  if(native)
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag(-march=native DLSM_HAS_MARCH_NATIVE)
    if(DLSM_HAS_MARCH_NATIVE)
      # No -ffast-math: results must not depend on reassociation choices.
      target_compile_options(${name} PRIVATE -march=native)
    endif()
  endif()
  if(DLSM_OPENMP)
    find_package(OpenMP REQUIRED)
    target_link_libraries(${name} PUBLIC OpenMP::OpenMP_CXX)
    target_compile_definitions(${name} PUBLIC DLSM_HAVE_OPENMP=1)
  endif()
endfunction()

dlsm_core_library(dlsm_core ${DLSM_NATIVE})
