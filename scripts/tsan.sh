#!/usr/bin/env bash
# Builds the raster, render and batch tests with ThreadSanitizer (clang 14, build-tsan/,
# RelWithDebInfo, no benchmarks) and runs their ctest entries with tests/tsan.supp; fails on
# any report (TSan's exit code 66 fails the test).
#   scripts/tsan.sh [CTEST_REGEX]   (default: every raster., render. and batch. test, and
#                                    tsan.StandInRaceIsReported: a race TSan must see)
# GLINT_TSAN builds glint/core/parallel.h's std::thread stand-in for the oneTBB calls glint
# makes, and does not link TBB: Debian's libtbb is not instrumented, so TSan cannot see the
# order its scheduler gives a task's writes and the join that waits for them, and reported
# 100+ false races a test binary that no suppression could tell from a real race in a tile
# task. The stand-in runs the same parallel bodies on std::threads TSan sees start and join,
# so what it reports is about glint's own code. tests/tsan.supp names only uninstrumented
# third-party libraries.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-tsan
regex=${1:-'^(raster|render|batch|tsan)\.'}
jobs=$(nproc)
cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DGLINT_TSAN=ON -DGLINT_BUILD_BENCH=OFF >/dev/null
cmake --build "$out" -j"$jobs" --target test_raster test_render test_batch tsan_race_canary
TSAN_OPTIONS="halt_on_error=0 exitcode=66 suppressions=$root/tests/tsan.supp" \
  ctest --test-dir "$out" --output-on-failure -j"$jobs" -R "$regex"
