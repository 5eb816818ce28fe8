// Clipping: triangles far larger than the screen (guard band), and triangles crossing the near
// and far planes, against analytic coverage.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::Mesh;

TEST(GuardBand, HugeTrianglesCoverTheScreenExactlyOnce) {
  const int w = 64, h = 48;
  for (float scale : {3.0f, 50.0f, 1e6f}) {  // inside the guard band, and beyond it
    for (float wc : {1.0f, 0.25f, 7.0f}) {
      Mesh m;  // a quad of two triangles around the whole screen, shared diagonal through it
      const vec4 a(-scale * wc, -scale * wc, 0.0f, wc), b(scale * wc, -scale * wc, 0.0f, wc);
      const vec4 c(scale * wc, scale * wc, 0.0f, wc), d(-scale * wc, scale * wc, 0.0f, wc);
      m.add_triangle(a, b, c);
      m.add_triangle(a, c, d);
      for (int n : {1, 4}) {
        const std::vector<int> hits = test::hits_per_sample(m, w, h, n);
        int wrong = 0;
        for (int k : hits) wrong += k != 1;
        EXPECT_EQ(wrong, 0) << "scale " << scale << " w " << wc << " samples " << n;
      }
    }
  }
}

// A huge triangle with one edge across the screen: samples on the far side of the line
// y = 0.3·x + 10.3 (buffer pixels) are covered, exactly as the analytic half-plane says,
// whether or not the other vertices need guard-band clipping.
TEST(GuardBand, HalfPlaneEdgeMatchesTheLine) {
  const int w = 64, h = 64;
  for (float far : {100.0f, 1e5f}) {
    Mesh m;
    auto at = [&](double x, double y) {
      return vec4(float(2.0 * x / w - 1.0), float(1.0 - 2.0 * y / h), 0.0f, 1.0f);
    };
    // Two points on the line far to the left and right, a third far below it.
    m.add_triangle(at(-far, 0.3 * -far + 10.3), at(far, 0.3 * far + 10.3), at(0.0, 10.0 * far));
    const VisibilityBuffer v = test::render(m.input(w, h, 1));
    int checked = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double d = (y + 0.5) - (0.3 * (x + 0.5) + 10.3);
        if (std::abs(d) < 0.02) continue;  // within snapping error of the line
        ++checked;
        EXPECT_EQ(v.ids[v.index(x, y, 0)] != kEmptySample, d > 0) << x << "," << y << " " << far;
      }
    }
    EXPECT_GT(checked, w * h - 2 * w);
  }
}

// A floor quad from behind the camera to beyond the far plane, seen in perspective: its
// coverage is the set of pixel centres whose view ray hits the floor inside the quad and the
// depth range, and its depth the ray's hit point's window depth.
TEST(NearPlane, FloorCrossingNearAndFarPlanes) {
  const int w = 128, h = 96;
  const float fovy = glm::radians(60.0f), aspect = float(w) / float(h);
  const float near = 0.5f, far = 30.0f;
  const mat4 proj = glm::perspective(fovy, aspect, near, far);
  // Floor y = -1, x in [-20, 20], z from +10 (behind the eye) to -50 (beyond the far plane).
  const vec4 p0 = proj * vec4(-20, -1, 10, 1), p1 = proj * vec4(20, -1, 10, 1);
  const vec4 p2 = proj * vec4(20, -1, -50, 1), p3 = proj * vec4(-20, -1, -50, 1);
  ASSERT_LT(p0.w, 0.0f);  // behind the camera
  Mesh m;
  const uint32_t t0 = m.add_triangle(p0, p1, p2, Cull::back);
  const uint32_t t1 = m.add_triangle(p0, p2, p3, Cull::back);
  const VisibilityBuffer v = test::render(m.input(w, h, 1));

  const double ty = std::tan(double(fovy) / 2.0), tx = ty * double(aspect);
  // Coverage of buffer point (x, y) in pixels, and the eye-space z of the hit.
  auto hit = [&](double x, double y, double& ze) {
    const double dx = (2.0 * x / w - 1.0) * tx, dy = (1.0 - 2.0 * y / h) * ty;
    if (dy >= 0.0) return false;
    const double t = -1.0 / dy;  // ray (dx, dy, -1)·t meets y = -1
    ze = -t;
    return std::abs(t * dx) <= 20.0 && -ze <= far && -ze >= near;
  };
  int checked = 0, covered = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double ze = 0.0, unused = 0.0;
      const bool want = hit(x + 0.5, y + 0.5, ze);
      // Skip centres within 0.01 pixel of a coverage boundary (snapping moves edges that much).
      bool ambiguous = false;
      for (double ox : {-0.01, 0.01}) {
        for (double oy : {-0.01, 0.01})
          ambiguous |= hit(x + 0.5 + ox, y + 0.5 + oy, unused) != want;
      }
      if (ambiguous) continue;
      ++checked;
      const uint32_t id = v.ids[v.index(x, y, 0)];
      ASSERT_EQ(id != kEmptySample, want) << x << "," << y;
      if (!want) continue;
      ++covered;
      // Front-facing (the floor seen from above is counter-clockwise) and an original id.
      EXPECT_TRUE(id == t0 || id == t1) << id;
      const double zn = (far + near) / (far - near) + 2.0 * far * near / ((far - near) * ze);
      EXPECT_NEAR(v.depth[v.index(x, y, 0)], 0.5 * zn + 0.5, 2e-4) << x << "," << y;
    }
  }
  EXPECT_GT(checked, w * h * 9 / 10);
  EXPECT_GT(covered, w * h / 4);
}

// The same floor as a 12×12 grid of quads, many cut by the near plane or lying behind the eye:
// clipped neighbours stay watertight, every sample is covered at most once, and the union
// matches the single quad's coverage.
TEST(NearPlane, ClippedMeshStaysWatertight) {
  const int w = 128, h = 96;
  const mat4 proj = glm::perspective(glm::radians(60.0f), float(w) / float(h), 0.5f, 30.0f);
  Mesh grid;
  const int n = 12;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float x = -20.0f + 40.0f * float(i) / n, z = 10.0f - 60.0f * float(j) / n;
      const bool inner = i > 0 && i < n && j > 0 && j < n;  // irregular inside, straight outline
      grid.add_vertex(proj * vec4(x + (inner ? 0.37f * float(j % 3) : 0.0f), -1.0f, z, 1.0f));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      grid.add_triangle(a, b, d);
      grid.add_triangle(a, d, c);
    }
  }
  Mesh quad;  // the grid's outline
  quad.clip = {grid.clip[0], grid.clip[size_t(n)], grid.clip.back(),
               grid.clip[size_t(n * (n + 1))]};
  quad.add_triangle(0, 1, 2);
  quad.add_triangle(0, 2, 3);
  for (int samples : {1, 4}) {
    const std::vector<int> hits = test::hits_per_sample(grid, w, h, samples);
    const VisibilityBuffer q = test::render(quad.input(w, h, samples));
    int multiple = 0, differ = 0;
    for (size_t i = 0; i < hits.size(); ++i) {
      multiple += hits[i] > 1;
      differ += (hits[i] == 1) != (q.ids[i] != kEmptySample);
    }
    EXPECT_EQ(multiple, 0) << samples;
    // Equal: the grid's outer vertices lie on the quad's edges (snapped one by one, they could
    // move a sample within 1/256 pixel of the outline across it; none is that close here).
    EXPECT_EQ(differ, 0) << samples;
  }
}

// A triangle entirely behind the camera, or entirely beyond the far plane, draws nothing.
TEST(NearPlane, TrianglesOutsideTheDepthRangeAreDropped) {
  Mesh m;
  m.add_triangle(vec4(-1, -1, 0, -1), vec4(1, -1, 0, -1), vec4(0, 1, 0, -1));
  m.add_triangle(vec4(-1, -1, 2, 1), vec4(1, -1, 2, 1), vec4(0, 1, 2, 1));
  m.add_triangle(vec4(-1, -1, NAN, 1), vec4(1, -1, 0, 1), vec4(0, 1, 0, 1));
  EXPECT_EQ(setup_triangle_count(*setup(m.input(32, 32, 1))), 0u);
}

}  // namespace
}  // namespace glint::raster
