#!/usr/bin/env bash
# Compares two builds of swarmform on this machine, as ratios NEW / OLD measured back to back.
#
#   perf/compare.sh OLD_BUILD NEW_BUILD [--reps N] [--filter REGEX] [--quick]
#
# OLD_BUILD and NEW_BUILD are CMake build folders (Release) holding apps/swarmform and perf/*_bench.
# Each measurement runs OLD then NEW, then OLD again, alternating --reps times (default 5), so a
# machine that gets busier or quieter during the comparison moves both sides alike. The report is one
# Markdown row per measurement: the median of each side and the median of the per-pair ratios
# NEW / OLD (below 1: NEW is faster or smaller). Absolute figures depend on the machine and its load;
# quote the ratio.
#
# Measurements (names are stable, --filter selects by regular expression):
#   step/N=<n>/thr=<t>  ns per agent-step (CPU on one thread, wall on two) of sim_step_bench's BM_Step (the default controller)
#   astar/<case>        ns per search of astar_bench
#   cli/paper_run       CPU seconds of `swarmform run data/scenarios/paper.yaml` (figures and replay)
#   cli/paper_sim       the same with --no-figures --no-replay (the simulation and CSV files)
#   cli/help            CPU seconds of `swarmform --help` (process start-up)
#   rss/N=100000        peak resident MiB of one N = 100,000 step benchmark run
# --quick keeps the cheap ones (no N >= 30,000, two reps) for a smoke check.
set -euo pipefail

usage() { echo "usage: perf/compare.sh OLD_BUILD NEW_BUILD [--reps N] [--filter REGEX] [--quick]" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
old=$1 new=$2
shift 2
reps=5 filter='.' quick=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --reps) [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || { echo "error: --reps: expected a whole number >= 1" >&2; exit 2; }
            reps=$2; shift 2 ;;
    --filter) [[ $# -ge 2 ]] || usage; filter=$2; shift 2 ;;
    --quick) quick=1; reps=2; shift ;;
    *) echo "error: unknown option '$1' (expected --reps N, --filter REGEX or --quick)" >&2; exit 2 ;;
  esac
done
for b in "$old" "$new"; do
  [[ -x $b/apps/swarmform ]] || { echo "error: $b: not a build folder (expected $b/apps/swarmform)" >&2; exit 2; }
done
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One sample of a measurement for one build, printed as a number.
sample() {
  local build=$1 what=$2
  case $what in
    step/*)
      local n=${what#step/N=}; local thr=${n#*/thr=}; n=${n%%/*}
      "$build/perf/sim_step_bench" --benchmark_filter="^BM_Step/N:$n/threads:$thr/" \
        --benchmark_format=json --benchmark_min_time=0.3 2>/dev/null |
        python3 -c '
import json, sys
b = json.load(sys.stdin)["benchmarks"][0]
scale = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
# One iteration is one step of all N agents. One thread: the stepping thread CPU time; two: wall
# time (the workers CPU is not the benchmark thread CPU).
t = b["cpu_time"] if sys.argv[2] == "1" else b["real_time"]
print(t * scale / int(sys.argv[1]))' "$n" "$thr" ;;
    astar/*)
      "$build/perf/astar_bench" --benchmark_filter="^BM_AStar_${what#astar/}\$" --benchmark_format=json 2>/dev/null |
        python3 -c 'import json,sys; b=json.load(sys.stdin)["benchmarks"][0]; print(b["cpu_time"] * {"ns":1,"us":1e3,"ms":1e6,"s":1e9}[b["time_unit"]])' ;;
    cli/*)
      local args=()
      case $what in
        cli/paper_run) args=(run "$src/data/scenarios/paper.yaml" --out "$work/out" --force --quiet) ;;
        cli/paper_sim) args=(run "$src/data/scenarios/paper.yaml" --out "$work/out" --force --quiet --no-figures --no-replay) ;;
        cli/help) args=(--help) ;;
      esac
      python3 - "$build/apps/swarmform" "${args[@]}" <<'EOF'
import os, resource, subprocess, sys
# A short command is repeated so the sample is well above the clock's resolution; the mean is printed.
repeat = 10 if sys.argv[2] == "--help" else 1
before = resource.getrusage(resource.RUSAGE_CHILDREN)
for _ in range(repeat):
    subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
after = resource.getrusage(resource.RUSAGE_CHILDREN)
print(((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)) / repeat)
EOF
      ;;
    rss/*)
      python3 - "$build/perf/sim_step_bench" <<'EOF'
import resource, subprocess, sys
subprocess.run([sys.argv[1], "--benchmark_filter=^BM_Step/N:100000/threads:1/", "--benchmark_min_time=0.01"],
               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0)
EOF
      ;;
  esac
}

measures=(step/N=3000/thr=1 step/N=10000/thr=1 step/N=10000/thr=2 astar/Random20/1024 astar/Wall/1024
          cli/help cli/paper_sim cli/paper_run)
[[ $quick == 1 ]] || measures+=(step/N=30000/thr=1 step/N=100000/thr=1 step/N=100000/thr=2 rss/N=100000)

echo "| measurement | OLD median | NEW median | NEW / OLD (median of $reps pairs) |"
echo "|---|---:|---:|---:|"
for m in "${measures[@]}"; do
  [[ $m =~ $filter ]] || continue
  : >"$work/pairs"
  for ((i = 0; i < reps; ++i)); do
    # Alternate which side goes first so neither always runs on a warmer machine.
    if ((i % 2 == 0)); then a=$(sample "$old" "$m"); b=$(sample "$new" "$m")
    else b=$(sample "$new" "$m"); a=$(sample "$old" "$m"); fi
    echo "$a $b" >>"$work/pairs"
  done
  python3 - "$m" "$work/pairs" <<'EOF'
import statistics, sys
pairs = [tuple(map(float, line.split())) for line in open(sys.argv[2]) if line.strip()]
old = statistics.median(p[0] for p in pairs)
new = statistics.median(p[1] for p in pairs)
ratio = statistics.median(p[1] / p[0] for p in pairs if p[0] > 0)
fmt = lambda v: f"{v:.4g}"
print(f"| {sys.argv[1]} | {fmt(old)} | {fmt(new)} | {ratio:.3f} |")
EOF
done
