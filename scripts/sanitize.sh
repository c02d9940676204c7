#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 7, item 1).
# Builds into ${ASAN_BUILD_DIR:-build-asan} at -O1 with debug info (asserts on) and runs CTest there.
# MPI is off here: OpenMPI's own allocations would need LeakSanitizer suppressions, and the coordinator
# logic is tested without MPI anyway (test/benchmark/sweep_distributed_test.cpp).
# SWARMFORM_SANITIZER_BUILD=1 tells the slowest tests to use fewer seeds/steps (never skip).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
build_dir=${ASAN_BUILD_DIR:-build-asan}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DSWARMFORM_SANITIZE=ON -DSWARMFORM_BUILD_BENCH=OFF -DSWARMFORM_WITH_MPI=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
# Third-party libraries (OMPL, Boost, FCL, yaml-cpp, libpng, Cairo) are not instrumented; any
# suppression lives in scripts/lsan.supp with the reason next to it.
supp="$PWD/scripts/lsan.supp"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export SWARMFORM_SANITIZER_BUILD=1
cd "$build_dir"
ctest --output-on-failure -j"$(nproc)" "$@"
