# Benchmark probes: built with the C++ tests, never run by ctest (timings are not tests).
add_executable(dlsm_sweep_ceiling sweep_ceiling.cpp)
target_link_libraries(dlsm_sweep_ceiling PRIVATE dlsm_core)
# The engine's own flags (core/CMakeLists.txt), so the probe and the engine compile alike.
target_compile_options(dlsm_sweep_ceiling PRIVATE -Wall -Wextra -Wno-psabi -O3 -fno-math-errno
                       -ffp-contract=off)
if(DLSM_NATIVE AND DLSM_HAS_MARCH_NATIVE)
  target_compile_options(dlsm_sweep_ceiling PRIVATE -march=native)
endif()
