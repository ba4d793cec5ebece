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

# Zhao & Faltinsen wedge benchmark (test_zhao_faltinsen.cpp). verification.zhao_faltinsen above is
# the coarse variant (four dx = 20 mm runs, 30, 20, 35.6 and 15 deg, and one similarity solve per
# deadrise: about 1.5 minutes on 2 lightly shared cores). The acceptance ladder (delta/dx = 1,
# sqrt 2, 2 for the four deadrises: about 5 hours per preset on 2 free cores, 15 deg alone 4.7 h,
# README.md beside the cases) is its own Boost suite, disabled unless named, registered here with
# the label "acceptance" only, so that `ctest -LE acceptance` leaves it out.
set_tests_properties(verification.zhao_faltinsen PROPERTIES TIMEOUT 900
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
add_test(NAME verification.zhao_faltinsen_acceptance
  COMMAND verification_tests --run_test=zhao_faltinsen_acceptance --log_level=message
          --report_level=short)
set_tests_properties(verification.zhao_faltinsen_acceptance PROPERTIES LABELS acceptance
  TIMEOUT 28800 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# The fine acceptance (plan.toml's [fine_ladder]: delta/dx = 2, 2 sqrt 2, 4 at 30 and 20 deg,
# every preset): about 16 hours of runs on 2 free cores made afresh (30 deg about 20 min per
# preset; 20 deg about 5 h per preset, 3 h of it the 1.89 mm run of 837 k particles), so it is
# meant to judge run files kept from earlier runs (SLAMSPH_ZF_REUSE_RUNS=1); the timeout is three
# times that estimate, for a shared machine. Label "acceptance" only.
add_test(NAME verification.zhao_faltinsen_fine_acceptance
  COMMAND verification_tests --run_test=zhao_faltinsen_fine_acceptance --log_level=message
          --report_level=short)
set_tests_properties(verification.zhao_faltinsen_fine_acceptance PROPERTIES LABELS acceptance
  TIMEOUT 172800 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Hydrostatic equilibrium (test_hydrostatic.cpp). verification.hydrostatic above is the default
# variant: a 1.0 m x 0.5 m tank at dx = 20, 14.3, 10 mm for 2 s each (about 3 minutes on 2 free
# cores, budget 4 minutes; measured 14 minutes on a machine shared with two other simulations, so
# the timeout is generous). The acceptance sweep (the thesis tank 2.8 m x 1.0 m at dx = 20, 14.3,
# 10 mm for 2 s: about 20 minutes on 2 free cores) is its own Boost suite, disabled unless named,
# with the label "acceptance" only. Both run the solver on 2 OpenMP threads (run.threads of the
# case files), so ctest -j counts 2 processors for them; waiting threads sleep.
set_tests_properties(verification.hydrostatic PROPERTIES TIMEOUT 1800 PROCESSORS 2
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# The scheme presets on the default variant's runs and tolerances (docs/presets.md): about 4
# minutes each on a shared machine (242 and 256 s measured), which the default run's 15-minute
# budget cannot hold beside verification.hydrostatic, so they carry the acceptance label. Both fail
# some of the thesis scheme's hydrostatic tolerances as measured (docs/presets.md, "Checks"): a
# finding about the presets, reported, not a reason to change the tolerances.
foreach(preset riemann delta_plus)
  add_test(NAME verification.hydrostatic_${preset}
    COMMAND verification_tests --run_test=hydrostatic_${preset} --log_level=message --report_level=short)
  set_tests_properties(verification.hydrostatic_${preset} PROPERTIES LABELS "acceptance;presets"
    TIMEOUT 1800 PROCESSORS 2 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endforeach()
add_test(NAME verification.hydrostatic_acceptance
  COMMAND verification_tests --run_test=hydrostatic_acceptance --log_level=message
          --report_level=short)
set_tests_properties(verification.hydrostatic_acceptance PROPERTIES LABELS acceptance
  TIMEOUT 7200 PROCESSORS 2 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Absorbing layers (test_absorbing_layer.cpp): twelve plane-pulse runs of about 3 000 particles and
# 1 000 steps each on 2 OpenMP threads (run.threads of the plan), about 35 s of CPU in all; 100 s
# of wall time measured on a machine shared with other builds.
set_tests_properties(verification.absorbing_layer PROPERTIES TIMEOUT 900 PROCESSORS 2
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Similarity solution (test_similarity.cpp): verification.similarity is the suite's default run (30
# and 20 deg on the coarse grid: about 4 s); the five deadrises of the report and the grid
# convergence ladder (about a minute) are their own Boost suite, labelled acceptance, so that the
# default run leaves them out, and verification, so that `ctest -L verification` runs every
# similarity check.
set_tests_properties(verification.similarity PROPERTIES TIMEOUT 300)
add_test(NAME verification.similarity_acceptance
  COMMAND verification_tests --run_test=similarity_acceptance --log_level=message --report_level=short)
set_tests_properties(verification.similarity_acceptance PROPERTIES LABELS "acceptance;verification"
  TIMEOUT 1200)

# Stability (test_stability.cpp): verification.stability above is the short part of the matrix
# (every preset on the short cases, and the CFL margin check); verification.stability_acceptance
# runs the whole matrix and the CFL bisection (label acceptance). Both on 2 OpenMP threads.
set_tests_properties(verification.stability PROPERTIES TIMEOUT 900 PROCESSORS 2
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
add_test(NAME verification.stability_acceptance
  COMMAND verification_tests --run_test=stability_acceptance --log_level=message --report_level=short)
set_tests_properties(verification.stability_acceptance PROPERTIES LABELS acceptance TIMEOUT 7200
  PROCESSORS 2 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Viscous flow (test_viscous_flow.cpp): Taylor's vortex at n = 64 and 128 (47 and 186 steps) and the
# two-phase penalty patch, about 6 s on 2 free cores (10 s measured on a shared machine).
set_tests_properties(verification.viscous_flow PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
