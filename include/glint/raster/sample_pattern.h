// Sample positions inside a pixel for 1, 4 (rotated grid) and 16 samples per pixel.
// Does not rasterize.
#pragma once

#include <span>

#include "glint/core/math.h"

namespace glint::raster {

// Offsets from the pixel's top-left corner in pixels, in [0, 1); with 1 sample the offset is
// (0.5, 0.5), the pixel centre. Offsets are multiples of 1/256 so they are exact in the
// 8-bit sub-pixel grid. Returns an empty span for an unsupported count.
std::span<const vec2> sample_offsets(int samples);

bool is_supported_sample_count(int samples);

}  // namespace glint::raster
