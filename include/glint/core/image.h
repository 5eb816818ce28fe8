// A float image with named channels: what the renderer hands over (scene-linear RGBA plus
// optional debug layers) and what colour management and image output consume.
// Rows top-down, channels interleaved. Does not know colour spaces or files.
#pragma once

#include <string>
#include <vector>

#include "glint/core/huge_pages.h"

namespace glint {

struct FloatImage {
  int width = 0;
  int height = 0;
  // e.g. {"R","G","B","A"}; debug layers use EXR layer names such as "diffuse.R".
  std::vector<std::string> channel_names;
  // width * height * channel_names.size(); frame-sized, so on huge pages (huge_pages.h), and
  // resize() does not zero-fill.
  FrameVector<float> pixels;

  int channels() const { return int(channel_names.size()); }
  float* pixel(int x, int y) {
    return pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * size_t(channels());
  }
  const float* pixel(int x, int y) const {
    return pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * size_t(channels());
  }
};

}  // namespace glint
