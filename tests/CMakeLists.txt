find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(msa_tests
  spatial_test.cpp
)
target_link_libraries(msa_tests PRIVATE msa::msa GTest::gtest GTest::gtest_main msa_warnings)
gtest_discover_tests(msa_tests DISCOVERY_TIMEOUT 60)
