#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) in build-fuzz/ with clang 14, ASan and UBSan, then
# runs each for SECONDS (default 60). Fails on any crash, timeout (10 s per input), leak,
# memory over 2 GiB or sanitizer report; the failing input is left in
# build-fuzz/findings/<target>/ (copy it to tests/fuzz/regressions/<target>/ once fixed).
#   scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: scene expression gltf png; default all)
set -euo pipefail
seconds=${1:-60}
shift $(($# > 0 ? 1 : 0))
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-fuzz
cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DGLINT_FUZZ=ON -DGLINT_BUILD_BENCH=OFF >/dev/null
targets=(scene expression gltf png)  # as GLINT_FUZZ_TARGETS in tests/CMakeLists.txt
if (($# > 0)); then targets=("$@"); fi
cmake --build "$out" --target "${targets[@]/#/fuzz_}"

# Seeds: every scene the repository has, and the heightfield expressions written in them.
seed_scenes() {
  find "$root/examples" "$root/tests/spec" "$root/tests/diagnostics" \
    "$root/tests/conformance/glint" -name '*.glint' -type f
}
mkdir -p "$out/corpus/scene" "$out/corpus/expression" "$out/corpus/gltf" "$out/corpus/png"
cp "$root"/tests/fuzz/seeds/scene/* "$out/corpus/scene/"
cp "$root"/tests/fuzz/seeds/expression/* "$out/corpus/expression/"
cp "$root"/tests/fuzz/seeds/gltf/* "$out/corpus/gltf/"
cp "$root"/tests/fuzz/seeds/png/* "$out/corpus/png/"
seed_scenes | while read -r f; do cp "$f" "$out/corpus/scene/seed-$(basename "$(dirname "$f")")-$(basename "$f")"; done
seed_scenes | xargs grep -ho 'height "[^"]*"' | sed 's/^height "//; s/"$//' | sort -u |
  while IFS= read -r e; do printf '%s' "$e" > "$out/corpus/expression/seed-$(printf '%s' "$e" | md5sum | cut -c1-12)"; done

status=0
for t in "${targets[@]}"; do
  mkdir -p "$out/findings/$t"
  echo "fuzz: $t for ${seconds}s"
  if ! "$out/tests/fuzz_$t" "$out/corpus/$t" "$root/tests/fuzz/regressions/$t" \
      -dict="$root/tests/fuzz/$t.dict" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/findings/$t/" \
      >"$out/$t.log" 2>&1; then
    echo "fuzz: $t FAILED, see $out/$t.log and $out/findings/$t/" >&2
    tail -40 "$out/$t.log" >&2
    status=1
  fi
  grep -E '^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss' "$out/$t.log" | tail -3
done
exit $status
