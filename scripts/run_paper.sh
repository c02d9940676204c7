#!/usr/bin/env bash
# Installs dependencies, builds (Release) and runs the bundled paper scenario; outputs go to
# ${OUT:-out/paper}: summary.json, metrics.csv, trajectories.csv, path.csv, fig_path.png,
# fig_trajectories.png, fig_metrics.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
out=${OUT:-out/paper}
build/apps/swarmform run data/scenarios/paper.yaml --out "$out" --force  # a rerun replaces the earlier run
echo "outputs written to $out/"
