#!/usr/bin/env bash
# Screenshots of the paper run's replay.html at t = 0, 8 and 20 s (docs/img/replay_t*.png, shown in the
# README) and of the door run at t = 5 s (docs/img/replay_door_t5.png, in docs/replay.md), taken with
# headless Chromium. Usage: scripts/replay_screenshots.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-docs/img}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/apps/swarmform" run data/scenarios/paper.yaml --out "$work/paper" --no-figures --quiet
mkdir -p "$out"
for t in 0 8 20; do
  chromium --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars --user-data-dir="$work/profile" \
    --window-size=1280,860 --virtual-time-budget=3000 --screenshot="$out/replay_t$t.png" \
    "file://$(realpath "$work/paper/replay.html")#t=$t" 2>/dev/null
  echo "$out/replay_t$t.png"
done
"$build/apps/swarmform" run data/scenarios/door.yaml --out "$work/door" --no-figures --quiet
chromium --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars --user-data-dir="$work/profile" \
  --window-size=1280,860 --virtual-time-budget=3000 --screenshot="$out/replay_door_t5.png" \
  "file://$(realpath "$work/door/replay.html")#t=5" 2>/dev/null
echo "$out/replay_door_t5.png"
