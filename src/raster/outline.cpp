#include "glint/raster/outline.h"

#include <algorithm>
#include <cmath>

#include "glint/core/error.h"
#include "glint/core/parallel.h"

namespace glint::raster {
namespace {

constexpr uint32_t kNoObject = 0xffffffffu;

// What one sample shows, as the tests need it.
struct Seen {
  uint32_t object = kNoObject;  // kNoObject: background
  float distance = 0.0f;        // eye distance
  vec3 normal{0.0f};            // facing-corrected; zero when the normal test is off
};

struct Context {
  const VisibilityBuffer& vis;
  const OutlineInput& in;
  const OutlineParams& p;
  float normal_cos;

  Seen seen(size_t i) const {
    Seen s;
    const uint32_t id = vis.ids[i];
    if (id == kEmptySample) return s;
    const uint32_t tri = id & kTriangleIdMask;
    if (tri >= in.triangle_object.size()) return s;
    s.object = in.triangle_object[tri];
    const float z = vis.depth[i];
    const float n = p.near_plane, f = p.far_plane;
    // Inverse of GL's depth mapping: window z = (ndc + 1) / 2.
    s.distance = p.orthographic ? n + z * (f - n) : n * f / (f - z * (f - n));
    if (tri < in.face_normals.size())
      s.normal = (id & kBackFacingBit) ? -in.face_normals[tri] : in.face_normals[tri];
    return s;
  }

  bool enabled(uint32_t object) const {
    return object < in.object_enabled.size() && in.object_enabled[object] != 0;
  }

  bool discontinuous(const Seen& a, const Seen& b) const {
    if (a.object != b.object) return true;
    if (a.object == kNoObject) return false;
    const float lo = std::min(a.distance, b.distance), hi = std::max(a.distance, b.distance);
    if (hi - lo > p.depth_ratio * lo) return true;
    return glm::dot(a.normal, b.normal) < normal_cos;
  }

  // Whether sample i (showing `a`) is marked by its pair with sample j, j later in row-major
  // order when `j_later`.
  bool marks(const Seen& a, size_t i, size_t j, bool j_later) const {
    if (a.object == kNoObject) return false;
    const Seen b = seen(j);
    if (!enabled(a.object) && !enabled(b.object)) return false;
    if (!discontinuous(a, b)) return false;
    if (b.object == kNoObject) return true;
    const float za = vis.depth[i], zb = vis.depth[j];
    return za < zb || (za == zb && j_later);
  }
};

}  // namespace

void outline_coverage(const VisibilityBuffer& vis, const OutlineInput& input,
                      const OutlineParams& params, std::vector<float>& coverage) {
  const int W = vis.width, H = vis.height, S = vis.samples;
  const size_t n = size_t(std::max(W, 0)) * size_t(std::max(H, 0)) * size_t(std::max(S, 0));
  if (S < 1 || vis.ids.size() != n || vis.depth.size() != n)
    throw Error("raster: visibility buffer arrays do not match its size");
  coverage.assign(size_t(std::max(W, 0)) * size_t(std::max(H, 0)), 0.0f);
  if (W <= 0 || H <= 0) return;
  const bool normals = !input.face_normals.empty() && params.normal_angle_deg <= 180.0f;
  const float normal_cos =
      normals ? float(std::cos(double(params.normal_angle_deg) * 3.14159265358979323846 / 180.0))
              : -2.0f;
  const Context ctx{vis, input, params, normal_cos};
  par::parallel_for(par::blocked_range<int>(0, H, 8), [&](const par::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (int x = 0; x < W; ++x) {
        int marked = 0;
        for (int s = 0; s < S; ++s) {
          const size_t i = vis.index(x, y, s);
          const Seen a = ctx.seen(i);
          if (a.object == kNoObject) continue;
          const bool m = (x > 0 && ctx.marks(a, i, vis.index(x - 1, y, s), false)) ||
                         (x + 1 < W && ctx.marks(a, i, vis.index(x + 1, y, s), true)) ||
                         (y > 0 && ctx.marks(a, i, vis.index(x, y - 1, s), false)) ||
                         (y + 1 < H && ctx.marks(a, i, vis.index(x, y + 1, s), true));
          marked += m;
        }
        coverage[size_t(y) * size_t(W) + size_t(x)] = float(marked) / float(S);
      }
    }
  });
}

}  // namespace glint::raster
