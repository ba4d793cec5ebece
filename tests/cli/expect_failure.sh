#!/usr/bin/env bash
# Runs the slamsph CLI on bad input and checks that it fails the way a user should see it fail:
# the expected exit status, exactly one line on stderr that contains the expected text (the key
# and what was expected), and, for input errors, no run file written.
# usage: expect_failure.sh SLAMSPH EXPECTED_STATUS EXPECTED_TEXT [--written] -- ARGS...
set -u
cli=$1; want_status=$2; want_text=$3; shift 3
want_file=0
if [ "${1:-}" = "--written" ]; then want_file=1; shift; fi
[ "${1:-}" = "--" ] && shift
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Each invocation gets its own output directory; the case files under test live in the source
# tree or are written by the caller into $out/in.
mkdir -p "$out/in"
args=()
for a in "$@"; do args+=("${a//@IN@/$out/in}"); done
status=0
timeout 300 "$cli" "${args[@]}" --out "$out/runs" --quiet >"$out/stdout" 2>"$out/stderr" || status=$?
fail() { echo "FAIL: $*"; echo "--- stderr:"; cat "$out/stderr"; echo "--- stdout:"; cat "$out/stdout"; exit 1; }
[ "$status" -eq "$want_status" ] || fail "exit status $status, expected $want_status"
if [ "$want_file" -eq 0 ]; then
  lines=$(grep -c '' "$out/stderr")
  [ "$lines" -eq 1 ] || fail "expected one line on stderr, got $lines"
  if [ -d "$out/runs" ] && [ -n "$(ls -A "$out/runs")" ]; then fail "files were written: $(ls "$out/runs")"; fi
fi
grep -qF -- "$want_text" "$out/stderr" || fail "stderr does not contain: $want_text"
if [ "$want_file" -eq 1 ]; then
  h5=$(ls "$out"/runs/*.h5 2>/dev/null | head -1)
  [ -n "$h5" ] || fail "no run file written"
  h5dump -a status "$h5" | grep -q '"failed"' || fail "run file status is not failed"
  diagnosis=$(h5dump -a diagnosis "$h5" | grep -E '^\s*\(0\)' | head -1)
  case "$diagnosis" in
    *not_finite*|*density_out_of_bounds*|*particle_escaped*|*time_step_collapse*) ;;
    *) fail "run file diagnosis names no failure: $diagnosis" ;;
  esac
fi
echo "ok: status $status, message: $(head -c 300 "$out/stderr" | tail -n 1)"
