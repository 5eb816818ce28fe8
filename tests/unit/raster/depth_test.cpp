// Depth: GL_LESS in submission order, and the depth plane against analytic window depth.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::at_pixel;
using test::Mesh;

TEST(Depth, NearerWinsInAnyOrderAndTiesGoToTheFirst) {
  const int w = 16, h = 16;
  auto quad_tri = [&](Mesh& m, float z) {
    return m.add_triangle(at_pixel(0, 0, z, w, h), at_pixel(16, 0, z, w, h),
                          at_pixel(0, 16, z, w, h));
  };
  {
    Mesh m;
    quad_tri(m, 0.7f);
    const uint32_t near = quad_tri(m, 0.3f);
    quad_tri(m, 0.5f);
    const VisibilityBuffer v = test::render(m.input(w, h, 4));
    EXPECT_EQ(v.ids[v.index(2, 2, 0)] & kTriangleIdMask, near);
    EXPECT_EQ(v.depth[v.index(2, 2, 0)], 0.3f);
    EXPECT_EQ(v.ids[v.index(15, 15, 3)], kEmptySample);
    EXPECT_EQ(v.depth[v.index(15, 15, 3)], 1.0f);
  }
  {
    Mesh m;
    const uint32_t first = quad_tri(m, 0.5f);
    quad_tri(m, 0.5f);
    const VisibilityBuffer v = test::render(m.input(w, h, 1));
    // The whole triangle: centres with x + y < 15 (x + y = 15 lies on its bottom-right edge).
    for (const auto& [x, y] : test::covered_pixels(v, first)) EXPECT_LT(x + y, 15);
    EXPECT_EQ(test::covered_pixels(v, first).size(), 120u);
  }
  {
    Mesh m;  // at the far plane (z_win = 1) nothing passes GL_LESS against the cleared 1.0
    quad_tri(m, 1.0f);
    EXPECT_TRUE(test::covered_pixels(test::render(m.input(w, h, 1)), 0).empty());
  }
}

// Intersecting planes: each sample shows whichever is nearer there.
TEST(Depth, IntersectingTriangles) {
  const int w = 32, h = 32;
  Mesh m;
  const uint32_t a = m.add_triangle(at_pixel(0, 0, 0.2f, w, h), at_pixel(32, 0, 0.8f, w, h),
                                    at_pixel(0, 32, 0.2f, w, h));  // z = 0.2 + 0.6·x/32
  const uint32_t b = m.add_triangle(at_pixel(0, 0, 0.6f, w, h), at_pixel(32, 0, 0.6f, w, h),
                                    at_pixel(0, 32, 0.6f, w, h));
  const VisibilityBuffer v = test::render(m.input(w, h, 1));
  for (int x = 0; x < 28; ++x) {
    const float za = 0.2f + 0.6f * (x + 0.5f) / 32.0f;
    if (std::abs(za - 0.6f) < 1e-3f) continue;
    EXPECT_EQ(v.ids[v.index(x, 2, 0)] & kTriangleIdMask, za < 0.6f ? a : b) << x;
  }
}

// A plane tilted away from a perspective camera: per-sample depth equals the window depth of
// the point where the sample's view ray meets the plane (z/w is affine in window space).
TEST(Depth, TiltedPlaneMatchesAnalyticWindowDepth) {
  const int w = 64, h = 64, n = 4;
  const float near = 1.0f, far = 20.0f;
  const mat4 proj = glm::perspective(glm::radians(50.0f), 1.0f, near, far);
  // The plane z = -4 - 0.8·x - 0.5·y (eye space), a quad larger than the view.
  auto eye = [](float x, float y) { return vec4(x, y, -4.0f - 0.8f * x - 0.5f * y, 1.0f); };
  Mesh m;
  m.add_triangle(proj * eye(-2.5f, -2.5f), proj * eye(2.5f, -2.5f), proj * eye(2.5f, 2.5f));
  m.add_triangle(proj * eye(-2.5f, -2.5f), proj * eye(2.5f, 2.5f), proj * eye(-2.5f, 2.5f));
  const VisibilityBuffer v = test::render(m.input(w, h, n));
  const double t = std::tan(glm::radians(25.0));
  const auto offsets = sample_offsets(n);
  int checked = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int s = 0; s < n; ++s) {
        const size_t i = v.index(x, y, s);
        if (v.ids[i] == kEmptySample) continue;
        const double dx = (2.0 * (x + offsets[size_t(s)].x) / w - 1.0) * t;
        const double dy = (1.0 - 2.0 * (y + offsets[size_t(s)].y) / h) * t;
        // Ray (dx, dy, -1)·k on the plane: -k = -4 - 0.8·dx·k - 0.5·dy·k.
        const double k = 4.0 / (1.0 - 0.8 * dx - 0.5 * dy);
        const double ze = -k;
        const double zn = (far + near) / (far - near) + 2.0 * far * near / ((far - near) * ze);
        // Snapping moves a vertex by up to 1/512 pixel; depth changes by < 1e-5 per pixel here.
        EXPECT_NEAR(v.depth[i], 0.5 * zn + 0.5, 2e-5) << x << "," << y << "," << s;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, w * h * n / 4);
}

}  // namespace
}  // namespace glint::raster
