// The visibility buffer: per sample, the id of the visible triangle (with its facing) and its
// depth. Written by the rasterizer, read by the shading pass; kept so that a shading-only
// change re-shades without rasterizing again. Does not hold colours.
#pragma once

#include <cstddef>
#include <cstdint>

#include "glint/core/huge_pages.h"

namespace glint::raster {

// Triangle ids address RasterInput::indices / 3; the top bit marks a back-facing triangle
// (clockwise in window space), which two-sided lighting needs.
inline constexpr uint32_t kEmptySample = 0xffffffffu;
inline constexpr uint32_t kBackFacingBit = 0x80000000u;
inline constexpr uint32_t kTriangleIdMask = 0x7fffffffu;

struct VisibilityBuffer {
  int width = 0;
  int height = 0;
  int samples = 1;
  // Sample s of pixel (x, y) is at index (y * width + x) * samples + s; rows top-down.
  // On huge pages: frame-sized, written once per frame (huge_pages.h).
  FrameVector<uint32_t> ids;  // triangle id | kBackFacingBit, or kEmptySample
  FrameVector<float> depth;   // window-space depth in [0, 1] (GL's default depth range)

  size_t index(int x, int y, int s) const {
    return (size_t(y) * size_t(width) + size_t(x)) * size_t(samples) + size_t(s);
  }
};

VisibilityBuffer make_visibility(int width, int height, int samples);

}  // namespace glint::raster
