// Homogeneous clipping of one triangle (Sutherland–Hodgman) against the near and far planes and,
// where a vertex would leave the fixed-point range, the guard band. Does not project or snap.
#pragma once

#include <cstdint>

#include "glint/core/math.h"

namespace glint::raster {

// Plane bits, also used as per-vertex outcodes ("outside this plane").
enum ClipPlane : uint32_t {
  kClipNear = 1u << 0,  // z >= -w (also set when w <= 0 or a coordinate is not finite)
  kClipFar = 1u << 1,   // z <= w
  kClipGuardLeft = 1u << 2,
  kClipGuardRight = 1u << 3,
  kClipGuardBottom = 1u << 4,
  kClipGuardTop = 1u << 5,
};
inline constexpr uint32_t kClipAll = 0x3f;

// The result of clipping a triangle: a convex polygon with up to one extra vertex per plane.
inline constexpr int kMaxClipVertices = 3 + 6;

// Outcode of a clip-space vertex against the planes above. NaN coordinates fail every
// comparison and so flag the vertex for clipping, where the triangle is then dropped.
uint32_t clip_outcode(const vec4& v, float guard_band);

// Clips triangle (v[0], v[1], v[2]) against the planes in `planes`; writes the polygon, in the
// triangle's vertex order, to `out` and returns its vertex count (0, or 3 to kMaxClipVertices).
// An intersection is always computed from the inside vertex toward the outside one, so the two
// triangles of a shared edge produce bit-identical points on it.
int clip_triangle(const vec4 v[3], uint32_t planes, float guard_band, vec4 out[kMaxClipVertices]);

}  // namespace glint::raster
