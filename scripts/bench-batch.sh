#!/usr/bin/env bash
# Scenes per second: one `glint batch -j J` of N small scenes against N separate
# `glint render` processes, in the same run (issue 10's start-up figure).
#   scripts/bench-batch.sh GLINT_EXE [N=50] [J=2] [WORK_DIR=/tmp/glint-bench-batch]
set -euo pipefail
glint=$1
n=${2:-50}
j=${3:-2}
work=${4:-/tmp/glint-bench-batch}
rm -rf "$work"
mkdir -p "$work/sc" "$work/single"
cd "$work"
for i in $(seq "$n"); do
  cat >"sc/s$i.glint" <<SCENE
glint 1
image { size 64 48 }
camera { position [0 0 3] }
light l point { position [$((i % 7 - 3)) 1 5] }
object o { icosphere 2  material { diffuse [0.5 0.5 0.5] specular [1 1 1] shininess 20 } }
SCENE
done
now() { date +%s.%N; }
t0=$(now)
"$glint" batch sc -o batch -j "$j" -q
t1=$(now)
for i in $(seq "$n"); do "$glint" render -q "sc/s$i.glint" -o single/; done
t2=$(now)
t3=$(now)
oiiotool --version >/dev/null
t4=$(now)
awk -v n="$n" -v j="$j" -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" -v e="$t4" 'BEGIN {
  printf "batch -j %d: %d scenes in %.2f s (%.1f scenes/s)\n", j, n, b - a, n / (b - a);
  printf "%d glint render processes: %.2f s (%.1f scenes/s)\n", n, c - b, n / (c - b);
  printf "ratio: %.1fx; oiiotool --version: %.3f s\n", (c - b) / (b - a), e - d }'
