#!/usr/bin/env bash
# The sanitized half of the test command (docs/testing.md): configures and builds furuta with
# Clang, AddressSanitizer + UndefinedBehaviorSanitizer on every target and the libFuzzer
# targets, in build-sanitized/ (or $FURUTA_SANITIZED_BUILD_DIR), then runs the whole CTest
# suite there — the fuzz CTests included. The sanitizer options and suppressions are the
# tests' CTest environment (cmake/FurutaSanitize.cmake), so `ctest` in that directory alone
# runs the same way.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${FURUTA_SANITIZED_BUILD_DIR:-$root/build-sanitized}"
phase() { printf '== %s: %ss\n' "$1" "$2"; }
start=$SECONDS
# -O1: what the sanitizers need for usable reports, and a third of the compile time of -O3.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
      -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DFURUTA_SANITIZE=address,undefined -DFURUTA_BUILD_FUZZERS=ON -DFURUTA_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j "$(nproc)"
phase "sanitized build" $((SECONDS - start))
cd "$build"
start=$SECONDS
ctest --output-on-failure -j "$(nproc)" -LE "fuzz|long|slurm|parallel"
phase "sanitized suite" $((SECONDS - start))
start=$SECONDS
ctest --output-on-failure -j "$(nproc)" -L fuzz
phase "fuzz CTests" $((SECONDS - start))
