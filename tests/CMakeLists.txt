# Unit tests: GoogleTest, one executable, every test registered with ctest under the label "unit".
file(GLOB SLAMSPH_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${SLAMSPH_UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE slamsph_solver slamsph_warnings GTest::gtest_main hdf5::hdf5)
target_compile_definitions(unit_tests PRIVATE
  SLAMSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLAMSPH_CLI="$<TARGET_FILE:slamsph>")
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Verification tests (Boost.Test) live in tests/verification and are registered there.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/verification/CMakeLists.txt)
  add_subdirectory(verification)
endif()

# The verification harness's own tests (norms, fits, curves on synthetic data): GoogleTest, "unit".
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/harness/CMakeLists.txt)
  add_subdirectory(harness)
endif()
