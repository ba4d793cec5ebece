# The verification suites: library code that runs the solver's passes on prepared particle sets
# and returns SuiteResults (verdicts against the case metrics files, figures, tables, notes). It
# is the one part of verification/ that links the solver (verification -> solver, never back).
# Each suite has a folder of its own (plan, measure, judge, figures); common/ holds what they share.
file(GLOB_RECURSE SLAMSPH_SUITES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slamsph_suites STATIC ${SLAMSPH_SUITES_SOURCES})

get_filename_component(SLAMSPH_SUITES_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
target_include_directories(slamsph_suites PUBLIC ${SLAMSPH_SUITES_REPO_ROOT})
target_compile_definitions(slamsph_suites PRIVATE
  SLAMSPH_CASES_DIR="${SLAMSPH_SUITES_REPO_ROOT}/verification/cases")
target_link_libraries(slamsph_suites
  PUBLIC slamsph_solver slamsph_verification
  PRIVATE slamsph_warnings GSL::gsl fmt::fmt toml11::toml11)
