#!/usr/bin/env bash
# The README's test command: install, build, and pass every default test with ctest.
# Extra arguments go to ctest (for example: -L verification).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# The long acceptance sweeps and the planted-defect check (rebuilds in a scratch copy) carry labels
# of their own and are left out unless asked for.
if [ $# -eq 0 ]; then set -- -LE 'acceptance|sensitivity'; fi
# Tests run side by side: OpenMP threads that wait sleep instead of spinning on a shared core.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
ctest --preset release -j "$(nproc)" "$@"
