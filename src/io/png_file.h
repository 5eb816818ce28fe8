// PNG files with libpng directly, not through the OpenImageIO module: a PNG is glint's commonest
// output (every sweep frame, batch and preview image), and OIIO's ~260 libraries cost 0.3-0.5 s
// to load, more than rendering and encoding a small scene. The encoder stores what OIIO 2.4's
// PNG writer would for the same block (the same libpng settings, hence the same compressed
// pixels; the string attributes as tEXt chunks in order; the sRGB or gAMA chunks for the
// colour-space names OIIO marks that way) except OIIO's oFFs chunk of offset (0, 0), the
// default, so OIIO reads it back identically. The header reader serves the batch's up-to-date
// check (the metadata of outputs glint wrote) without the module. Private to io/.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/io/image_reader.h"
#include "io/pixel_block.h"

namespace glint::io {

// Encodes an 8- or 16-bit RGB or RGBA `block` (data_type == file_type) into `bytes`; returns
// why not (libpng's message), or empty.
std::string encode_png(const PixelBlock& block, std::vector<unsigned char>& bytes);

// The header and text chunks of `path` when it is an 8- or 16-bit RGB or RGBA PNG (what glint
// writes) that libpng reads without complaint; nullopt for anything else (another file type, a
// grey or palette PNG, a damaged file), which the caller reads with OIIO instead, for OIIO's
// channel conventions and error messages. The metadata are the text chunks before the pixels,
// in file order, as OIIO reports them (without OIIO's unpacking; see io/metadata.h).
std::optional<ImageFileInfo> read_png_info(const std::string& path);

}  // namespace glint::io
