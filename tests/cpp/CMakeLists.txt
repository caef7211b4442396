find_package(GTest REQUIRED)
add_executable(dlsm_core_tests
  test_calibration.cpp
  test_gather_sweep.cpp
  test_lattice.cpp
  test_local_strain.cpp
  test_model.cpp
)
target_link_libraries(dlsm_core_tests PRIVATE dlsm_core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(dlsm_core_tests)

# cross_build_bits: the same scenes, run by the engine built for this machine (-march=native)
# and by a generic x86-64 build of it, must give the same bits (build_fingerprint.cpp).
dlsm_core_library(dlsm_core_generic OFF)
add_executable(dlsm_fingerprint build_fingerprint.cpp)
target_link_libraries(dlsm_fingerprint PRIVATE dlsm_core)
add_executable(dlsm_fingerprint_generic build_fingerprint.cpp)
target_link_libraries(dlsm_fingerprint_generic PRIVATE dlsm_core_generic)
add_test(NAME cross_build_bits
         COMMAND ${CMAKE_COMMAND} -DA=$<TARGET_FILE:dlsm_fingerprint>
                 -DB=$<TARGET_FILE:dlsm_fingerprint_generic>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake)
# cross_cpu_libm_bits: the same with glibc's FMA and AVX2 code paths off (glibc.cpu.hwcaps), as
# on a CPU without them; where neither is present, or without glibc, both runs are alike anyway.
add_test(NAME cross_cpu_libm_bits
         COMMAND ${CMAKE_COMMAND} -DA=$<TARGET_FILE:dlsm_fingerprint>
                 -DB=$<TARGET_FILE:dlsm_fingerprint> -DENV_B=GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake)

# no_fused_multiply_add: the engine compiled for this machine holds no fused multiply-add
# instruction (compilers may emit them even under -ffp-contract=off: GCC's vectoriser did in the
# Eigen eigensolver), so paths the fingerprint scenes miss keep the generic build's bits too.
if(CMAKE_OBJDUMP)
  add_test(NAME no_fused_multiply_add
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DLIB=$<TARGET_FILE:dlsm_core>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/no_fma.cmake)
endif()
