#!/usr/bin/env bash
# Quick start, command 1: install dependencies, build glint (Release) and render every scene
# under examples/ into out/ (PNG and EXR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
mkdir -p out
status=0
for scene in examples/*.glint; do
  name=$(basename "$scene" .glint)
  ./build/glint render "$scene" -o "out/$name.png" -o "out/$name.exr" || status=1
done
exit $status
