#!/usr/bin/env bash
# Start-up of glint against its image and colour libraries, whole process, in one run:
# `glint --version` and `glint check` (which must not load the OpenImageIO module), `glint render`
# of a tiny scene to PNG (libpng in glint: no module either) and to EXR (which loads it),
# `oiiotool --version` (OpenImageIO's own start-up, the floor of
# anything that links it) and `ociocheck --help` (an OpenColorIO-only tool). Median and minimum
# of RUNS runs each in milliseconds, wall clock and CPU time (hyperfine is not installed), with
# `/bin/true` as the floor of starting any process on this machine.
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

# Prints "wall_median_ms wall_min_ms cpu_median_ms" of `runs` runs of the command (output
# discarded): wall clock, and user + system CPU time from wait4, which a loaded machine inflates
# far less. `ociocheck --help` exits 1 by design; every other command must succeed.
measure() {
  python3 - "$runs" "$@" <<'PY'
import os, statistics, subprocess, sys, time
runs, cmd = int(sys.argv[1]), sys.argv[2:]
def once():
    t0 = time.monotonic_ns()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, ru = os.wait4(p.pid, 0)
    wall = (time.monotonic_ns() - t0) / 1e6
    if os.waitstatus_to_exitcode(status) != 0 and cmd[0] != "ociocheck":
        sys.exit("failed: " + " ".join(cmd))
    return wall, (ru.ru_utime + ru.ru_stime) * 1e3
once()  # warms the page cache
wall, cpu = zip(*(once() for _ in range(runs)))
print(f"{statistics.median(wall):.1f} {min(wall):.1f} {statistics.median(cpu):.1f}")
PY
}

row() {
  local label=$1
  shift
  read -r med min cpu < <(measure "$@")
  printf '%-40s %9s %9s %9s\n' "$label" "$med" "$min" "$cpu"
}

echo "glint: $glint ($(ldd "$glint" | wc -l) shared libraries; OIIO module:" \
  "$(ldd "$(dirname "$glint")/libglint_oiio.so" 2>/dev/null | wc -l))"
echo "oiiotool: $(ldd "$(command -v oiiotool)" | wc -l) shared libraries;" \
  "ociocheck: $(ldd "$(command -v ociocheck)" | wc -l)"
echo "$runs runs each, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)," \
  "$(date -u +%FT%TZ)"
printf '%-40s %9s %9s %9s\n' "command" "wall med" "wall min" "cpu med"
row "/bin/true (process start-up floor)" /bin/true
row "glint --version" "$glint" --version
row "glint check tiny.glint (32x24)" "$glint" check "$tmp/tiny.glint"
row "glint check examples/lights.glint" "$glint" check examples/lights.glint
row "glint render tiny.glint -o tiny.png" "$glint" render "$tmp/tiny.glint" -o "$tmp/tiny.png"
row "glint render tiny.glint -o tiny.exr" "$glint" render "$tmp/tiny.glint" -o "$tmp/tiny.exr"
if [[ -n $old ]]; then
  row "old glint --version (OIIO linked)" "$old" --version
  row "old glint check tiny.glint" "$old" check "$tmp/tiny.glint"
fi
row "oiiotool --version" oiiotool --version
row "ociocheck --help" ociocheck --help
