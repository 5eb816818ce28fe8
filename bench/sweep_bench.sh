#!/usr/bin/env bash
# The issue-10 sweep target: a 64-value shininess sweep of the 1080p benchmark scene
# (tests/conformance/glint/bench.glint: 49 icospheres, 1M triangles, 8 lights) against one full
# render of the same scene, whole processes, in the same run. The scene has no shininess
# parameter, so the bench uses a copy in which every material's shininess is $shininess
# (param shininess = 32). The sweep rasterizes once and re-shades 63 frames; it must cost at
# most 3x the single render. NAIVE=1 also times the same sweep with --no-reshade.
#   bench/sweep_bench.sh [BUILD_DIR]     (JOBS=N frames at once, default: the core count)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
glint="$build/glint"
jobs=${JOBS:-$(nproc)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

scene="$work/bench_shininess.glint"
sed -e 's/shininess [0-9.]*/shininess $shininess/' -e 's/^glint 1$/glint 1\nparam shininess = 32/' \
  tests/conformance/glint/bench.glint >"$scene"
grep -q 'param shininess' "$scene"
load=$(cut -d' ' -f1 /proc/loadavg)

# Wall and CPU seconds (user + system) of one whole process, into $work/NAME.time.
timed() {
  local name=$1
  shift
  /usr/bin/time -f '%e %U %S' -o "$work/$name.time" "$@"
}
wall() { cut -d' ' -f1 "$work/$1.time"; }
cpu() { awk '{ print $2 + $3 }' "$work/$1.time"; }
ratio() { echo "scale=2; $1 / $2" | bc; }

"$glint" check "$scene"
timed one "$glint" render "$scene" -o "$work/one.png" -q
timed sweep "$glint" sweep "$scene" --param 'shininess=1:128:log64' -o "$work/sweep/s_{#}.png" \
  -j "$jobs" -v | grep -v '^wrote '
frames=$(ls "$work/sweep" | wc -l)
echo "cores: $(nproc), load average before: $load, sweep -j $jobs"
echo "one full render (whole process): wall $(wall one) s, cpu $(cpu one) s"
echo "64-value sweep (whole process, $frames frames): wall $(wall sweep) s, cpu $(cpu sweep) s"
echo "ratio: wall $(ratio "$(wall sweep)" "$(wall one)"), cpu $(ratio "$(cpu sweep)" "$(cpu one)")" \
  "(target: at most 3)"
if [[ "${NAIVE:-0}" == 1 ]]; then
  timed naive "$glint" sweep "$scene" --param 'shininess=1:128:log64' -o "$work/naive/s_{#}.png" \
    -j "$jobs" --no-reshade -q
  echo "the same sweep with --no-reshade: wall $(wall naive) s, cpu $(cpu naive) s"
  for f in "$work"/sweep/*.png; do cmp -s "$f" "$work/naive/$(basename "$f")" || echo "DIFFERS: $f"; done
fi
