#!/usr/bin/env bash
# Quick start, command 1: install dependencies, build glint (Release) and render every scene
# under examples/ into out/ (PNG; the debug-layers example also as an EXR and a strip, the
# sweep examples also as every frame of their sweep and a labelled contact sheet).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# Every scene of examples/ (not the include-only files under examples/include/) as a PNG,
# then the debug-layers example as an EXR with its layers and the strip made from them, then
# the shininess and spot-exponent sweeps with `glint sweep` into out/sweeps/.
./build/glint batch examples -o out -j 2
bash scripts/debug_strip.sh build/glint out
bash examples/sweeps.sh build/glint out
