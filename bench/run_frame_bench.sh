#!/usr/bin/env bash
# Builds glint (Release) with glref and runs the whole-frame benchmark against llvmpipe:
# frames per shading model at 1 and 2 threads, whole processes, and the memory of a 1080p
# frame at 4 samples per pixel. Run on an otherwise idle machine.
#   bench/run_frame_bench.sh [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target glint glref frame_bench
./build/bench/frame_bench ./build/glref/glref ./build/glint --frames "${1:-15}"
