#!/usr/bin/env bash
# The hardening steps CI runs after the test suite (issue 8):
#   1. the whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang; the same
#      build holds the libFuzzer harnesses),
#   2. the parallel sweep and scene runner under ThreadSanitizer (GCC),
#   3. every fuzzer for a bounded time (ROUGHSPHERE_FUZZ_SECONDS each, default 20).
# Any sanitizer report, test failure or fuzzer finding makes it exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs="$(nproc)"
fuzz_seconds="${ROUGHSPHERE_FUZZ_SECONDS:-20}"
step() { printf '\n== harden: %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

# Every finding is fatal and printed with its stack; leaks count.
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

step "ASan+UBSan build (clang)"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DROUGHSPHERE_FUZZ=ON \
  -DROUGHSPHERE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j "$jobs"
step "whole test suite under ASan+UBSan"
ctest --test-dir build-asan --no-tests=error --output-on-failure -j "$jobs"

step "TSan build of the threaded code (GCC)"
# The model's parallel_for serves both the sweep and the scene runner. test_threads holds the
# tests that drive them, and the shared influence-operator cache, on 1 and 2 threads (the CLI adds
# only file I/O around the same calls).
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DROUGHSPHERE_SANITIZE=thread \
  -DROUGHSPHERE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-tsan -j "$jobs" --target test_threads
step "parallel sweep and scene runs under TSan"
ctest --test-dir build-tsan --no-tests=error --output-on-failure -j "$jobs" -R 'deterministic|safe across threads'

step "fuzzers, ${fuzz_seconds} s each"
bash scripts/fuzz.sh build-asan "$fuzz_seconds"
step "all hardening steps passed"
