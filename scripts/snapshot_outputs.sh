#!/usr/bin/env bash
# Writes every output a refactor must keep: each bundled scenario's run folder, the bundled bench
# suite, an RRT* run, the shape-assembly run, plan --json, the list topics and two errors.
# Compare two snapshots with scripts/compare_outputs.py (wall-clock fields are masked there).
#   scripts/snapshot_outputs.sh BUILD/apps/swarmform OUT_DIR     (run from the repository root)
set -u
BIN=$1; OUT=$2
rm -rf "$OUT"; mkdir -p "$OUT"
for s in data/scenarios/*.yaml data/bench/scenarios/*.yaml; do
  n=$(echo "$s" | tr / _)
  "$BIN" run "$s" --out "$OUT/$n" >"$OUT/$n.stdout" 2>&1; echo "rc=$?" >>"$OUT/$n.stdout"
done
"$BIN" bench --out "$OUT/bench" --quiet >"$OUT/bench.stdout" 2>&1; echo "rc=$?" >>"$OUT/bench.stdout"
"$BIN" run data/scenarios/paper.yaml --planner ompl_rrtstar --out "$OUT/rrt" >"$OUT/rrt.stdout" 2>&1; echo "rc=$?" >>"$OUT/rrt.stdout"
"$BIN" run data/scenarios/paper.yaml --controller shape_assembly --out "$OUT/sa" >"$OUT/sa.stdout" 2>&1; echo "rc=$?" >>"$OUT/sa.stdout"
"$BIN" plan data/scenarios/paper.yaml --json >"$OUT/plan.json" 2>&1; echo "rc=$?" >>"$OUT/plan.json"
for w in planners geometries controllers; do "$BIN" list $w >"$OUT/list_$w.txt" 2>&1; done
"$BIN" list planners --json >"$OUT/list_planners_json.txt" 2>&1
"$BIN" run data/scenarios/paper.yaml --planner nope >"$OUT/err1.txt" 2>&1; echo "rc=$?" >>"$OUT/err1.txt"
"$BIN" frobnicate >"$OUT/err2.txt" 2>&1; echo "rc=$?" >>"$OUT/err2.txt"
exit 0
