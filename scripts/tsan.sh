#!/usr/bin/env bash
# Builds the raster, render and batch tests with ThreadSanitizer (clang 14, build-tsan/,
# RelWithDebInfo, no benchmarks) and runs them with tests/tsan.supp.
#   scripts/tsan.sh [GTEST_FILTER]
# Debian's oneTBB is not instrumented: TBB's task hand-offs (spawn, steal, join inside
# libtbb.so) are invisible to TSan, so every TBB-parallel path gives reports on glint's own
# data (a lambda's captures on the caller's stack read by a worker, tiles' buffers written
# by one task and read after the join) that no suppression can separate from real races:
# every such report has a TBB frame in its stack, as a real race in a tile task would.
# tests/tsan.supp suppresses only reports whose racing access is in TBB's own header code,
# and OpenImageIO's uninstrumented util library. On this tree 197+ reports remain in
# test_raster and 115 in test_batch, each with a TBB frame in an access stack. The script
# fails on any report left, so it is not part of scripts/test.sh: that needs TBB replaced by
# an instrumented build, or a std::thread stand-in for the TBB calls glint makes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-tsan
filter=${1:-*}
cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DGLINT_TSAN=ON -DGLINT_BUILD_BENCH=OFF >/dev/null
cmake --build "$out" --target test_raster test_render test_batch
status=0
for t in raster render batch; do
  echo "tsan: test_$t"
  if ! TSAN_OPTIONS="halt_on_error=0 exitcode=66 suppressions=$root/tests/tsan.supp" \
      "$out/tests/test_$t" --gtest_filter="$filter" >"$out/test_$t.log" 2>&1; then
    echo "tsan: test_$t FAILED ($(grep -c 'WARNING: ThreadSanitizer' "$out/test_$t.log") reports)," \
      "see $out/test_$t.log" >&2
    status=1
  fi
done
exit $status
