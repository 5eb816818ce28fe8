#!/usr/bin/env bash
# The issue-10 sweep target: a 64-value shininess sweep of the 1080p benchmark scene
# (tests/conformance/glint/bench.glint: 49 icospheres, 1M triangles, 8 lights) costs at most
# 3x one full render of the same scene. The scene has no shininess parameter, so the bench uses
# a copy in which every material's shininess is $shininess (param shininess = 32).
#
# What is compared: two whole processes, `glint render SCENE -o one.png` and `glint sweep SCENE
# --param shininess=1:128:log64 -o s_{#}.png`, both writing 8-bit PNG at the same zlib level
# (--png-compression $LEVEL given to both; 1 is the sweep's default), timed in the same run,
# ROUNDS times interleaved (render, sweep, render, sweep, ...), medians of wall and CPU (user +
# system) seconds, and their ratios. The sweep rasterizes once and re-shades 63 frames.
# Every sweep frame is then compared pixel for pixel with `glint render --set shininess=V` of
# its value for CHECK frames spread over the sweep (oiiotool --diff; any difference fails).
# NAIVE=1 also times the same sweep with --no-reshade once.
#   bench/sweep_bench.sh [BUILD_DIR]   (ROUNDS=3, JOBS=core count, LEVEL=1, CHECK=4)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
glint="$build/glint"
rounds=${ROUNDS:-3}
jobs=${JOBS:-$(nproc)}
level=${LEVEL:-1}
check=${CHECK:-4}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

scene="$work/bench_shininess.glint"
sed -e 's/shininess [0-9.]*/shininess $shininess/' -e 's/^glint 1$/glint 1\nparam shininess = 32/' \
  tests/conformance/glint/bench.glint >"$scene"
grep -q 'param shininess' "$scene"
"$glint" check "$scene" >/dev/null
values='shininess=1:128:log64'

# shellcheck source=bench/timing.sh
source bench/timing.sh  # the scripts run from the repository root
ratio() { echo "scale=2; $1 / $2" | bc; }

loads=()
for ((r = 1; r <= rounds; r++)); do
  loads+=("$(cut -d' ' -f1 /proc/loadavg)")
  timed one "$glint" render "$scene" -o "$work/one.png" --png-compression "$level" -q
  rm -rf "$work/sweep"
  timed sweep "$glint" sweep "$scene" --param "$values" -o "$work/sweep/s_{#}.png" -j "$jobs" \
    --png-compression "$level" -q
done
frames=$(ls "$work/sweep" | wc -l)
"$glint" sweep "$scene" --param "$values" -o "$work/sweep/s_{#}.png" -j "$jobs" -v --force |
  grep -v '^wrote '
echo "cores: $(nproc), load average at the start of each round: ${loads[*]}; sweep -j $jobs;" \
  "PNG zlib level $level for both; medians of $rounds interleaved rounds"
echo "one full render (whole process): wall $(wall one) s, cpu $(cpu one) s"
echo "64-value sweep (whole process, $frames frames): wall $(wall sweep) s, cpu $(cpu sweep) s"
echo "ratio: wall $(ratio "$(wall sweep)" "$(wall one)"), cpu $(ratio "$(cpu sweep)" "$(cpu one)")" \
  "(target: at most 3)"

# Bit identity: frames spread over the sweep against plain renders of their values.
mapfile -t vals < <(awk -F, 'NR > 1 { print $3 }' <("$glint" sweep "$scene" --param "$values" \
  -o "$work/sweep/s_{#}.png" --manifest "$work/m.csv" -q && cat "$work/m.csv"))
step=$(((frames - 1) / (check > 1 ? check - 1 : 1)))
for ((k = 0; k < check; k++)); do
  i=$((k * step))
  "$glint" render "$scene" --set "shininess=${vals[$i]}" -o "$work/plain.png" -q
  if oiiotool --diff --fail 0 --failpercent 0 "$work/plain.png" \
    "$work/sweep/s_$(printf '%02d' "$i").png" >/dev/null; then
    echo "frame $i (shininess ${vals[$i]}): identical to glint render --set"
  else
    echo "frame $i (shininess ${vals[$i]}): DIFFERS from glint render --set"
    exit 1
  fi
done

if [[ "${NAIVE:-0}" == 1 ]]; then
  timed naive "$glint" sweep "$scene" --param "$values" -o "$work/naive/s_{#}.png" -j "$jobs" \
    --png-compression "$level" --no-reshade -q
  echo "the same sweep with --no-reshade: wall $(wall naive) s, cpu $(cpu naive) s"
fi
