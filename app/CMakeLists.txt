add_executable(slamsph slamsph_main.cpp)
target_link_libraries(slamsph PRIVATE slamsph_solver slamsph_warnings CLI11::CLI11 fmt::fmt)
if(TARGET slamsph_verification AND TARGET slamsph_suites)
  target_link_libraries(slamsph PRIVATE slamsph_verification slamsph_suites)
  target_compile_definitions(slamsph PRIVATE SLAMSPH_HAVE_VERIFICATION=1
    SLAMSPH_DEFAULT_RESULTS_DIR="${CMAKE_BINARY_DIR}/results"
    SLAMSPH_DEFAULT_REPORTS_DIR="${CMAKE_SOURCE_DIR}/reports")
endif()
