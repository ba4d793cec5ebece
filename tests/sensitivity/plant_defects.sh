#!/usr/bin/env bash
# Sensitivity of the verification suites (issue 19): plants known defects, one at a time, in a
# scratch copy of the source, rebuilds the verification tests there and checks that the suite
# meant to catch each defect fails. The unplanted copy must pass those suites first, and each
# planted edit must change its file, so the check cannot pass by doing nothing.
#   tests/sensitivity/plant_defects.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch/src"
(cd "$src" && git ls-files -z | xargs -0 cp --parents -t "$scratch/src")
cmake -S "$scratch/src" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DSLAMSPH_BENCHMARKS=OFF >/dev/null
build() { cmake --build "$scratch/build" -j "$(nproc)" --target verification_tests >/dev/null; }
suite() {
  "$scratch/build/tests/verification/verification_tests" --run_test="$1" --log_level=nothing \
    --report_level=no >/dev/null 2>&1
}

# name | file | text as it is | text with the defect | the suite that must fail
defects=(
  "corrector position first order|solver/time_integration.cpp|P.x[i] = P.x_n[i] + half * (P.vx_n[i] + P.vx[i]);|P.x[i] = P.x_n[i] + dt * P.vx_n[i];|temporal_order"
  "predictor density a full step|solver/time_integration.cpp|P.rho[i] = P.rho_n[i] + half * P.drho[i];|P.rho[i] = P.rho_n[i] + dt * P.drho[i];|temporal_order"
  "body position first order|solver/rigid_body.cpp|const double wn = fraction < 1.0 ? 0.0 : 0.5, ws = fraction < 1.0 ? 1.0 : 0.5;|const double wn = fraction < 1.0 ? 0.0 : 1.0, ws = fraction < 1.0 ? 1.0 : 0.0;|temporal_order"
  "viscous term doubled along x|solver/terms/momentum.hpp|P.ax[i] = rate(P, i, px, vx);|P.ax[i] = rate(P, i, px, 2.0 * vx);|derivative_convergence"
)

build
suites=$(printf '%s\n' "${defects[@]}" | awk -F'|' '{print $5}' | sort -u)
for s in $suites; do
  if ! suite "$s"; then echo "sensitivity: the unplanted copy fails $s" >&2; exit 1; fi
done

caught=0 missed=0
for d in "${defects[@]}"; do
  IFS='|' read -r name file from to target <<<"$d"
  f="$scratch/src/$file"
  cp "$f" "$f.orig"
  FROM=$from TO=$to perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/' "$f"
  if cmp -s "$f" "$f.orig"; then
    echo "sensitivity: '$name' does not apply: $file no longer holds the line it changes" >&2
    exit 1
  fi
  build
  if suite "$target"; then
    echo "sensitivity: MISSED '$name' ($file): $target still passes"
    missed=$((missed + 1))
  else
    echo "sensitivity: caught '$name' ($file) by $target"
    caught=$((caught + 1))
  fi
  mv "$f.orig" "$f"
  touch "$f"  # newer than the planted build, so that the next build compiles it again
done
build
echo "$caught passed, $missed failed"
[ "$missed" -eq 0 ]
