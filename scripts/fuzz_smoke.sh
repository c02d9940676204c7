#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) into
# ${FUZZ_BUILD_DIR:-build-fuzz} and runs each from its seed corpus fuzz/corpus/<target>/ plus its
# regression inputs fuzz/regressions/<target>/, with its dictionary fuzz/dict/<target>.dict.
# FUZZ_SECONDS (default 25, the CI setting: 15 targets in about the 6 min that 12 x 30 s took) is the time per target; the on-demand long run is
# FUZZ_SECONDS=600 scripts/fuzz_smoke.sh. FUZZ_TARGETS="fuzz_a fuzz_b" runs a subset; FUZZ_TIMEOUT (default
# 2 s) is the per-input limit (raise it on a loaded machine, where 2 s gives false timeouts). A crash,
# sanitizer report, leak, an exception other than core::InputError or an input over FUZZ_TIMEOUT fails the
# script; libFuzzer leaves the input as crash-*/timeout-*/leak-* in ${FUZZ_BUILD_DIR}/artifacts/
# (copy it into fuzz/regressions/<target>/ with the fix). Executions and coverage per target go to
# ${FUZZ_BUILD_DIR}/fuzz_smoke.log.
set -euo pipefail
cd "$(dirname "$0")/.."
SWARMFORM_WITH_CLANG=1 scripts/install_deps.sh
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-25}
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_COMPILER=clang++ -DSWARMFORM_FUZZ=ON -DSWARMFORM_SANITIZE=ON -DSWARMFORM_BUILD_TESTS=OFF \
  -DSWARMFORM_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" >/dev/null
cmake --build "$build_dir" --target fuzz_all -j"$(nproc)"
all_targets="fuzz_scenario fuzz_bench_config fuzz_image fuzz_movingai fuzz_movingai3d fuzz_geojson fuzz_ros_map fuzz_positions_csv
  fuzz_shape_file fuzz_bench_results fuzz_replay_page fuzz_trajectory_csv fuzz_placement_file fuzz_slurm_script
  fuzz_set_override"
read -r -a targets <<<"$(echo ${FUZZ_TARGETS:-$all_targets})"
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
  cp fuzz/regressions/"$t"/* "$work"/ 2>/dev/null || true
  dict=()
  if [ -f fuzz/dict/"$t".dict ]; then dict=(-dict=fuzz/dict/"$t".dict); fi
  if "$build_dir/fuzz/$t" "$work" "${dict[@]}" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-2}" -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$artifacts/$t-" -print_final_stats=1 >"$work.log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work.log" | grep -o '[0-9]*$' || echo '?')
    # The last status line: "#N DONE cov: C ft: F corp: ..." (edges and features covered).
    cov=$(grep -E '^#[0-9]+' "$work.log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+' || echo 'cov: ? ft: ?')
    echo "fuzz_smoke: $t ok, $runs executions in ${seconds} s, $cov" | tee -a "$log"
  else
    echo "fuzz_smoke: $t FAILED (input saved under $artifacts/$t-*):" | tee -a "$log"
    grep -E 'ERROR|SUMMARY|==[0-9]+==|runtime error|terminate' "$work.log" | head -20 | tee -a "$log"
    status=1
  fi
  rm -rf "$work" "$work.log"
done
exit $status
