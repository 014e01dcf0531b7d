#!/usr/bin/env bash
# The hardening steps CI runs after the test suite (issue 8):
#   1. the whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang; the same
#      build holds the libFuzzer harnesses),
#   2. the parallel sweep and scene runner under ThreadSanitizer (GCC),
#   3. every fuzzer for a fixed number of executions from a fixed seed, so the same code passes
#      or fails the same way on every run (each harness capped at ROUGHSPHERE_FUZZ_SECONDS,
#      default 60). Exploratory fuzzing, with new seeds and for longer, is scripts/fuzz.sh by hand;
#      what it finds becomes a regression input that every CI run replays.
# Any sanitizer report, test failure or fuzzer finding makes it exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/compiler_cache.sh
jobs="$(nproc)"
fuzz_seconds="${ROUGHSPHERE_FUZZ_SECONDS:-60}"
step() { printf '\n== harden: %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

# Every finding is fatal and printed with its stack; leaks count.
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

step "ASan+UBSan build (clang)"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DROUGHSPHERE_FUZZ=ON \
  -DROUGHSPHERE_BUILD_BENCHMARKS=OFF "${compiler_cache_args[@]}" >/dev/null
cmake --build build-asan -j "$jobs"
step "whole test suite under ASan+UBSan"
ctest --test-dir build-asan --no-tests=error --output-on-failure -j "$jobs"

step "TSan build of the threaded code (GCC)"
# The model's parallel_for serves both the sweep and the scene runner. test_threads holds the
# tests that drive them, and the shared influence-operator cache, on 1 and 2 threads (the CLI adds
# only file I/O around the same calls).
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DROUGHSPHERE_SANITIZE=thread \
  -DROUGHSPHERE_BUILD_BENCHMARKS=OFF "${compiler_cache_args[@]}" >/dev/null
cmake --build build-tsan -j "$jobs" --target test_threads
step "parallel sweep and scene runs under TSan"
ctest --test-dir build-tsan --no-tests=error --output-on-failure -j "$jobs" -R 'deterministic|safe across threads'

step "fuzzers: fixed seed, fixed executions (about 12 s each on 2 cores)"
# Budgets from the rates measured in this step (2 cores, ASan with stack-use-after-return): units
# 5000 inputs/s, CSV 3000/s, WebPlotDigitizer 3200/s, scene 530/s, hdf5 5/s (each input forks two
# reader processes).
budgets=(units:60000 csv_import:36000 wpd_import:36000 scene:6000 hdf5:60)
for bin in build-asan/bin/fuzz_*; do   # a new harness must get a budget here, or CI fails
  name=${bin##*/fuzz_}
  printf '%s\n' "${budgets[@]}" | grep -qx "$name:[0-9]*" ||
    { echo "harden: $bin has no fuzzing budget in scripts/harden.sh" >&2; exit 1; }
done
ROUGHSPHERE_FUZZ_SEED=1 bash scripts/fuzz.sh build-asan "$fuzz_seconds" "${budgets[@]}"
step "all hardening steps passed"
