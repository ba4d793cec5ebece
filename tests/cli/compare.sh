#!/usr/bin/env bash
# `slamsph compare` on a wedge entry that no suite plans (tests/cli/cases/wedge_45deg_2mps.toml:
# 45 deg, V = 2 m/s, a 0.3 m wedge): it measures the run, writes the report, and a supplied curve
# that is the in-house similarity solution itself (written by `slamsph similarity`) gives the same
# relative L2 as the similarity reference, the same points through the same interpolation over
# the same window. A small still tank's probe excess equals the time mean of (p - rho0 g d) /
# (rho0 g H) taken here from the run file's rows by h5dump and awk. A series column against itself
# is at zero error, against 1.1 times itself at 0.1/1.1. Bad input exits 2 with one line naming the
# file and writes nothing.
# usage: compare.sh SLAMSPH CASE_DIR
set -u
cli=$1; cases=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; for f in "$out"/*.txt; do echo "--- $f:"; cat "$f"; done; exit 1; }

"$cli" run "$cases/wedge_45deg_2mps.toml" --out "$out/runs" --threads 1 --quiet \
  >"$out/run.txt" 2>&1 || fail "the run failed"
run="$out/runs/wedge_45deg_2mps.h5"
"$cli" similarity --deadrise 45 --out "$out/sim" >"$out/sim.txt" 2>&1 || fail "similarity failed"

status=0
"$cli" compare "$run" --curve "$out/sim/similarity_45deg.csv" --out "$out/cmp" \
  >"$out/compare.txt" 2>"$out/compare_err.txt" || status=$?
[ "$status" -eq 0 ] || fail "compare exit status $status"
for f in compare.md compare.html compare.results.toml compare_cp_deadrise_45.png; do
  [ -s "$out/cmp/$f" ] || fail "compare wrote no $f"
done
line=$(grep -F 'deadrise_45 (thesis) dx = 10mm (delta/dx' "$out/compare.txt") || fail "no run line"
curve=$(grep -F 'against similarity_45deg.csv' "$out/compare.txt") || fail "no curve line"
l2_ref=$(sed -n 's/.*rel L2 \([0-9.e+-]*\)$/\1/p' <<<"$line")
l2_curve=$(sed -n 's/.*, L2 \([0-9.e+-]*\), Linf.*/\1/p' <<<"$curve")
[ -n "$l2_ref" ] && [ "$l2_ref" = "$l2_curve" ] ||
  fail "rel L2 against the similarity reference ($l2_ref) and against its own curve ($l2_curve) differ"
grep -qF 'similarity_45deg.csv' "$out/cmp/compare.md" || fail "the report does not name the curve"
if grep -q "$out" "$out/cmp/compare.md" "$out/cmp/compare.results.toml"; then
  fail "the report names an absolute path of this machine"
fi

# Bad input: exit 2, one line on stderr with the expected text, no output directory.
expect_error() {
  local text=$1; shift
  local s=0
  "$cli" compare "$@" --out "$out/bad" >"$out/bad_out.txt" 2>"$out/bad_err.txt" || s=$?
  [ "$s" -eq 2 ] || fail "compare $*: exit status $s, expected 2"
  [ "$(grep -c '' "$out/bad_err.txt")" -eq 1 ] || fail "compare $*: expected one line on stderr"
  grep -qF -- "$text" "$out/bad_err.txt" || fail "compare $*: stderr does not say: $text"
  [ ! -e "$out/bad" ] || fail "compare $*: wrote $out/bad"
}
"$cli" run "$cases/wedge_45deg_2mps.toml" --set run.end_time=0.02 --set scene.name='"short"' \
  --out "$out/runs" --threads 1 --quiet >"$out/short.txt" 2>&1 || fail "the short run failed"
expect_error "ends at T = B tan(beta) / (pi V) = 0.04775 s" "$out/runs/short.h5"
# A case file writes end_time to a few digits: 0.047745 s is 3e-5 T short of T = 0.0477465 s,
# within the suite's slack (kWindowEndSlack, 1e-4 T), and is compared.
"$cli" run "$cases/wedge_45deg_2mps.toml" --set run.end_time=0.047745 --set scene.name='"near_t"' \
  --out "$out/runs" --threads 1 --quiet >"$out/near.txt" 2>&1 || fail "the near-T run failed"
"$cli" compare "$out/runs/near_t.h5" --out "$out/near" >"$out/near_compare.txt" 2>&1 ||
  fail "a run ending within 1e-4 T of T was refused: $(cat "$out/near_compare.txt")"
"$cli" run "$cases/wedge_45deg_2mps.toml" --set run.end_time=0.002 --set scene.name='"fall"' \
  --set motion.kind='"free_fall"' --out "$out/runs" --threads 1 --quiet >"$out/fall.txt" 2>&1 ||
  fail "the free-fall run failed"
expect_error 'motion.kind = "free_fall"' "$out/runs/fall.h5"
expect_error "cannot open the file" "$cases/wedge_45deg_2mps.toml"
expect_error "runs of one case at one spacing" "$run" "$run"
printf '# a curve with a bad row\nzeta,Cp\n0.1,2\n0.2,abc\n' >"$out/bad.csv"
expect_error "bad.csv:4: malformed number 'abc'" "$run" --curve "$out/bad.csv"
# A /series column against a supplied time history: the run's own body force (written here at full
# precision) gives norms of exactly 0, and 1.1 times it gives rel L1 = L2 = Linf = 0.1/1.1.
column() { h5dump -m '%.17g' -d "/series/$2" -y -w 0 "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' |
  tr -d ' \n' | tr ',' '\n'; }
{ echo "# the run's own vertical force"; echo "t,F"; paste -d, <(column "$run" time) <(column "$run" body_force_y); } >"$out/own.csv"
{ echo "# 1.1 times it"; echo "t,F"; paste -d' ' <(column "$run" time) <(column "$run" body_force_y) |
  awk '{ printf "%.17g,%.17g\n", $1, 1.1 * $2 }'; } >"$out/scaled.csv"
"$cli" compare "$run" --series body_force_y="$out/own.csv" --series body_force_y="$out/scaled.csv" \
  --out "$out/scmp" >"$out/series.txt" 2>&1 || fail "compare --series failed"
grep -qF 'body_force_y against own.csv: rel L1 0, L2 0, Linf 0 over' "$out/series.txt" ||
  fail "the run's own series is not at zero error"
grep -qF 'body_force_y against scaled.csv: rel L1 0.0909, L2 0.0909, Linf 0.0909 over' "$out/series.txt" ||
  fail "1.1 times the series is not at 0.1/1.1"
[ -s "$out/scmp/compare_series_1.png" ] || fail "no series figure"
expect_error "no /series column 'body_ax'" "$run" --series body_ax="$out/own.csv"
expect_error "expected COLUMN=CURVE.csv" "$run" --series "$out/own.csv"

# The still tank: compare's time mean against the one computed here from the same rows.
"$cli" run "$cases/tank_small_probe.toml" --out "$out/runs" --threads 1 --quiet >"$out/tank.txt" 2>&1 ||
  fail "the tank run failed"
tank="$out/runs/tank_small_probe.h5"
"$cli" compare "$tank" --settle 0.1 --out "$out/tcmp" >"$out/tcompare.txt" 2>&1 || fail "compare (tank) failed"
tline=$(grep -F 'tank_small_probe.h5 (thesis): probe depth_200mm (depth 0.2 m): time-mean excess' \
  "$out/tcompare.txt") || fail "no tank line"
mean_cli=$(sed -n 's/.*time-mean excess \([-+0-9.]*\) %.*/\1/p' <<<"$tline")
# rho0 = 1000 kg/m^3, g = 9.81 m/s^2 (the case's defaults), H = 0.3 m, probe y = 0.1 m: d = 0.2 m.
mean_here=$(paste <(column "$tank" time) <(column "$tank" probe_depth_200mm) |
  awk '$1 >= 0.1 - 1e-12 { s += ($2 - 1000 * 9.81 * 0.2) / (1000 * 9.81 * 0.3); n++ }
       END { if (n) printf "%+.2f", 100 * s / n }')
[ -n "$mean_cli" ] && [ "$mean_cli" = "$mean_here" ] ||
  fail "tank time-mean excess: compare says $mean_cli %, the rows give $mean_here %"
expect_error "not past the settling time 0.5 s" "$tank"
expect_error "no run file given is a wedge run" "$tank" --curve "$out/sim/similarity_45deg.csv"

echo "compare: run line: $line"
echo "compare: tank line: $tline"
echo "compare: curve line: $curve"
