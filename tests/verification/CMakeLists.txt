# Verification tests (Boost.Test): one executable, `verification_tests`, from every .cpp here. The
# main comes from verification_main.cpp (BOOST_TEST_MODULE, shared Boost.Test library).
#
# Registration: every file test_<suite>.cpp holds one Boost test suite named <suite>, and is
# registered with ctest as verification.<suite> (label "verification"), run as
# `verification_tests --run_test=<suite>`. Timeouts: SLAMSPH_VERIFICATION_TIMEOUT_<suite> if set,
# else SLAMSPH_VERIFICATION_TIMEOUT (seconds).
file(GLOB SLAMSPH_VERIFICATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(verification_tests ${SLAMSPH_VERIFICATION_TEST_SOURCES})
target_link_libraries(verification_tests PRIVATE slamsph_suites slamsph_warnings
  Boost::unit_test_framework)
# The imported target defines BOOST_UNIT_TEST_FRAMEWORK_DYN_LINK (Debian's shared library), which
# Boost.Test maps onto BOOST_TEST_DYN_LINK; say it explicitly for every translation unit.
target_compile_definitions(verification_tests PRIVATE
  BOOST_TEST_DYN_LINK
  SLAMSPH_CASES_DIR="${CMAKE_SOURCE_DIR}/verification/cases"
  SLAMSPH_RESULTS_DIR="${CMAKE_BINARY_DIR}/results")

set(SLAMSPH_VERIFICATION_TIMEOUT 300 CACHE STRING "Default ctest timeout of a verification suite [s]")
set(SLAMSPH_VERIFICATION_TIMEOUT_kernel_normalisation 120)  # Release: 0.3 s; Debug: 2 s
set(SLAMSPH_VERIFICATION_TIMEOUT_derivative_convergence 600)  # Release: 3-8 s; Debug: ~65 s

file(GLOB SLAMSPH_VERIFICATION_TEST_SUITES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SLAMSPH_VERIFICATION_TEST_SUITES})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^test_" "" suite ${stem})
  set(timeout ${SLAMSPH_VERIFICATION_TIMEOUT})
  if(DEFINED SLAMSPH_VERIFICATION_TIMEOUT_${suite})
    set(timeout ${SLAMSPH_VERIFICATION_TIMEOUT_${suite}})
  endif()
  add_test(NAME verification.${suite}
    COMMAND verification_tests --run_test=${suite} --log_level=message --report_level=short)
  set_tests_properties(verification.${suite} PROPERTIES LABELS verification TIMEOUT ${timeout})
endforeach()

# Free fall (test_free_fall.cpp): verification.free_fall is the coarse 20 mm pair of runs (about a
# minute); verification.free_fall_acceptance runs 10 mm against momentum theory (label acceptance).
set_tests_properties(verification.free_fall PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
set_tests_properties(verification.rigid_body PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
add_test(NAME verification.free_fall_acceptance
  COMMAND verification_tests --run_test=free_fall_acceptance --log_level=message --report_level=short)
set_tests_properties(verification.free_fall_acceptance PROPERTIES LABELS acceptance TIMEOUT 3600
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
