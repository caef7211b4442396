# Benchmark probes: built with the C++ tests. ctest runs only their force checks (timings are not
# tests): the probe must compute the model's forces bitwise, or its figures mean nothing.
add_executable(dlsm_sweep_ceiling sweep_ceiling.cpp)
target_link_libraries(dlsm_sweep_ceiling PRIVATE dlsm_core)
# The engine's own flags (core/CMakeLists.txt), so the probe and the engine compile alike.
target_compile_options(dlsm_sweep_ceiling PRIVATE -Wall -Wextra -Wno-psabi -O3 -fno-math-errno
                       -ffp-contract=off)
if(DLSM_NATIVE AND DLSM_HAS_MARCH_NATIVE)
  target_compile_options(dlsm_sweep_ceiling PRIVATE -march=native)
endif()
set(probe_threads 1)
if(DLSM_OPENMP)
  set(probe_threads 2)  # two thread ranges, so the halo and the range split are checked too
endif()
foreach(variant exact lane-major)
  foreach(law central shear)
    set(args --variant ${variant} --steps 1 --threads ${probe_threads})
    if(law STREQUAL "shear")
      list(APPEND args --shear)
    endif()
    add_test(NAME sweep_ceiling_forces_${variant}_${law} COMMAND dlsm_sweep_ceiling ${args})
  endforeach()
endforeach()
