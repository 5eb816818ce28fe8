#include "glint/raster/sample_pattern.h"

#include <array>

namespace glint::raster {

namespace {

// Both multi-sample patterns are Direct3D's standard ones (D3D11_STANDARD_MULTISAMPLE_PATTERN),
// given there in 1/16 pixel from the centre with y down, the same orientation as our rows. Each
// is n-rooks: no two samples share a row or a column of the 16×16 (resp. 4 distinct of 16)
// grid, so a near-horizontal or near-vertical edge still sees `samples` coverage levels.
constexpr vec2 at16(int x, int y) {
  return vec2(0.5f + float(x) / 16.0f, 0.5f + float(y) / 16.0f);
}

constexpr std::array<vec2, 1> kPattern1 = {vec2(0.5f, 0.5f)};

// 4×: the rotated grid (a 2×2 grid turned by atan(1/2)).
constexpr std::array<vec2, 4> kPattern4 = {at16(-2, -6), at16(6, -2), at16(-6, 2), at16(2, 6)};

// 16×: a 16-rooks pattern (every x and every y in -8..7 used once).
constexpr std::array<vec2, 16> kPattern16 = {
    at16(1, 1),  at16(-1, -3), at16(-3, 2), at16(4, -1), at16(-5, -2), at16(2, 5),
    at16(5, 3),  at16(3, -5),  at16(-2, 6), at16(0, -7), at16(-4, -6), at16(-6, 4),
    at16(-8, 0), at16(7, -4),  at16(6, 7),  at16(-7, -8)};

}  // namespace

std::span<const vec2> sample_offsets(int samples) {
  switch (samples) {
    case 1:
      return kPattern1;
    case 4:
      return kPattern4;
    case 16:
      return kPattern16;
    default:
      return {};
  }
}

bool is_supported_sample_count(int samples) {
  return samples == 1 || samples == 4 || samples == 16;
}

}  // namespace glint::raster
