#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) into
# ${FUZZ_BUILD_DIR:-build-fuzz} and runs each for a few seconds from its seed corpus (issue 7, item 2).
# FUZZ_SECONDS (default 5) is the time per target. A crash, sanitizer report, leak, uncaught exception
# or an input taking > 2 s fails the script; libFuzzer leaves the input as crash-*/timeout-*/leak-*
# in ${FUZZ_BUILD_DIR}/artifacts/. Executions per target go to ${FUZZ_BUILD_DIR}/fuzz_smoke.log.
set -euo pipefail
cd "$(dirname "$0")/.."
SWARMFORM_WITH_CLANG=1 scripts/install_deps.sh
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-5}
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_COMPILER=clang++ -DSWARMFORM_FUZZ=ON -DSWARMFORM_SANITIZE=ON -DSWARMFORM_BUILD_TESTS=OFF \
  -DSWARMFORM_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" >/dev/null
cmake --build "$build_dir" --target fuzz_all -j"$(nproc)"
targets=(fuzz_scenario fuzz_bench_config fuzz_image fuzz_movingai fuzz_geojson fuzz_ros_map fuzz_positions_csv)
artifacts="$PWD/$build_dir/artifacts"
mkdir -p "$artifacts"
log="$PWD/$build_dir/fuzz_smoke.log"
: >"$log"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  # A scratch copy of the corpus: libFuzzer adds new inputs to the first corpus folder.
  work=$(mktemp -d)
  cp fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  if "$build_dir/fuzz/$t" "$work" -max_total_time="$seconds" -timeout=2 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$artifacts/$t-" -print_final_stats=1 >"$work.log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work.log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz_smoke: $t ok, $runs executions in ${seconds} s" | tee -a "$log"
  else
    echo "fuzz_smoke: $t FAILED (input saved under $artifacts/$t-*):" | tee -a "$log"
    grep -E 'ERROR|SUMMARY|==[0-9]+==|runtime error|terminate' "$work.log" | head -20 | tee -a "$log"
    status=1
  fi
  rm -rf "$work" "$work.log"
done
exit $status
