// Compares a rendered image with a committed golden image within the golden tolerance:
// every channel within one 8-bit code value, and at most 0.1% of the pixels different at
// all. glint's output is bit for bit the same at any thread count; the tolerance only absorbs
// floating-point contraction (FMA) differences between compilers and machines. Used by the
// golden tests (tests/unit/scene/gltf_golden_test.cpp, tests/unit/examples/). Header-only,
// test code only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "glint/core/image.h"

namespace glint::test {

// One 8-bit code value, plus a little for the float that reads it back.
constexpr float kGoldenMaxChannelDiff = 1.0f / 255.0f + 1e-6f;
// At most 0.1% of the pixels may differ at all.
constexpr double kGoldenMaxDifferingFraction = 0.001;

struct ImageDifference {
  float worst = 0.0f;    // the largest difference of one channel
  size_t differing = 0;  // pixels with any channel different
  size_t pixels = 0;     // pixels compared
};

// The images must have the same size and channel count (check that first).
inline ImageDifference compare_images(const FloatImage& got, const FloatImage& want) {
  ImageDifference d;
  const size_t c = size_t(got.channels());
  d.pixels = size_t(got.width) * size_t(got.height);
  for (size_t p = 0; p < d.pixels; ++p) {
    bool differs = false;
    for (size_t k = 0; k < c; ++k) {
      const float diff = std::abs(got.pixels[p * c + k] - want.pixels[p * c + k]);
      d.worst = std::max(d.worst, diff);
      differs = differs || diff > 0.0f;
    }
    d.differing += differs ? 1 : 0;
  }
  return d;
}

}  // namespace glint::test
