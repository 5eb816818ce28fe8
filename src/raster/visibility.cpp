#include "glint/raster/visibility.h"

namespace glint::raster {

VisibilityBuffer make_visibility(int width, int height, int samples) {
  VisibilityBuffer v;
  v.width = width;
  v.height = height;
  v.samples = samples;
  const size_t n = size_t(width) * size_t(height) * size_t(samples);
  v.ids.assign(n, kEmptySample);
  v.depth.assign(n, 1.0f);
  return v;
}

}  // namespace glint::raster
