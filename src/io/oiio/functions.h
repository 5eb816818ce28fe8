// The functions of the OpenImageIO module's table (io/oiio_module.h), one .cpp of io/oiio/ each
// group; module.cpp puts them in the table. Private to io/oiio/.
#pragma once

#include <string>
#include <vector>

#include "io/oiio_module.h"

namespace glint::io::oiio {

// image_file.cpp
std::string encode(const std::string& path, const PixelBlock& block,
                   std::vector<unsigned char>& bytes);
bool read_info(const std::string& path, ImageFileInfo& info, std::string& why);
bool read(const std::string& path, int channels, FloatImage& img, std::string& why);

// image_buf.cpp
bool resize(const FloatImage& src, int width, int height, FloatImage& out, std::string& why);
bool text_size(const std::string& text, int font_size, const std::string& font, TextExtent& extent,
               std::string& why);
bool render_text(FloatImage& img, int x, int baseline, const std::string& text, int font_size,
                 const std::string& font, const std::vector<float>& color, std::string& why);

}  // namespace glint::io::oiio
