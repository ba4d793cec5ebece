#!/usr/bin/env bash
# A run's results do not depend on the thread count: a still tank and a free-falling wedge (whose
# load moves the body, so a difference in its last bits would change the whole path) run on 1, 2
# and 3 threads write the same series and snapshots, to the last bit. Every pair sum is taken by
# one particle over its own list, and the sums over particles (the body's load, the energy and the
# mass) in fixed blocks (solver/ordered_sum.hpp).
# Usage: thread_count.sh SLAMSPH TANK_CASE WEDGE_CASE
slamsph=$1 tank_case=$2 wedge_case=$3
source "$(dirname "$0")/small_scenes.sh"

check_scene() {
  local label=$1 t name; shift
  for t in 1 2 3; do
    "$slamsph" run "$@" --quiet --threads "$t" --out "$work/$label/$t" >"$work/$label.$t.log" 2>&1 ||
      { cat "$work/$label.$t.log"; fail "$label: the run on $t threads failed"; }
  done
  name=$(basename "$(ls "$work/$label/1/"*.h5)")
  for t in 2 3; do
    same_files "$work/$label/1/$name" "$work/$label/$t/$name" "$label on $t threads" "1 thread's"
  done
  echo "$label: series and snapshots equal on 1, 2 and 3 threads"
}

check_scene tank "${tank[@]}"
check_scene wedge "${wedge[@]}"
echo "PASS"
