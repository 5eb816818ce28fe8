#!/usr/bin/env bash
# The sweep examples: renders every frame of shininess_sweep.glint and spot_exponent_sweep.glint
# with `glint sweep` and a labelled contact sheet of each into OUT/sweeps/:
# NAME_VALUE.png per frame and NAME_sheet.png. scripts/build.sh and scripts/make_gallery.sh
# run it, and the examples golden test compares its output with tests/scenes/examples/sweeps/.
# Usage: examples/sweeps.sh [GLINT] [OUT] (relative paths are from the repository root;
# defaults build/glint and out).
set -euo pipefail
cd "$(dirname "$0")/.."
glint=${1:-build/glint}
out=${2:-out}/sweeps
mkdir -p "$out"
"$glint" sweep examples/shininess_sweep.glint --param shininess=1:1024:log6 \
  -o "$out/{scene}_{shininess}.png" --sheet "$out/shininess_sweep_sheet.png" --werror --quiet
"$glint" sweep examples/spot_exponent_sweep.glint --param exponent=0,1:256:log5 \
  -o "$out/{scene}_{exponent}.png" --sheet "$out/spot_exponent_sweep_sheet.png" --werror --quiet
