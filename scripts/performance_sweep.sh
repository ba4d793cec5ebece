#!/usr/bin/env bash
# The cost of a thesis step by particle count, and of each pass, in one command:
#   scripts/performance_sweep.sh [--wait-load L] [--min-time S] [--out DIR]
# runs bench/bench_scheme (build it first: cmake --build --preset release --target bench_scheme)
# and writes into DIR (default reports/):
#   performance_scaling.csv  one row per (threads, dx) of BM_FullStep: particles, pairs,
#                            particle-steps/s, ns per directed pair per core, memory per particle
#   performance_passes.csv   one row per (pass, threads) at dx = 10 mm (30 k particles)
#   performance_scaling.png  particle-steps/s against particles, log-log, 1 and 2 threads
# Each row carries the code version and the 1-minute load average before and after the run, since
# the machine is shared: with --wait-load L the script first waits (up to 20 min) until the load
# average is below L. Times are wall-clock (Google Benchmark's real time); the main thread's CPU
# time beside them (cpu_ms, and on 1 thread cpu_ns_per_pair) is what a 1-thread measurement is worth
# on a loaded machine, where the wall time also counts the time other processes held the core.
set -euo pipefail
cd "$(dirname "$0")/.."

out=reports
wait_load=""
min_time=0.5
while [[ $# -gt 0 ]]; do
  case "$1" in
    --wait-load) wait_load="$2"; shift 2 ;;
    --min-time) min_time="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--wait-load L] [--min-time S] [--out DIR]" >&2; exit 2 ;;
  esac
done

bench=build/release/bench/bench_scheme
[[ -x "$bench" ]] || { echo "$bench not built (cmake --build --preset release --target bench_scheme)" >&2; exit 2; }
mkdir -p "$out"

load1() { cut -d' ' -f1 /proc/loadavg; }
if [[ -n "$wait_load" ]]; then
  for _ in $(seq 240); do
    awk -v l="$(load1)" -v m="$wait_load" 'BEGIN { exit !(l < m) }' && break
    sleep 5
  done
fi

version="$(git describe --always --dirty 2>/dev/null || echo unknown)"
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
load_before="$(load1)"
OMP_WAIT_POLICY=PASSIVE "$bench" --benchmark_min_time="$min_time" \
  --benchmark_out="$json" --benchmark_out_format=json >&2
load_after="$(load1)"

python3 - "$json" "$out" "$version" "$load_before" "$load_after" <<'EOF'
import csv, json, sys
src, out, version, lb, la = sys.argv[1:]
runs = json.load(open(src))["benchmarks"]
def ns(b):  # per_pair_per_core is in seconds (an inverted rate)
    return b["per_pair_per_core"] * 1e9
def threads(b):  # BM_PresetStep/<preset>/<threads>; the others BM_<pass>/<threads>[/<dx>]
    parts = b["name"].split("/")
    return int(parts[2] if parts[0] == "BM_PresetStep" else parts[1])
def cpu_ns(b):  # the main thread's CPU time per pair: a per-core figure on 1 thread only
    return f'{b["cpu_time"] * 1e6 / b["pairs"]:.2f}' if threads(b) == 1 else ""
tail = {"code_version": version, "load_before": lb, "load_after": la}
with open(f"{out}/performance_scaling.csv", "w", newline="") as f:
    cols = ["threads", "dx_mm", "particles", "pairs", "neighbours", "step_ms", "cpu_ms",
            "particle_steps_per_s", "ns_per_pair_per_core", "cpu_ns_per_pair", "state_bytes_per_particle",
            "rss_bytes_per_particle"] + list(tail)
    w = csv.DictWriter(f, cols)
    w.writeheader()
    for b in runs:
        parts = b["name"].split("/")
        if parts[0] != "BM_FullStep":
            continue
        w.writerow({"threads": int(parts[1]), "dx_mm": int(parts[2]) / 10, "particles": int(b["particles"]),
                    "pairs": int(b["pairs"]), "neighbours": f'{b["neighbours"]:.2f}',
                    "step_ms": f'{b["real_time"]:.3f}', "cpu_ms": f'{b["cpu_time"]:.3f}',
                    "particle_steps_per_s": f'{b["particle_steps_per_s"]:.4g}',
                    "ns_per_pair_per_core": f"{ns(b):.2f}", "cpu_ns_per_pair": cpu_ns(b),
                    "state_bytes_per_particle": f'{b["state_bytes_per_particle"]:.0f}',
                    "rss_bytes_per_particle": f'{b["rss_bytes_per_particle"]:.0f}', **tail})
with open(f"{out}/performance_passes.csv", "w", newline="") as f:
    cols = ["pass", "threads", "particles", "ms", "cpu_ms", "ns_per_pair_per_core",
            "cpu_ns_per_pair"] + list(tail)
    w = csv.DictWriter(f, cols)
    w.writeheader()
    for b in runs:
        parts = b["name"].split("/")
        name = parts[0].removeprefix("BM_")
        if name == "FullStep" and parts[2] != "100":
            continue
        if name == "PresetStep":  # one row per preset: PresetStep:thesis, :riemann, :delta_plus
            name += ":" + b.get("label", parts[1])
        w.writerow({"pass": name, "threads": threads(b), "particles": int(b["particles"]),
                    "ms": f'{b["real_time"]:.3f}', "cpu_ms": f'{b["cpu_time"]:.3f}',
                    "ns_per_pair_per_core": f"{ns(b):.2f}", "cpu_ns_per_pair": cpu_ns(b), **tail})
EOF

data="$(mktemp)"
trap 'rm -f "$json" "$data"' EXIT
{
  for t in 1 2; do
    awk -F, -v t="$t" 'NR > 1 && $1 == t { print $3, $8 }' "$out/performance_scaling.csv" | sort -n
    printf '\n\n'
  done
  # 1 thread on CPU time: particles / (CPU seconds per step)
  awk -F, 'NR > 1 && $1 == 1 { print $3, $3 / ($7 / 1000) }' "$out/performance_scaling.csv" | sort -n
} >"$data"
gnuplot <<EOF
if (strstrt(' '.GPVAL_TERMINALS.' ', ' pngcairo ') > 0) {
  set terminal pngcairo size 900,720 noenhanced
} else {
  set terminal png size 900,720 noenhanced
}
set output '$out/performance_scaling.png'
set title 'Thesis step on the thesis tank: cost by particle count ($version)'
set xlabel 'particles'
set ylabel 'particle-steps per second'
set logscale xy
set format x '%g'
set format y '%g'
set xrange [5000:700000]
set yrange [1e5:1e7]
set grid
set key top left
plot '$data' index 0 using 1:2 with linespoints lw 2 pt 7 title '1 thread', \
     '$data' index 1 using 1:2 with linespoints lw 2 pt 5 title '2 threads', \
     '$data' index 2 using 1:2 with linespoints lw 1 dt 2 pt 6 title '1 thread, on its CPU time'
EOF
echo "wrote $out/performance_scaling.csv, $out/performance_passes.csv, $out/performance_scaling.png ($version, load $load_before -> $load_after)"
