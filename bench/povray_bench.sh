#!/usr/bin/env bash
# The issue-10 POV-Ray comparison: a 20-frame shininess sweep at 640x480 of a lit sphere,
# whole process against whole process, in the same run:
#   glint   glint sweep basic_phong.glint --param shininess=4:128:20 (PNG frames)
#   POV-Ray povray +Ibasic_anim.pov +W640 +H480 -A +WT2 -D +FN +KFI1 +KFF20 File_Gamma=1.0
#           (the same 20 shininess values, 4 + 124 * (i - 1) / 19, as one animation; the
#           scenes are ../shared/tools/glref/povray/basic.pov and basic_anim.pov)
#   floor   oiiotool --version (loading OpenImageIO's libraries and nothing else)
# ROUNDS rounds interleaved, medians of wall and CPU (user + system) seconds, the load average
# at the start of each round. glint's scene is tests/conformance/glint/basic_phong.glint with
# its shininess made a parameter.
#   bench/povray_bench.sh [BUILD_DIR] [POV_DIR]   (ROUNDS=5)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
povdir=${2:-../shared/tools/glref/povray}
glint="$(pwd)/$build/glint"
rounds=${ROUNDS:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v povray >/dev/null || { echo "povray is not installed (apt-get install povray)"; exit 1; }

cp "$povdir/basic.pov" "$povdir/basic_anim.pov" "$work/"
scene="$work/sphere.glint"
sed -e 's/shininess [0-9.]*/shininess $shininess/' -e 's/^glint 1$/glint 1\nparam shininess = 32/' \
  tests/conformance/glint/basic_phong.glint >"$scene"
grep -q 'param shininess' "$scene"

# shellcheck source=bench/timing.sh
source bench/timing.sh  # the scripts run from the repository root
ratio() { echo "scale=1; $1 / $2" | bc; }

loads=()
for ((r = 1; r <= rounds; r++)); do
  loads+=("$(cut -d' ' -f1 /proc/loadavg)")
  timed floor oiiotool --version >/dev/null
  rm -rf "$work/glint"
  timed glint "$glint" sweep "$scene" --param 'shininess=4:128:20' -o "$work/glint/f_{#}.png" -q
  rm -rf "$work/pov" && mkdir "$work/pov"
  (cd "$work" && timed pov povray +Ibasic_anim.pov +W640 +H480 -A +WT2 -D +FN +KFI1 +KFF20 \
    File_Gamma=1.0 "+O$work/pov/f.png" >/dev/null 2>&1)
done
echo "glint frames: $(ls "$work/glint" | wc -l), POV-Ray frames: $(ls "$work/pov" | wc -l)"
echo "cores: $(nproc); load average at the start of each round: ${loads[*]}; medians of $rounds rounds"
echo "oiiotool --version (floor): wall $(wall floor) s, cpu $(cpu floor) s"
echo "glint sweep, 20 frames:     wall $(wall glint) s, cpu $(cpu glint) s"
echo "POV-Ray 3.7, 20 frames:     wall $(wall pov) s, cpu $(cpu pov) s"
echo "POV-Ray / glint: wall $(ratio "$(wall pov)" "$(wall glint)")x," \
  "cpu $(ratio "$(cpu pov)" "$(cpu glint)")x (target: at least 10x)"
