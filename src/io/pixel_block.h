// Pixels packed for a file: io/ validates an image, chooses and quantises its channels into a
// PixelBlock, and hands it to an encoder (io/png_file.h for PNG, the OpenImageIO module of
// io/oiio_module.h for the other formats). Private to io/.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "glint/io/image_writer.h"

namespace glint::io {

// Pixels ready for a file: io/ has validated the image and chosen and packed the channels.
struct PixelBlock {
  int width = 0;
  int height = 0;
  std::vector<std::string> channel_names;
  int alpha_channel = -1;                    // index into channel_names, or -1
  PixelType file_type = PixelType::float32;  // stored in the file
  PixelType data_type = PixelType::float32;  // of `data`: float32, uint8 or uint16
  const void* data = nullptr;                // width * height * channels, interleaved
  const char* compression = nullptr;         // EXR: OIIO's "compression" attribute, or null
  int png_level = -1;                        // PNG: zlib level 0-9; -1: libpng's default
  int png_filter = -1;  // PNG: libpng filter mask (PNG_FILTER_UP, ...); -1: libpng's adaptive
  std::vector<std::pair<std::string, std::string>> attributes;  // string attributes, in order
};

}  // namespace glint::io
