#!/usr/bin/env bash
# Compares two frame_bench binaries (say, main's and a branch's) on the same machine in one
# run: they run alternately, ROUNDS times each (default 2), so that drift in the machine's
# load hits both; the spread between one binary's own rounds is the noise. llvmpipe is not
# run (glref is replaced by /bin/true; its columns read 0). Prints each round's medians and
# a table per model and thread count: the mean of each binary's round medians, its noise
# (largest round median minus smallest, as % of the mean), the change from BASE to NEW, and
# the fastest frame of all rounds of each (on a loaded machine the least disturbed figure).
#   bench/compare_frame_bench.sh BASE_FRAME_BENCH NEW_FRAME_BENCH [ROUNDS] [FRAME_BENCH ARGS...]
# e.g. bench/compare_frame_bench.sh ../main/build/bench/frame_bench build/bench/frame_bench 2 \
#        --frames 7 --models flat,gouraud,blinn_phong,phong
# Runs in the repository root (frame_bench reads tests/conformance/glint/*.glint from there).
set -euo pipefail
base=$(realpath "$1")
new=$(realpath "$2")
rounds=${3:-2}
shift $(($# < 3 ? $# : 3))
args=("$@")
[ ${#args[@]} -eq 0 ] && args=(--frames 7)
cd "$(dirname "$0")/.."
out=$(mktemp -d)
for ((i = 1; i <= rounds; ++i)); do
  for which in base new; do
    exe=$base
    [ $which = new ] && exe=$new
    "$exe" /bin/true /bin/true "${args[@]}" --process-runs 0 >"$out/$which.$i" 2>&1
    echo "== $which round $i"
    grep -E '^[a-z_]+ +[0-9]+ \|' "$out/$which.$i"
  done
done
# Lines "model T | median_ms min_ms ..." -> one row per model and T.
awk -v rounds="$rounds" '
  FNR == 1 { split(FILENAME, p, "/"); split(p[length(p)], q, "."); which = q[1] }
  /^[a-z_]+ +[0-9]+ \|/ {
    key = $1 " " $2
    if (!(key in seen)) { seen[key] = 1; order[++n] = key }
    v = $4; sum[which, key] += v
    if (!((which, key) in best) || $5 < best[which, key]) best[which, key] = $5
    if (!((which, key) in lo) || v < lo[which, key]) lo[which, key] = v
    if (!((which, key) in hi) || v > hi[which, key]) hi[which, key] = v
  }
  END {
    printf "\n%-12s %2s | %9s %7s | %9s %7s | %8s | %8s %8s %8s\n", "model", "T", "base_ms",
           "noise", "new_ms", "noise", "change", "base_min", "new_min", "change"
    for (i = 1; i <= n; ++i) {
      k = order[i]; split(k, f, " ")
      b = sum["base", k] / rounds; m = sum["new", k] / rounds
      bb = best["base", k]; bn = best["new", k]
      printf "%-12s %2s | %9.1f %6.1f%% | %9.1f %6.1f%% | %+7.1f%% | %8.1f %8.1f %+7.1f%%\n",
             f[1], f[2], b, 100 * (hi["base", k] - lo["base", k]) / b, m,
             100 * (hi["new", k] - lo["new", k]) / m, 100 * (m - b) / b, bb, bn, 100 * (bn - bb) / bb
    }
  }' "$out"/base.* "$out"/new.*
rm -rf "$out"
