#include "raster/clip.h"

#include <cmath>

namespace glint::raster {

namespace {

// Signed distance-like value of v to plane p; inside where >= 0.
float plane_value(const vec4& v, int p, float g) {
  switch (p) {
    case 0:
      return v.z + v.w;
    case 1:
      return v.w - v.z;
    case 2:
      return v.x + g * v.w;
    case 3:
      return g * v.w - v.x;
    case 4:
      return v.y + g * v.w;
    default:
      return g * v.w - v.y;
  }
}

}  // namespace

uint32_t clip_outcode(const vec4& v, float g) {
  uint32_t c = 0;
  // Written as "not inside" so that NaN lands outside.
  if (!(v.z >= -v.w) || !(v.w > 0.0f)) c |= kClipNear;
  if (!(v.z <= v.w)) c |= kClipFar;
  if (!(v.x >= -g * v.w)) c |= kClipGuardLeft;
  if (!(v.x <= g * v.w)) c |= kClipGuardRight;
  if (!(v.y >= -g * v.w)) c |= kClipGuardBottom;
  if (!(v.y <= g * v.w)) c |= kClipGuardTop;
  return c;
}

int clip_triangle(const vec4 v[3], uint32_t planes, float g, vec4 out[kMaxClipVertices]) {
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(v[i][k])) return 0;
    }
  }
  // Room for rounding to make a plane cut a near-degenerate polygon more than twice; such a
  // polygon is dropped rather than overflowing.
  constexpr int kCap = 2 * kMaxClipVertices;
  vec4 buf[2][kCap];
  int n = 3;
  for (int i = 0; i < 3; ++i) buf[0][i] = v[i];
  int cur = 0;
  for (int p = 0; p < 6 && n > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    const vec4* src = buf[cur];
    vec4* dst = buf[cur ^ 1];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const vec4& a = src[i];
      const vec4& b = src[i + 1 == n ? 0 : i + 1];
      const float da = plane_value(a, p, g), db = plane_value(b, p, g);
      const bool ina = da >= 0.0f, inb = db >= 0.0f;
      if (m + 2 > kCap) return 0;
      if (ina) dst[m++] = a;
      if (ina != inb) {
        // From the inside vertex toward the outside one, whatever the edge's direction.
        const vec4& in = ina ? a : b;
        const vec4& outv = ina ? b : a;
        const float din = ina ? da : db, dout = ina ? db : da;
        const float t = din / (din - dout);
        dst[m++] = in + t * (outv - in);
      }
    }
    n = m;
    cur ^= 1;
  }
  if (n < 3 || n > kMaxClipVertices) return 0;
  for (int i = 0; i < n; ++i) out[i] = buf[cur][i];
  return n;
}

}  // namespace glint::raster
