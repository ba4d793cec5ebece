#!/usr/bin/env bash
# The README's run command: install, build, and run the default case; prints where its output is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target slamsph
case_file=${1:-cases/still_water_tank.toml}
shift || true
./build/release/app/slamsph run "$case_file" --out runs "$@"
