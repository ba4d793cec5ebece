# Unit tests: GoogleTest, one executable, every test registered with ctest under the label "unit".
file(GLOB SLAMSPH_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${SLAMSPH_UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE slamsph_solver slamsph_warnings GTest::gtest_main hdf5::hdf5)
target_compile_definitions(unit_tests PRIVATE
  SLAMSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLAMSPH_CLI="$<TARGET_FILE:slamsph>")
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The fuzz entry on the case reader: the kept corpus and crash inputs replayed (label unit), and
# with SLAMSPH_FUZZ the libFuzzer target itself (tests/fuzz/).
add_subdirectory(fuzz)

# Verification tests (Boost.Test) live in tests/verification and are registered there.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/verification/CMakeLists.txt)
  add_subdirectory(verification)
endif()

# The verification harness's own tests (norms, fits, curves on synthetic data): GoogleTest, "unit".
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/harness/CMakeLists.txt)
  add_subdirectory(harness)
endif()

# The command line on bad input and on a run that goes bad: exit status, a one-line message naming
# the key, nothing written for input errors, a run file marked failed for a diagnosed run.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(SLAMSPH_CLI_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.sh)
set(SLAMSPH_CLI_CASES ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)
set(SLAMSPH_TANK ${CMAKE_SOURCE_DIR}/cases/still_water_tank.toml)
function(slamsph_cli_failure name status text)
  add_test(NAME cli.${name}
           COMMAND ${SLAMSPH_CLI_EXPECT} $<TARGET_FILE:slamsph> ${status} ${text} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "unit;cli" TIMEOUT 300)
endfunction()
slamsph_cli_failure(missing_file 2 "cannot open case file" -- run ${SLAMSPH_CLI_CASES}/absent.toml)
slamsph_cli_failure(syntax_error 2 "TOML syntax error at line 4" -- run ${SLAMSPH_CLI_CASES}/syntax_error.toml)
slamsph_cli_failure(unknown_key 2 "geometry.tank_widht: unknown key" -- run ${SLAMSPH_CLI_CASES}/unknown_key.toml)
slamsph_cli_failure(wrong_type 2 "geometry.dx: expected a number" -- run ${SLAMSPH_CLI_CASES}/wrong_type.toml)
slamsph_cli_failure(depth_exceeds_tank 2 "geometry.water_depth" -- run ${SLAMSPH_CLI_CASES}/deep_water.toml)
slamsph_cli_failure(negative_dx 2 "geometry.dx: expected a positive" -- run ${SLAMSPH_TANK} --set geometry.dx=-0.01)
slamsph_cli_failure(zero_dx 2 "geometry.dx: expected a positive" -- run ${SLAMSPH_TANK} --set geometry.dx=0)
slamsph_cli_failure(unknown_kernel 2 "scheme.kernel: unknown kernel" -- run ${SLAMSPH_TANK} --set scheme.kernel=sextic)
slamsph_cli_failure(unknown_override 2 "scheme.cfll: unknown key" -- run ${SLAMSPH_TANK} --set scheme.cfll=0.2)
slamsph_cli_failure(malformed_override 2 "expected key=value" -- run ${SLAMSPH_TANK} --set scheme.cfl)
# Arrays nested 10 000 deep overflowed toml11's recursive parser (tests/fuzz/crashes/deep_*): refused.
string(REPEAT "[" 10000 SLAMSPH_DEEP_ARRAY)
slamsph_cli_failure(deep_override 2 "nested more than 64 deep" -- run ${SLAMSPH_TANK} --set probes=${SLAMSPH_DEEP_ARRAY})
# A wedge too thin at its top for the spacing (89.9 deg, 0.267 m high: 0.93 mm wide) used to abort
# in the particle builder.
slamsph_cli_failure(steep_wedge 2 "wedge.deadrise_deg: expected a wedge at least 2 dx wide" --
  run ${CMAKE_SOURCE_DIR}/cases/wedge_30deg_constant_velocity.toml --set wedge.deadrise_deg=89.9)
# dx = 10 um in the thesis tank: 2.9e10 particles, some 20 TB; refused before anything is built.
slamsph_cli_failure(spacing_beyond_memory 2 "geometry.dx = 1e-05 m would need about" --
  run ${SLAMSPH_TANK} --set geometry.dx=0.00001)
# An acoustic CFL of 5 on a small tank: the run must stop with a named diagnosis, exit 1, and
# leave a run file that says failed.
slamsph_cli_failure(unstable_cfl 1 "run stopped" --written -- run ${SLAMSPH_TANK}
  --set scheme.cfl=5 --set geometry.dx=0.05 --set geometry.tank_width=1.0
  --set geometry.tank_height=1.0 --set geometry.water_depth=0.5 --set run.end_time=5.0
  --set output.snapshot_interval=0.5 --set probes=[])

# Runs that lose nothing: SIGTERM and SIGINT end a run "interrupted" with every row, kill -9 loses
# at most output.flush_seconds of rows, output that cannot be written fails with one line.
add_test(NAME cli.interruption
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/interruption.sh $<TARGET_FILE:slamsph> ${SLAMSPH_TANK})
set_tests_properties(cli.interruption PROPERTIES LABELS "unit;cli" TIMEOUT 300)

# Checkpoints and restart: a tank and a free-falling wedge stopped after a checkpoint (SIGTERM and
# kill -9) and continued with --restart end bit for bit as the runs that never stopped; files
# that cannot be continued are refused with one line and left as they were.
add_test(NAME cli.restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh $<TARGET_FILE:slamsph> ${SLAMSPH_TANK}
                 ${CMAKE_SOURCE_DIR}/verification/cases/free_fall/wedge_free_fall.toml)
set_tests_properties(cli.restart PROPERTIES LABELS "unit;cli" TIMEOUT 300)

# The same results at any thread count: a tank and a free-falling wedge on 1, 2 and 3 threads
# write the same series and snapshots, bit for bit.
add_test(NAME cli.thread_count
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/thread_count.sh $<TARGET_FILE:slamsph> ${SLAMSPH_TANK}
                 ${CMAKE_SOURCE_DIR}/verification/cases/free_fall/wedge_free_fall.toml)
set_tests_properties(cli.thread_count PROPERTIES LABELS "unit;cli" TIMEOUT 300)

# Output that cannot be written (issue 17): a directory that cannot be made or written (root
# included), one removed mid-run, a full disk at several file-size limits; one line, exit 2, and no
# file that claims more than it holds (tests/cli/unwritable_output.sh; a few seconds of CPU).
add_test(NAME cli.unwritable_output
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/unwritable_output.sh $<TARGET_FILE:slamsph> ${SLAMSPH_TANK})
set_tests_properties(cli.unwritable_output PROPERTIES LABELS "unit;cli" TIMEOUT 300)

# Every case key through -1, 0, NaN, +-inf, 1e308, 1e-308 and a string (issue 16): each run is
# refused with one line (exit 2), runs clean, or stops with a diagnosis; never a crash or a hang.
add_test(NAME cli.extreme_values
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/walk_extreme_values.py
                 $<TARGET_FILE:slamsph> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.extreme_values PROPERTIES LABELS "unit;cli" TIMEOUT 900)

# Smoke runs of the scheme presets (docs/presets.md): each runs the 30 deg constant-velocity wedge
# at dx = 20 mm for 0.02 s after contact (about 5 s on one core) and must complete with a finite,
# positive peak face pressure (tests/cli/preset_smoke.sh).
foreach(preset thesis riemann delta_plus)
  add_test(NAME cli.preset_smoke_${preset}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/preset_smoke.sh $<TARGET_FILE:slamsph>
                   ${CMAKE_SOURCE_DIR}/verification/cases/zhao_faltinsen/wedge_30deg.toml ${preset}
                   --set geometry.dx=0.02 --set run.end_time=0.02)
  set_tests_properties(cli.preset_smoke_${preset} PROPERTIES LABELS "unit;cli" TIMEOUT 300)
endforeach()

# `slamsph compare` on a wedge entry no suite plans (45 deg, V = 2 m/s, a 0.3 m wedge; about 10 s
# on one core): the report, a supplied curve that is the similarity solution itself giving the
# same norms, and bad input refused with one line (tests/cli/compare.sh).
if(TARGET slamsph_suites)
  add_test(NAME cli.compare
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare.sh $<TARGET_FILE:slamsph>
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)
  set_tests_properties(cli.compare PROPERTIES LABELS "unit;cli" TIMEOUT 300)
endif()

# Structure limits of issue 13: no function over 100 lines and no file over 500 under solver/ and
# verification/ (scripts/check_structure.py prints every offender).
add_test(NAME structure.limits COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_structure.py
         ${CMAKE_SOURCE_DIR})
set_tests_properties(structure.limits PROPERTIES LABELS unit TIMEOUT 60)

# Sensitivity of the suites (issue 19): known defects planted one at a time in a scratch copy, each
# of which its suite must catch (tests/sensitivity/plant_defects.sh). It rebuilds the verification
# tests for each of nine defects: 154 s with a warm ccache, 2064 s with an empty one on a machine
# at load 15 (measured), so it has a label of its own, left out of the default run and run by
# .ci/run, and a timeout above the cold measurement.
add_test(NAME sensitivity.planted_defects
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sensitivity/plant_defects.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/sensitivity)
set_tests_properties(sensitivity.planted_defects PROPERTIES LABELS sensitivity TIMEOUT 3600)
