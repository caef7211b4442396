# The engine: plain C++17, no Python, no files, no YAML.
add_library(dlsm_core STATIC
  src/build_target.cpp
  src/calibration.cpp
  src/drying_schedule.cpp
  src/lattice.cpp
  src/bond_network.cpp
  src/local_strain.cpp
  src/restraint.cpp
  src/gather_plan.cpp
  src/model.cpp
  src/stable_step.cpp
)
target_include_directories(dlsm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dlsm_core PUBLIC Eigen3::Eigen)
# -fno-math-errno: sqrt need not set errno, so it compiles to one instruction without a branch;
# results are unchanged (IEEE sqrt is exactly rounded either way). -ffp-contract=off: no fused
# multiply-adds, so the vector lanes and the scalar loops give the same bits on every target.
# -Wno-psabi: the lanes' vector type is internal, never passed across a library boundary.
target_compile_options(dlsm_core PRIVATE -Wall -Wextra -Wno-psabi -O3 -fno-math-errno -ffp-contract=off)
if(DLSM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native DLSM_HAS_MARCH_NATIVE)
  if(DLSM_HAS_MARCH_NATIVE)
    # No -ffast-math: results must not depend on reassociation choices.
    target_compile_options(dlsm_core PRIVATE -march=native)
  endif()
endif()
if(DLSM_OPENMP)
  find_package(OpenMP REQUIRED)
  target_link_libraries(dlsm_core PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(dlsm_core PUBLIC DLSM_HAVE_OPENMP=1)
endif()
