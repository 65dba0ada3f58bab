find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(facedrive_engine_tests
  heat_geodesics_test.cpp
  mesh_check_test.cpp
  obj_reader_test.cpp
)
target_link_libraries(facedrive_engine_tests PRIVATE fd::engine GTest::gtest GTest::gtest_main)
gtest_discover_tests(facedrive_engine_tests DISCOVERY_TIMEOUT 60)
