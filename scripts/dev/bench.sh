#!/usr/bin/env bash
# End-to-end performance of tiltsim: micro-benchmarks (Google Benchmark), wall time of whole runs
# (hyperfine), cost against run length and output rate, sweep throughput on 1 and 2 cores
# (xargs -P), and peak memory (GNU time).
#
# Usage: scripts/dev/bench.sh [--quick] [--no-micro]
#   --quick     shorter: fewer repetitions, and the long runs at 10^6 / 10^7 steps instead of
#               10^7 / 10^8
#   --no-micro  skip the Google Benchmark micro-benchmarks
# Environment: TILTSIM_BENCH_BUILD (build directory, default build-bench),
#              TILTSIM_BENCH_OUT (results directory, default $TILTSIM_BENCH_BUILD/results).
#
# Installs what is missing (scripts/install_deps.sh --bench), builds Release with the
# benchmarks, and writes every raw result (JSON, logs) into the results directory, then prints a
# summary. Timings are only meaningful on an otherwise idle machine: the 1-minute load average is
# printed next to every figure, with a warning when it is above 1.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)

quick=0
micro=1
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    --no-micro) micro=0 ;;
    -h | --help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "bench: unknown argument '$arg' (see --help)" >&2; exit 2 ;;
  esac
done

build=${TILTSIM_BENCH_BUILD:-build-bench}
out=${TILTSIM_BENCH_OUT:-$build/results}

scripts/install_deps.sh --bench
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTILTSIM_BUILD_BENCHMARKS=ON \
  -DTILTSIM_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target tiltsim tiltsim_bench
bin="$root/$build/tiltsim"
mkdir -p "$out"
out=$(cd "$out" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

summary="$out/summary.txt"
: >"$summary"
note() { echo "$*" | tee -a "$summary"; }
load1() { cut -d' ' -f1 /proc/loadavg; }
check_load() {
  local l
  l=$(load1)
  if awk -v l="$l" 'BEGIN { exit !(l > 1.0) }'; then
    echo "bench: warning: 1-minute load average is $l (> 1): timings are unreliable" >&2
  fi
  echo "$l"
}

# Waits (at most 2 min) for the 1-minute load average to fall below 1, which the previous section's
# own processes raise: the sweep timings on 1 and 2 cores are compared with each other.
settle() {
  local i
  for i in $(seq 24); do
    awk -v l="$(load1)" 'BEGIN { exit !(l < 1.0) }' && return 0
    sleep 5
  done
}

# A copy of a shipped scenario in $tmp with its config paths made absolute and the given
# replacements (sed expressions) applied; fails unless each replacement matched.
scenario_copy() {
  local src=$1 dst=$2
  shift 2
  sed -e "s#\.\./configs/#$root/configs/#g" "$src" >"$dst"
  local expr
  for expr in "$@"; do
    local before
    before=$(cat "$dst")
    sed -i -e "$expr" "$dst"
    if [[ "$before" == "$(cat "$dst")" ]]; then
      echo "bench: '$expr' changed nothing in $src" >&2
      exit 1
    fi
  done
  "$bin" validate "$dst" 2>/dev/null || { echo "bench: $dst is not valid" >&2; exit 1; }
}

# hyperfine's mean and standard deviation [ms] of the first command in a JSON export.
mean_ms() {
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"][0]; print("%.2f ms +- %.2f ms (min %.2f ms, %d runs)" % (1e3*r["mean"], 1e3*r["stddev"], 1e3*r["min"], len(r["times"])))' "$1"
}
mean_s() {
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["results"][0]["mean"])' "$1"
}

if [[ $quick -eq 1 ]]; then
  warm=2 runs_fast=10 runs_long=3 runs_sweep=2 runs_batch=3 long_duration=100.0 rss_duration=1000.0
  long_steps="10^6" rss_steps="10^7"
else
  warm=3 runs_fast=30 runs_long=5 runs_sweep=3 runs_batch=10 long_duration=1000.0 rss_duration=10000.0
  long_steps="10^7" rss_steps="10^8"
fi

note "tiltsim bench, $(date -u '+%Y-%m-%d %H:%M UTC'), $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) CPUs"
note "build: $build (Release), binary $bin"

# ---- 1. micro-benchmarks ---------------------------------------------------------------------
if [[ $micro -eq 1 ]]; then
  l=$(check_load)
  "$build/bench/tiltsim_bench" --benchmark_min_time=0.5 \
    --benchmark_out="$out/micro.json" --benchmark_out_format=json | tee "$out/micro.txt"
  note ""
  note "## micro-benchmarks (load $l before; CPU time)"
  python3 - "$out/micro.json" <<'EOF' | tee -a "$summary"
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    name, t, unit = b["name"], b["cpu_time"], b["time_unit"]
    extra = ""
    if "per_step" in b:
        extra = f"  per step {b['per_step'] * 1e9:.1f} ns"
    if "items_per_second" in b and b["name"].startswith("BM_CsvRow"):
        extra = f"  {b['items_per_second']:,.0f} rows/s"
    print(f"{name:40s} {t:10.1f} {unit}{extra}")
EOF
fi

# ---- 2. whole runs (hyperfine, process start included) ---------------------------------------
paper="$root/scenarios/paper_pitch18.yaml"
scenario_copy "$paper" "$tmp/paper_every100.yaml" 's/output: {every: 1}/output: {every: 100}/'
scenario_copy "$root/scenarios/roll_hover.yaml" "$tmp/long.yaml" \
  "s/sim: {dt: 0.001, duration: 8.0, integrator: euler}/sim: {dt: 0.0001, duration: $long_duration, integrator: euler}/" \
  's/output: {every: 10}/output: {every: 10000}/'

note ""
note "## whole runs (hyperfine -N, wall time including process start and YAML loading)"
l=$(check_load)
hyperfine -N --warmup "$warm" --runs "$runs_fast" --export-json "$out/paper_every1.json" \
  "$bin run $paper -o $tmp/paper.csv" >"$out/paper_every1.log"
note "paper mission, 12,001 steps, every step written (5 MB CSV): $(mean_ms "$out/paper_every1.json")  [load $l]"
l=$(check_load)
hyperfine -N --warmup "$warm" --runs "$runs_fast" --export-json "$out/paper_every100.json" \
  "$bin run $tmp/paper_every100.yaml -o $tmp/paper100.csv" >"$out/paper_every100.log"
note "paper mission, 12,001 steps, every 100th written:             $(mean_ms "$out/paper_every100.json")  [load $l]"
l=$(check_load)
hyperfine -N --warmup 1 --runs "$runs_long" --export-json "$out/long.json" \
  "$bin run $tmp/long.yaml -o $tmp/long.csv" >"$out/long.log"
per_step=$(python3 -c "import sys; print(f'{float(sys.argv[1]) / round(float(sys.argv[2]) / 1e-4) * 1e9:.1f}')" \
  "$(mean_s "$out/long.json")" "$long_duration")
note "roll hover, $long_steps steps (dt 1e-4 s), every 10^4th written:  $(mean_ms "$out/long.json"), $per_step ns per step  [load $l]"

# ---- 2b. cost against run length and against output rate -------------------------------------
# Run length: the roll hover at dt 1e-4 s for 10^3 .. 10^6 steps, every 10^4th step written; a
# least-squares line through (steps, wall time) gives the fixed cost (process start, loading, the
# first row) and the cost per step. Output rate: the paper mission with every 1st .. 12,000th step
# written; the line through (rows, wall time) gives the cost per row.
note ""
note "## cost against run length and output rate (hyperfine -N, wall time)"
: >"$tmp/length.dat"
for d in 0.1 1.0 10.0 100.0; do
  scenario_copy "$root/scenarios/roll_hover.yaml" "$tmp/length_$d.yaml" \
    "s/sim: {dt: 0.001, duration: 8.0, integrator: euler}/sim: {dt: 0.0001, duration: $d, integrator: euler}/" \
    's/output: {every: 10}/output: {every: 10000}/'
  hyperfine -N --warmup "$warm" --runs "$runs_fast" --export-json "$out/length_$d.json" \
    "$bin run $tmp/length_$d.yaml -o $tmp/length.csv" >"$out/length_$d.log"
  steps=$(python3 -c "print(round($d / 1e-4))")
  echo "$steps $(mean_s "$out/length_$d.json")" >>"$tmp/length.dat"
  note "roll hover, $steps steps: $(mean_ms "$out/length_$d.json")  [load $(load1)]"
done
: >"$tmp/rate.dat"
for every in 1 10 100 1000 12000; do
  if [[ $every -eq 1 ]]; then
    sed -e "s#\.\./configs/#$root/configs/#g" "$paper" >"$tmp/rate_1.yaml"
  else
    scenario_copy "$paper" "$tmp/rate_$every.yaml" "s/output: {every: 1}/output: {every: $every}/"
  fi
  hyperfine -N --warmup "$warm" --runs "$runs_fast" --export-json "$out/rate_$every.json" \
    "$bin run $tmp/rate_$every.yaml -o $tmp/rate.csv" >"$out/rate_$every.log"
  rows=$(($(wc -l <"$tmp/rate.csv") - 1))
  echo "$rows $(mean_s "$out/rate_$every.json")" >>"$tmp/rate.dat"
  note "paper mission, every $every: $rows rows, $(mean_ms "$out/rate_$every.json")  [load $(load1)]"
done
fit() {  # FILE UNIT: least-squares wall = a + b n over the "n seconds" lines of FILE
  python3 -c '
import sys
pts = [tuple(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
n = len(pts); sx = sum(p[0] for p in pts); sy = sum(p[1] for p in pts)
sxx = sum(p[0] ** 2 for p in pts); sxy = sum(p[0] * p[1] for p in pts)
b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = (sy - b * sx) / n
print(f"fixed {a * 1e3:.2f} ms + {b * 1e9:.1f} ns per {sys.argv[2]}")' "$1" "$2"
}
note "run length fit: $(fit "$tmp/length.dat" step)"
note "output rate fit: $(fit "$tmp/rate.dat" row)"

# ---- 3. a 200-run gain sweep on 1 and on 2 cores ---------------------------------------------
mkdir -p "$tmp/sweep"
: >"$tmp/sweep/list"
for i in $(seq 0 199); do
  kp_x=$(python3 -c "print(4.0 + 0.02 * $i)")
  sed -e "s/^kp_x: .*/kp_x: $kp_x/" "$root/configs/gains.yaml" >"$tmp/sweep/gains_$i.yaml"
  sed -e "s#^vehicle: .*#vehicle: $root/configs/vehicle.yaml#" \
    -e "s#^gains: .*#gains: $tmp/sweep/gains_$i.yaml#" \
    -e 's/output: {every: 1}/output: {every: 100}/' "$paper" >"$tmp/sweep/run_$i.yaml"
  echo "$tmp/sweep/run_$i.yaml" >>"$tmp/sweep/list"
done
"$bin" validate "$tmp/sweep/run_0.yaml" "$tmp/sweep/run_199.yaml" 2>/dev/null
note ""
note "## sweep: 200 paper missions (kp_x 4.0 .. 7.98), every 100th step written, xargs -P"
for p in 1 2; do
  settle
  l=$(check_load)
  hyperfine -N --warmup 1 --runs "$runs_sweep" --export-json "$out/sweep_p$p.json" \
    "xargs -a $tmp/sweep/list -P $p -I{} $bin run {} -o {}.csv" >"$out/sweep_p$p.log"
  note "-P $p: $(mean_ms "$out/sweep_p$p.json"), $(python3 -c "import sys; print(f'{200/float(sys.argv[1]):.1f} runs/s')" "$(mean_s "$out/sweep_p$p.json")")  [load $l]"
done
ratio() {  # throughput ratio -P 2 / -P 1 from two JSON exports
  python3 -c "import sys; print(f'{float(sys.argv[1])/float(sys.argv[2]):.2f}x')" "$(mean_s "$1")" "$(mean_s "$2")"
}
note "throughput ratio 2 cores / 1 core: $(ratio "$out/sweep_p1.json" "$out/sweep_p2.json")"

# The same 200 runs as one `tiltsim batch` jobs file (one process, -j worker processes forked
# once): the program starts once per worker instead of once per run. The speed of this kind of VM
# drifts by 10-30 % over minutes, so the -j 1 and -j 2 runs alternate, and the ratio is taken
# within each pair (median, and the range over the pairs).
awk '{ print $1 " -o " $1 ".csv" }' "$tmp/sweep/list" >"$tmp/sweep/jobs.txt"
settle
l=$(check_load)
"$bin" batch "$tmp/sweep/jobs.txt" -j 2 -q  # warm-up
: >"$tmp/batch_pairs.dat"
for r in $(seq "$runs_batch"); do
  pair=""
  for p in 1 2; do
    t0=$(date +%s.%N)
    "$bin" batch "$tmp/sweep/jobs.txt" -j "$p" -q
    t1=$(date +%s.%N)
    pair="$pair $(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')"
  done
  echo "$pair" >>"$tmp/batch_pairs.dat"
done
cp "$tmp/batch_pairs.dat" "$out/batch_pairs.dat"
note "$(python3 -c '
import statistics as st, sys
pairs = [tuple(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
one = [a for a, _ in pairs]; two = [b for _, b in pairs]; r = [a / b for a, b in pairs]
print(f"tiltsim batch, {len(pairs)} alternating pairs: -j 1 median {st.median(one) * 1e3:.0f} ms "
      f"({200 / st.median(one):.0f} runs/s), -j 2 median {st.median(two) * 1e3:.0f} ms "
      f"({200 / st.median(two):.0f} runs/s)")
print(f"throughput ratio 2 cores / 1 core (batch): median {st.median(r):.2f}x, "
      f"range {min(r):.2f}x .. {max(r):.2f}x")' "$tmp/batch_pairs.dat")  [load $l before]"

# The same on 1 and 2 cores for process start alone (200 x `tiltsim --version`) and for runs in
# which the computation dominates (40 roll hovers of 10^5 steps each): which part scales.
for i in $(seq 200); do echo --version; done >"$tmp/version.list"
for p in 1 2; do  # the machine's own process start, for comparison: 200 x /bin/true
  hyperfine -N --warmup 1 --runs "$runs_sweep" --export-json "$out/true_p$p.json" \
    "xargs -a $tmp/version.list -P $p -n 1 true" >"$out/true_p$p.log"
done
scenario_copy "$root/scenarios/roll_hover.yaml" "$tmp/compute.yaml" \
  's/sim: {dt: 0.001, duration: 8.0, integrator: euler}/sim: {dt: 0.0001, duration: 10.0, integrator: euler}/' \
  's/output: {every: 10}/output: {every: 1000}/'
for i in $(seq 40); do echo "$tmp/compute_$i"; done >"$tmp/compute.list"
for p in 1 2; do
  hyperfine -N --warmup 1 --runs "$runs_sweep" --export-json "$out/start_p$p.json" \
    "xargs -a $tmp/version.list -P $p -n 1 $bin" >"$out/start_p$p.log"
  hyperfine -N --warmup 1 --runs "$runs_sweep" --export-json "$out/compute_p$p.json" \
    "xargs -a $tmp/compute.list -P $p -I{} $bin run $tmp/compute.yaml -o {}.csv" >"$out/compute_p$p.log"
done
note "200 x true (no tiltsim):    -P 1 $(mean_ms "$out/true_p1.json"); -P 2 $(mean_ms "$out/true_p2.json"); ratio $(ratio "$out/true_p1.json" "$out/true_p2.json")"
note "200 x tiltsim --version:   -P 1 $(mean_ms "$out/start_p1.json"); -P 2 $(mean_ms "$out/start_p2.json"); ratio $(ratio "$out/start_p1.json" "$out/start_p2.json")"
note "40 x 10^5-step roll hover: -P 1 $(mean_ms "$out/compute_p1.json"); -P 2 $(mean_ms "$out/compute_p2.json"); ratio $(ratio "$out/compute_p1.json" "$out/compute_p2.json")  [load $(load1) after]"

# ---- 4. peak memory (GNU time) ---------------------------------------------------------------
scenario_copy "$root/scenarios/roll_hover.yaml" "$tmp/rss_short.yaml" \
  's/duration: 8.0/duration: 10.0/' 's/output: {every: 10}/output: {every: 1}/'
scenario_copy "$root/scenarios/roll_hover.yaml" "$tmp/rss_long.yaml" \
  "s/sim: {dt: 0.001, duration: 8.0, integrator: euler}/sim: {dt: 0.0001, duration: $rss_duration, integrator: euler}/" \
  's/output: {every: 10}/output: {every: 10000}/'
note ""
note "## peak resident memory (/usr/bin/time -v)"
for run in short long; do
  /usr/bin/time -v "$bin" run "$tmp/rss_$run.yaml" -o "$tmp/rss_$run.csv" 2>"$out/rss_$run.log"
  kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$out/rss_$run.log")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$out/rss_$run.log")
  rows=$(($(wc -l <"$tmp/rss_$run.csv") - 1))
  if [[ $run == short ]]; then steps="10^4"; else steps=$rss_steps; fi
  note "$steps steps, $rows rows written: peak RSS $kb kB (wall $wall)"
done

note ""
note "raw results in $out"
