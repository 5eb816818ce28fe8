#!/usr/bin/env bash
# Renders examples/debug_layers.glint to an EXR with its debug layers (--debug-layers, and
# --debug-light key) and lays them out as one strip PNG with oiiotool: the image, the
# ambient, diffuse and specular terms, then the light "key"'s n·l, spot factor and
# attenuation. Every panel is shown through the sRGB transfer function, unscaled (the terms
# are unclamped, so values above 1 clip to white; the light factors lie in [0, 1]).
# Usage: scripts/debug_strip.sh [GLINT] [OUT_DIR]   (defaults: build/glint, out)
set -euo pipefail
cd "$(dirname "$0")/.."
glint=${1:-build/glint}
out=${2:-out}
mkdir -p "$out"
exr="$out/debug_layers_terms.exr"
"$glint" render examples/debug_layers.glint --debug-layers --debug-light key -o "$exr" --quiet

# Panel size: a quarter of the 640x360 image in each direction would be too small to read.
panel=256x144
# Labels need a TrueType font; without DejaVu (fonts-dejavu-core) the panels go unlabelled.
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf

args=()
# panel CHANNELS LABEL: one panel from the EXR, its channels as R,G,B.
add_panel() {
  args+=("$exr" --ch "$1" --colorconvert linear sRGB --resize "$panel")
  if [[ -f "$font" ]]; then
    args+=("--text:x=6:y=20:size=15:color=1,1,1:font=$font" "$2")
  fi
}
add_panel R,G,B "image"
add_panel ambient.R,ambient.G,ambient.B "ambient"
add_panel diffuse.R,diffuse.G,diffuse.B "diffuse"
add_panel specular.R,specular.G,specular.B "specular"
add_panel light.n_dot_l,light.n_dot_l,light.n_dot_l "key: n.l"
add_panel light.spot,light.spot,light.spot "key: spot"
add_panel light.attenuation,light.attenuation,light.attenuation "key: attenuation"
oiiotool "${args[@]}" --mosaic:pad=2 7x1 -o "$out/debug_layers_strip.png"
echo "wrote $out/debug_layers_strip.png"
