#!/usr/bin/env bash
# Regenerates the examples gallery: renders every scene of examples/ with `glint batch` into
# OUT (default out/), assembles the debug-layers strip (scripts/debug_strip.sh), renders the
# sweep examples' frames and contact sheets (examples/sweeps.sh, into OUT/sweeps/), writes a
# 320-pixel-wide thumbnail of each image to examples/gallery/ (oiiotool --resize; a sweep
# example is shown by its contact sheet, the debug-layers example by its strip) and
# examples/README.md, whose text for each example is the scene file's opening comment.
# With --update-references it also copies the full-size renders to tests/scenes/examples/
# and the sweeps' frames and sheets to tests/scenes/examples/sweeps/, the golden images that
# tests/unit/examples/examples_test.cpp compares with (do that only for a change you can
# explain, and commit only the references of the examples you changed; see
# tests/scenes/examples/README.md).
# Usage: scripts/make_gallery.sh [--update-references] [GLINT] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
update_refs=0
if [[ ${1:-} == --update-references ]]; then
  update_refs=1
  shift
fi
glint=${1:-build/glint}
out=${2:-out}

# The gallery's order: the shading lecture, then the tours. An example not listed here is
# added at the end, in name order.
order=(
  light_ambient light_point_attenuation light_directional spot_cutoff spot_exponent
  spot_exponent_sweep lambert shininess shininess_sweep tessellation sphere_normals
  gouraud_highlight mach_bands two_sided_off two_sided_on normals_scale local_viewer_off
  local_viewer_on debug_layers
  npr_silhouettes npr_creases npr_gooch npr_gooch_lines npr_cel npr_vs_phong
  shading_models lights spot_ball gltf_truck
)
# Thumbnail width in pixels; the debug strip is seven panels wide and the contact sheets
# three frames wide, and they get more.
thumb_width=320
strip_width=960
sheet_width=480

"$glint" batch examples -o "$out" -j 2 --quiet
bash scripts/debug_strip.sh "$glint" "$out" >/dev/null
rm -rf "$out/sweeps"
bash examples/sweeps.sh "$glint" "$out"

names=("${order[@]}")
for scene in examples/*.glint; do
  name=$(basename "$scene" .glint)
  if [[ ! " ${order[*]} " == *" $name "* ]]; then
    echo "make_gallery: $name is not in the gallery order; added at the end" >&2
    names+=("$name")
  fi
done

mkdir -p examples/gallery
rm -f examples/gallery/*.png
readme=examples/README.md
{
  echo "# Examples"
  echo
  echo "Each scene teaches one idea of the shading lecture glint follows. \`bash scripts/build.sh\`"
  echo "renders them all into \`out/\` (\`glint batch examples -o out\`; the files under"
  echo "\`include/\` are only included), and the test suite renders each one and compares it with"
  echo "its reference in \`tests/scenes/examples/\`. This page is written by"
  echo "\`scripts/make_gallery.sh\` from the scenes' opening comments: edit those, not this file."
  echo
  echo "The two \`_sweep\` scenes are shown by their labelled contact sheets: \`examples/sweeps.sh\`"
  echo "(which \`scripts/build.sh\` runs too) renders each with \`glint sweep\`, one frame per value,"
  echo "into \`out/sweeps/\`."
  for name in "${names[@]}"; do
    scene=examples/$name.glint
    [[ -f $scene ]] || { echo "make_gallery: no $scene" >&2; exit 1; }
    image=$out/$name.png
    width=$thumb_width
    if [[ $name == debug_layers ]]; then
      image=$out/debug_layers_strip.png
      width=$strip_width
    elif [[ $name == *_sweep ]]; then
      image=$out/sweeps/${name}_sheet.png
      width=$sheet_width
    fi
    oiiotool "$image" --resize "${width}x0" -o "examples/gallery/$name.png"
    if ((update_refs)); then
      mkdir -p tests/scenes/examples
      cp "$out/$name.png" "tests/scenes/examples/$name.png"
    fi
    echo
    echo "## [$name.glint]($name.glint)"
    echo
    echo "![$name](gallery/$name.png)"
    echo
    # The opening comment: the // lines after the version line, up to the first other line.
    awk 'NR == 1 { next } /^\/\// { sub(/^\/\/ ?/, ""); print; next } { exit }' "$scene"
  done
} >"$readme"
if ((update_refs)); then
  rm -rf tests/scenes/examples/sweeps
  mkdir -p tests/scenes/examples/sweeps
  cp "$out"/sweeps/*.png tests/scenes/examples/sweeps/
fi
echo "wrote $readme and examples/gallery/ (${#names[@]} images)"
