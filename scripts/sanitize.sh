#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of everything, then the whole ctest
# suite. Any sanitizer report aborts its test (-fno-sanitize-recover=all), so a clean run
# means no report. Usage: scripts/sanitize.sh [ctest args...]; BUILD_DIR picks the folder
# (default build-asan), JOBS the parallelism (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build-asan}"
jobs="${JOBS:-$(nproc)}"
start=$(date +%s)
# RelWithDebInfo: -O2 keeps the long closed-loop tests affordable, -g gives readable stacks.
# Benchmarks are timing programs, not tests: left out to save build time.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEPBENCH_SANITIZE=ON \
  -DDEPBENCH_BUILD_BENCH=OFF -DDEPBENCH_WERROR="${WERROR:-OFF}" >/dev/null
cmake --build "$build_dir" -j"$jobs"
built=$(date +%s)
# detect_leaks: LeakSanitizer is part of ASan on Linux; halt_on_error so a report fails.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" "$@" || status=$?
end=$(date +%s)
echo "sanitize.sh: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s, ctest exit $status"
exit "$status"
