#!/usr/bin/env bash
# The README's run command: install, build, and run the main job on its default case, the 30 deg
# wedge entering calm water at constant velocity (Zhao & Faltinsen 1993) at dx = 10 mm; then judge
# it and render the Zhao-Faltinsen report's 30 deg section. Prints where the run file and the
# report are.
#   scripts/run-default.sh                 the default case and its report section
#   scripts/run-default.sh CASE [--set ...] any case file, run only (no report)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -gt 0 ]; then
  bash scripts/build.sh --target slamsph
  case_file=$1
  shift
  exec ./build/release/app/slamsph run "$case_file" --out runs "$@"
fi

bash scripts/build.sh --target slamsph --target verification_tests
if [ -z "${SLAMSPH_REFERENCE_PATH:-}" ] && [ -d ../shared/reference/digitised ]; then
  export SLAMSPH_REFERENCE_PATH="$(cd ../shared/reference/digitised && pwd)"
fi
results=build/release/results
run_dir=$results/zhao_faltinsen_runs/acceptance
# The suite's own name and spacing for this run, so that the suite below finds it and reuses it
# (it checks that the resolved options are the same) instead of running it again.
./build/release/app/slamsph run verification/cases/zhao_faltinsen/wedge_30deg.toml \
  --set geometry.dx=0.01 --set scene.name=zf_deadrise_30_dx_10mm --out "$run_dir"
# The Zhao-Faltinsen acceptance suite narrowed to this case: metrics, verdicts, figures. Its exit
# status says whether every verdict passed; the report shows which did not.
status=0
SLAMSPH_ZF_REUSE_RUNS=1 SLAMSPH_ZF_DEADRISES=30 SLAMSPH_ZF_RESOLUTIONS=0.01 \
  OMP_WAIT_POLICY=PASSIVE ./build/release/tests/verification/verification_tests \
  --run_test=zhao_faltinsen_acceptance --log_level=nothing --report_level=short || status=$?
./build/release/app/slamsph report zhao_faltinsen --results "$results" --out reports
echo "run file: $run_dir/zf_deadrise_30_dx_10mm.h5"
echo "report:   reports/zhao_faltinsen.md (and .html)"
exit "$status"
