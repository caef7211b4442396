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
