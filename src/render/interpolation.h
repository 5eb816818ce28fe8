// From the visibility buffer to surface points: perspective-correct barycentrics of a frame
// triangle at a window point, and interpolation of per-vertex attributes with them.
// Internal to render/ (shade/ never sees triangles or the raster).
#pragma once

#include <cmath>

#include "render/visible_frame.h"

namespace glint::render {

// Perspective-correct barycentrics of the ORIGINAL (unclipped) triangle at window point
// `pos` (buffer pixels, rows top-down), from its clip-space vertices. With
// a_i = x_i - x_ndc·w_i and e_i = y_i - y_ndc·w_i the weights b satisfy a·b = e·b = 0 and
// sum to 1, so b ∝ a × e; this holds for any w sign, so clipped triangles need no
// attributes of their own. Double precision keeps slivers and huge triangles stable.
inline glm::dvec3 barycentrics(const VisibleFrame& f, uint32_t tri, vec2 pos, float width,
                               float height) {
  const vec4& c0 = f.clip[f.indices[3 * tri + 0]];
  const vec4& c1 = f.clip[f.indices[3 * tri + 1]];
  const vec4& c2 = f.clip[f.indices[3 * tri + 2]];
  const double xn = 2.0 * double(pos.x) / double(width) - 1.0;
  const double yn = 1.0 - 2.0 * double(pos.y) / double(height);
  const glm::dvec3 a(c0.x - xn * c0.w, c1.x - xn * c1.w, c2.x - xn * c2.w);
  const glm::dvec3 e(c0.y - yn * c0.w, c1.y - yn * c1.w, c2.y - yn * c2.w);
  glm::dvec3 b = glm::cross(a, e);
  const double sum = b.x + b.y + b.z;
  if (sum == 0.0 || !std::isfinite(sum)) return glm::dvec3(1.0 / 3.0);
  return b * (1.0 / sum);
}

template <class Array>
inline auto interpolate(const Array& attr, const uint32_t* idx, const glm::dvec3& b) {
  using T = typename Array::value_type;
  return T(float(b.x) * attr[idx[0]] + float(b.y) * attr[idx[1]] + float(b.z) * attr[idx[2]]);
}

}  // namespace glint::render
