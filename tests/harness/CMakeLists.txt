# The verification harness's own tests (norms, fits, curves, verdicts, wedge theory on synthetic
# data): GoogleTest, label "unit". Suites are named Harness* so that their ctest names cannot clash
# with those of unit_tests.
file(GLOB SLAMSPH_HARNESS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(harness_tests ${SLAMSPH_HARNESS_TEST_SOURCES})
target_link_libraries(harness_tests PRIVATE slamsph_verification slamsph_warnings GTest::gtest_main)
target_compile_definitions(harness_tests PRIVATE SLAMSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(harness_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
