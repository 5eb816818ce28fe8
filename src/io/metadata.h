// glint's metadata in every image format. PNG and EXR store any string attribute (text chunks,
// header attributes); OIIO's TIFF and JPEG writers keep only the attributes they know, so there
// glint's own ("glint:*") travel as lines of the ImageDescription (TIFF tag, JPEG comment),
// which the reader unpacks again. OIIO also labels every EXR "Linear" and every JPEG "sRGB" on
// read, whatever was written: the reader takes glint:colorspace, stored in every format, as
// the file's oiio:ColorSpace instead. Private to io/.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "glint/io/image_writer.h"

namespace glint::io {

using Attributes = std::vector<std::pair<std::string, std::string>>;

// The first line of a packed ImageDescription.
inline constexpr const char* kPackedHeader = "glint metadata";

// `attributes` as written to a file of `format`: unchanged for PNG and EXR; for TIFF and JPEG,
// every "glint:*" attribute moved into one ImageDescription, "glint metadata" then a
// "KEY=VALUE" line each (backslash and newline escaped as \\ and \n).
Attributes attributes_for(ImageFormat format, Attributes attributes);

// The inverse on what a file gave back: a packed ImageDescription's lines become attributes
// again (the description itself is dropped), and glint:colorspace, when present, replaces
// oiio:ColorSpace.
void unpack_attributes(Attributes& attributes);

}  // namespace glint::io
