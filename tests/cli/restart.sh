#!/usr/bin/env bash
# Checkpoints and restart (issue 17): a run stopped after a checkpoint, by SIGTERM or by kill -9,
# and continued with --restart ends with the series and the particle snapshots of the run that was
# never stopped, to the last bit, for a still tank and a free-falling wedge (after kill -9 the
# restart goes on on 1 thread where the run had 2: tests/cli/thread_count.sh).
# A file that cannot be continued is refused with one line, exit 2, and left as it was.
# Usage: restart.sh SLAMSPH TANK_CASE WEDGE_CASE
slamsph=$1 tank_case=$2 wedge_case=$3
source "$(dirname "$0")/small_scenes.sh"

# A run still writing its file holds HDF5's lock: reading it alongside needs the lock off.
attr() { HDF5_USE_FILE_LOCKING=FALSE h5dump -a "$2" "$1" 2>/dev/null | sed -n 's/^ *(0): //p' | tr -d '"'; }
rows() { HDF5_USE_FILE_LOCKING=FALSE h5dump -H -d /series/time "$1" 2>/dev/null |
  sed -n 's/.*DATASPACE *SIMPLE { ( \([0-9]*\) ).*/\1/p'; }
# Waits until the running file records a checkpoint; flush_seconds = 0 makes every row (and the
# attribute, set just after the checkpoint) reach the file at once.
wait_for_checkpoint() {
  for _ in $(seq 1 1200); do
    [ -n "$(attr "$1" checkpoint_time_s)" ] && return 0
    kill -0 "$2" 2>/dev/null || fail "the run ended before its first checkpoint"
    sleep 0.05
  done
  fail "no checkpoint in $1"
}
# Waits until the running file holds a series row the checkpoint does not.
wait_for_row_beyond_checkpoint() {
  for _ in $(seq 1 1200); do
    local n kept
    n=$(rows "$1") kept=$(attr "$1" /checkpoint/series_rows)
    [ -n "$n" ] && [ -n "$kept" ] && [ "$n" -gt "$kept" ] && return 0
    kill -0 "$2" 2>/dev/null || fail "the run ended with no row beyond its checkpoint"
    sleep 0.02
  done
  fail "no row beyond the checkpoint in $1"
}
same() { same_files "$1" "$2" "$3" "the uninterrupted run"; }

checkpoints=(--set output.checkpoint_interval=0.02 --set output.flush_seconds=0)

# One scene: the reference, then a stop by each signal after a checkpoint and the restart.
check_scene() {
  local label=$1 name=$2; shift 2
  "$slamsph" run "$@" --quiet --threads 2 --out "$work/$label/ref" >/dev/null 2>&1 ||
    fail "$label: the uninterrupted run failed"
  local ref=$work/$label/ref/$name.h5
  for sig in TERM KILL; do
    local out=$work/$label/$sig f=$work/$label/$sig/$name.h5
    "$slamsph" run "$@" "${checkpoints[@]}" --quiet --threads 2 --out "$out" >"$out.log" 2>&1 &
    local pid=$!
    wait_for_checkpoint "$f" "$pid"
    # kill -9 must leave rows beyond the checkpoint for the restart to cut back: wait for one
    # (killing at once had, about one time in thirty, found no row written since the checkpoint).
    [ "$sig" = KILL ] && wait_for_row_beyond_checkpoint "$f" "$pid"
    kill -s "$sig" "$pid"
    wait "$pid" 2>/dev/null
    local rc=$? before
    before=$(rows "$f")
    local want=$([ "$sig" = TERM ] && echo 143 || echo 137)
    [ "$rc" = "$want" ] || { cat "$out.log"; fail "$label SIG$sig: exit $rc, expected $want"; }
    local at kept
    at=$(attr "$f" checkpoint_time_s)
    kept=$(attr "$f" /checkpoint/series_rows)
    # kill -9: rows beyond the checkpoint (every row is flushed), which the restart must cut back;
    # SIGTERM's checkpoint is where it stopped, before the stop's own last row.
    if [ "$sig" = KILL ]; then [ "$before" -gt "$kept" ]; else [ "$before" -ge "$kept" ]; fi ||
      fail "$label SIG$sig: $before rows, the checkpoint holds $kept"
    # The run went on 2 threads; after kill -9 it goes on on 1 (results do not depend on it).
    local threads=()
    [ "$sig" = KILL ] && threads=(--threads 1)
    "$slamsph" run --restart "$f" "${threads[@]}" --quiet >"$out.restart.log" 2>&1 ||
      { cat "$out.restart.log"; fail "$label SIG$sig: the restart failed"; }
    [ "$(attr "$f" status)" = completed ] || fail "$label SIG$sig: status $(attr "$f" status)"
    [ "$(attr "$f" restart_times_s)" = "$at" ] ||
      fail "$label SIG$sig: restart_times_s $(attr "$f" restart_times_s), the checkpoint was at $at"
    same "$ref" "$f" "$label SIG$sig"
    echo "$label SIG$sig: exit $rc with $before rows, $kept at the checkpoint, restarted from t = $at s: series and snapshots equal"
  done
}
check_scene tank still_water_tank "${tank[@]}"
check_scene wedge wedge_free_fall_37.3deg "${wedge[@]}"

# Files that cannot be continued: one line, exit 2, the file unchanged.
refused() {
  local what=$1 text=$2 f=$3
  local sum=none
  [ -f "$f" ] && sum=$(md5sum <"$f")
  "$slamsph" run --restart "$f" --quiet >"$work/r.out" 2>"$work/r.err"
  local rc=$?
  [ "$rc" = 2 ] || { cat "$work/r.err"; fail "$what: exit $rc, expected 2"; }
  [ "$(wc -l <"$work/r.err")" = 1 ] || { cat "$work/r.err"; fail "$what: not one line"; }
  grep -q "$text" "$work/r.err" || { cat "$work/r.err"; fail "$what: no '$text'"; }
  [ "$sum" = none ] || [ "$(md5sum <"$f")" = "$sum" ] || fail "$what: the file changed"
  echo "$what: exit 2: $(cat "$work/r.err")"
}
refused "a completed run" "already completed" "$work/tank/ref/still_water_tank.h5"
out=$work/nockpt
"$slamsph" run "${tank[@]}" --quiet --threads 2 --out "$out" --set output.flush_seconds=0 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do [ "$(rows "$out/still_water_tank.h5")" -gt 3 ] 2>/dev/null && break; sleep 0.05; done
kill -TERM "$pid"; wait "$pid" 2>/dev/null
refused "a run without checkpoints" "no checkpoint to continue from" "$out/still_water_tank.h5"
head -c 4096 "$work/tank/TERM/still_water_tank.h5" >"$work/damaged.h5"
refused "a damaged file" "run file" "$work/damaged.h5"
refused "a missing file" "run file" "$work/absent.h5"
"$slamsph" run --restart "$work/tank/TERM/still_water_tank.h5" --set run.end_time=1 >/dev/null 2>"$work/r.err"
[ $? = 2 ] && grep -q "without a case, --set or --out" "$work/r.err" || fail "--restart with --set: $(cat "$work/r.err")"
echo "all restart checks passed"
