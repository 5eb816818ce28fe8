#!/usr/bin/env bash
# Builds glint (Release) with glref and runs the whole-frame benchmark against llvmpipe,
# then the peak memory of a 1080p, 4 samples/pixel render of the same scene.
#   bench/run_frame_bench.sh [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target glint glref frame_bench
./build/bench/frame_bench ./build/glref/glref ./build/glint --frames "${1:-15}"
sed 's/size 1920 1080/size 1920 1080  samples 4/' tests/conformance/glint/bench.glint \
  > /tmp/bench_4spp.glint
echo
echo "peak memory, 1080p at 4 samples/pixel (gouraud):"
./build/glint render /tmp/bench_4spp.glint -o /tmp/bench_4spp.exr --verbose | grep -E "peak|time"
