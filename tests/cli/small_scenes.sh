# Sourced by the CLI tests that run the small tank and wedge (restart.sh, thread_count.sh), with
# slamsph, tank_case and wedge_case set: a scratch folder removed at exit, fail, the bit-for-bit
# comparison of two run files, and the two scenes.
set -uo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OMP_WAIT_POLICY=PASSIVE

# scripts/compare_series.sh also fails on datasets of different lengths (a run that wrote more or
# fewer rows), which h5diff alone lets pass.
compare_group="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/scripts/compare_series.sh"
# same_files A B LABEL WHAT: every series column and every snapshot of B equal to A's, else fail
# "LABEL: GROUP differs from WHAT".
same_files() {
  local out group
  for group in /series /snapshots; do
    out=$(bash "$compare_group" "$1" "$2" "$group" 2>&1) ||
      fail "$3: $group differs from $4: $(tail -3 <<<"$out")"
  done
}

# Small enough for a few seconds a run: the tank 1.2 m wide at dx = 4 cm, the wedge at 3 cm.
tank=("$tank_case" --set geometry.dx=0.04 --set geometry.tank_width=1.2 --set geometry.tank_height=1.0
  --set geometry.water_depth=0.6 --set probes=[] --set run.end_time=0.2
  --set output.snapshot_interval=0.05 --set output.series_every=3)
wedge=("$wedge_case" --set geometry.dx=0.03 --set geometry.tank_width=1.6 --set geometry.tank_height=0.9
  --set run.end_time=0.1 --set output.snapshot_interval=0.01 --set output.series_every=2)
