#!/usr/bin/env bash
# Builds and tests everything but the OMPL adapters (-DSWARMFORM_WITH_OMPL=OFF) into
# ${NO_OMPL_BUILD_DIR:-build-noompl}: OMPL is an optional planner library, and this keeps it so.
# Tests of bundled scenarios that declare an OMPL planner instance skip, saying why.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
build_dir=${NO_OMPL_BUILD_DIR:-build-noompl}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSWARMFORM_WITH_OMPL=OFF -DSWARMFORM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
cd "$build_dir"
ctest --output-on-failure -j"$(nproc)"
