#!/usr/bin/env bash
# Bit-for-bit comparison of two run files' groups (every /series column by default): exit 0 when
# every dataset of the group is equal to the last bit, else h5diff's report of what differs.
#   scripts/compare_series.sh BEFORE.h5 AFTER.h5 [GROUP (/series)]
# h5diff counts datasets of different lengths as "not comparable" and still exits 0 (HDF5 1.10),
# so a run that took another number of steps would pass: such output is a difference too.
set -uo pipefail
group="${3:-/series}"
out=$(h5diff -c "$1" "$2" "$group" "$group" 2>&1)
rc=$?
if [ "$rc" -ne 0 ] || grep -qi "not comparable" <<<"$out"; then
  printf '%s\n' "$out" | head -40
  echo "the $group datasets differ"
  exit 1
fi
echo "every $group dataset equal"
