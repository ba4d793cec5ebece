#!/usr/bin/env bash
# Bit-for-bit comparison of two run files' time series (every /series column): exit 0 when every
# column is equal to the last bit, else h5diff's report of what differs.
#   scripts/compare_series.sh BEFORE.h5 AFTER.h5
set -euo pipefail
h5diff -q "$1" "$2" /series /series && echo "every /series column equal"
