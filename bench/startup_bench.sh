#!/usr/bin/env bash
# Start-up of glint against its image and colour libraries, whole process, in one run:
# `glint --version` and `glint check` (which must not load the OpenImageIO module), `glint render`
# of a tiny scene (which does), `oiiotool --version` (OpenImageIO's own start-up, the floor of
# anything that links it) and `ociocheck --help` (an OpenColorIO-only tool). Median and minimum
# of RUNS runs each, wall clock from `date +%s%N` (hyperfine is not installed), with `/bin/true` as
# the floor of starting any process on this machine.
#   bench/startup_bench.sh [GLINT_EXE] [RUNS] [OLD_GLINT_EXE]   (defaults: build/glint, 20)
# OLD_GLINT_EXE: a glint that links OpenImageIO directly (before the module), timed as well.
set -euo pipefail
cd "$(dirname "$0")/.."
glint=${1:-build/glint}
runs=${2:-20}
old=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/tiny.glint" <<'SCENE'
glint 1
image { size 32 24 }
camera { position [0 0 3] }
light l point { position [0 0 5] }
object o { icosphere 1  material { diffuse [0.5 0.5 0.5] } }
SCENE

# Prints "median_ms min_ms" of `runs` runs of the command (output discarded). `ociocheck --help`
# exits 1 by design; every other command must succeed (checked once, before timing).
measure() {
  local times=() t0 t1
  "$@" >/dev/null 2>&1 || [[ $1 == ociocheck ]] || { echo "failed: $*" >&2; exit 1; }
  for ((i = 0; i < runs; ++i)); do
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1 || true
    t1=$(date +%s%N)
    times+=($(((t1 - t0) / 1000)))
  done
  printf '%s\n' "${times[@]}" | sort -n |
    awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
                              printf "%.1f %.1f", m / 1000, v[1] / 1000 }'
}

row() {
  local label=$1
  shift
  read -r med min < <(measure "$@")
  printf '%-44s %9s %9s\n' "$label" "$med" "$min"
}

echo "glint: $glint ($(ldd "$glint" | wc -l) shared libraries; OIIO module:" \
  "$(ldd "$(dirname "$glint")/libglint_oiio.so" 2>/dev/null | wc -l))"
echo "oiiotool: $(ldd "$(command -v oiiotool)" | wc -l) shared libraries;" \
  "ociocheck: $(ldd "$(command -v ociocheck)" | wc -l)"
echo "$runs runs each, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)," \
  "$(date -u +%FT%TZ)"
printf '%-44s %9s %9s\n' "command" "median ms" "min ms"
row "/bin/true (process start-up floor)" /bin/true
row "glint --version" "$glint" --version
row "glint check tiny.glint (32x24)" "$glint" check "$tmp/tiny.glint"
row "glint check examples/lights.glint" "$glint" check examples/lights.glint
row "glint render tiny.glint -o tiny.png" "$glint" render "$tmp/tiny.glint" -o "$tmp/tiny.png"
if [[ -n $old ]]; then
  row "old glint --version (OIIO linked)" "$old" --version
  row "old glint check tiny.glint" "$old" check "$tmp/tiny.glint"
fi
row "oiiotool --version" oiiotool --version
row "ociocheck --help" ociocheck --help
