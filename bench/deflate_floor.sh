#!/usr/bin/env bash
# The floor under a sweep's PNG frames: how long zlib (the only deflate libpng can use) takes to
# compress one frame's filtered scanlines at a level, on this machine. Renders one frame of the
# 1080p benchmark scene (tests/conformance/glint/bench.glint) to PNG at LEVEL, inflates its
# IDAT stream back to the exact filtered rows libpng compressed, and times zlib.compress of
# those rows at LEVEL (Python's zlib module is the same libz), RUNS times: min and median ms.
# Multiply by the frame count for a sweep's deflate cost alone.
#   bench/deflate_floor.sh [BUILD_DIR] [LEVEL=1] [RUNS=15]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
level=${2:-1}
runs=${3:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/glint" render tests/conformance/glint/bench.glint -o "$work/frame.png" \
  --png-compression "$level" -q
python3 - "$work/frame.png" "$level" "$runs" <<'PY'
import statistics, struct, sys, time, zlib
path, level, runs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
data = open(path, "rb").read()
pos, idat = 8, b""
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    if kind == b"IDAT":
        idat += data[pos + 8:pos + 8 + n]
    pos += 12 + n
rows = zlib.decompress(idat)
times = []
for _ in range(runs):
    t0 = time.perf_counter()
    out = zlib.compress(rows, level)
    times.append((time.perf_counter() - t0) * 1e3)
print(f"{len(rows)} bytes of filtered rows -> {len(out)} at zlib level {level}, zlib "
      f"{zlib.ZLIB_RUNTIME_VERSION}: min {min(times):.1f} ms, median "
      f"{statistics.median(times):.1f} ms over {runs} runs")
PY
