// Coverage and the bottom-left fill rule (llvmpipe's into an FBO, frame_setup.h): shared edges
// drawn exactly once, edges on sample positions, slivers and sub-pixel triangles.
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::at_pixel;
using test::Mesh;
using PixelSet = std::set<std::pair<int, int>>;

PixelSet as_set(const std::vector<std::pair<int, int>>& v) {
  return PixelSet(v.begin(), v.end());
}

PixelSet rect(int x0, int y0, int x1, int y1) {  // inclusive
  PixelSet r;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) r.insert({x, y});
  }
  return r;
}

class SamplesTest : public testing::TestWithParam<int> {};

// A fan around a vertex that sits exactly on a pixel centre, out to a polygon around the whole
// screen: every sample is covered by exactly one triangle.
TEST_P(SamplesTest, FanCoversEverySampleExactlyOnce) {
  const int w = 128, h = 128, n = GetParam();
  for (float radius : {150.0f, 1000.0f}) {  // inside the guard band, and clipped against it
    Mesh m;
    const uint32_t centre = m.add_vertex(at_pixel(40.5f, 70.5f, 0.5f, w, h));
    const int k = 37;
    std::vector<uint32_t> ring;
    for (int i = 0; i < k; ++i) {
      const double a = 2.0 * std::numbers::pi * i / k + 0.1;
      ring.push_back(m.add_vertex(at_pixel(float(64 + radius * std::cos(a)),
                                           float(64 + radius * std::sin(a)), 0.5f, w, h)));
    }
    for (int i = 0; i < k; ++i) m.add_triangle(centre, ring[size_t(i)], ring[size_t((i + 1) % k)]);
    const std::vector<int> hits = test::hits_per_sample(m, w, h, n);
    int wrong = 0;
    for (int c : hits) wrong += c != 1;
    EXPECT_EQ(wrong, 0) << "radius " << radius;
  }
}

// A jittered grid mesh whose vertices sit on pixel centres, pixel corners and random sub-pixel
// positions: horizontal, vertical and diagonal shared edges, each sample covered exactly once.
TEST_P(SamplesTest, MeshCoversEverySampleExactlyOnce) {
  const int w = 96, h = 80, n = GetParam();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> jitter(-300, 300);
  const int gx = 13, gy = 11;
  Mesh m;
  for (int j = 0; j < gy; ++j) {
    for (int i = 0; i < gx; ++i) {
      // Boundary vertices lie outside the screen; inner ones alternate between exact pixel
      // centres / corners (axis-aligned edges through samples) and jittered positions.
      float x = -4.0f + float(i) * float(w + 8) / float(gx - 1);
      float y = -4.0f + float(j) * float(h + 8) / float(gy - 1);
      if (i > 0 && i < gx - 1 && j > 0 && j < gy - 1) {
        if ((i + j) % 3 == 0) {
          x = std::floor(x) + 0.5f, y = std::floor(y) + 0.5f;
        } else if ((i + j) % 3 == 1) {
          x = std::floor(x), y = std::floor(y);
        } else {
          x += float(jitter(rng)) / 256.0f, y += float(jitter(rng)) / 256.0f;
        }
      }
      m.add_vertex(at_pixel(x, y, 0.25f, w, h));
    }
  }
  for (int j = 0; j + 1 < gy; ++j) {
    for (int i = 0; i + 1 < gx; ++i) {
      const uint32_t a = uint32_t(j * gx + i), b = a + 1, c = a + uint32_t(gx), d = c + 1;
      if ((i + j) % 2) {
        m.add_triangle(a, b, d);
        m.add_triangle(a, d, c);
      } else {
        m.add_triangle(a, b, c);
        m.add_triangle(c, b, d);  // opposite winding: must not matter with Cull::none
      }
    }
  }
  const std::vector<int> hits = test::hits_per_sample(m, w, h, n);
  int wrong = 0;
  for (int c : hits) wrong += c != 1;
  EXPECT_EQ(wrong, 0);
}

INSTANTIATE_TEST_SUITE_P(Samples, SamplesTest, testing::Values(1, 4, 16));

// A square with its edges through pixel centres, split along its diagonal (which also passes
// through pixel centres). Left and bottom edges are in, right and top edges out; the diagonal
// belongs to the triangle on its right (for which it is a left edge).
TEST(FillRule, SquareOnPixelCentres) {
  const int w = 16, h = 16;
  for (bool flip : {false, true}) {
    Mesh m;
    const vec4 tl = at_pixel(2.5f, 2.5f, 0.5f, w, h), tr = at_pixel(6.5f, 2.5f, 0.5f, w, h);
    const vec4 bl = at_pixel(2.5f, 6.5f, 0.5f, w, h), br = at_pixel(6.5f, 6.5f, 0.5f, w, h);
    // Upper-right and lower-left halves, in either winding.
    const uint32_t upper = flip ? m.add_triangle(tl, br, tr) : m.add_triangle(tl, tr, br);
    const uint32_t lower = flip ? m.add_triangle(tl, bl, br) : m.add_triangle(tl, br, bl);
    const VisibilityBuffer v = test::render(m.input(w, h, 1));
    PixelSet want_upper, want_lower;
    for (const auto& [x, y] : rect(2, 3, 5, 6)) (x >= y ? want_upper : want_lower).insert({x, y});
    EXPECT_EQ(as_set(test::covered_pixels(v, upper)), want_upper) << flip;
    EXPECT_EQ(as_set(test::covered_pixels(v, lower)), want_lower) << flip;
  }
}

// Shared horizontal edge on a row of centres: it belongs to the triangle above (its bottom edge);
// shared vertical edge on a column of centres: to the triangle on the right (its left edge).
TEST(FillRule, SharedHorizontalAndVerticalEdges) {
  const int w = 16, h = 16;
  {
    Mesh m;
    const uint32_t above =
        m.add_triangle(at_pixel(1.0f, 1.2f, 0.5f, w, h), at_pixel(12.0f, 4.5f, 0.5f, w, h),
                       at_pixel(1.0f, 4.5f, 0.5f, w, h));
    const uint32_t below =
        m.add_triangle(at_pixel(1.0f, 4.5f, 0.5f, w, h), at_pixel(12.0f, 4.5f, 0.5f, w, h),
                       at_pixel(1.0f, 7.8f, 0.5f, w, h));
    const VisibilityBuffer v = test::render(m.input(w, h, 1));
    for (int x = 1; x < 12; ++x) EXPECT_EQ(v.ids[v.index(x, 4, 0)] & kTriangleIdMask, above) << x;
    // Rows 3 and 5 meet the slanted edges at x = 8.67.
    for (int x = 1; x < 9; ++x) EXPECT_EQ(v.ids[v.index(x, 3, 0)] & kTriangleIdMask, above) << x;
    for (int x = 1; x < 9; ++x) EXPECT_EQ(v.ids[v.index(x, 5, 0)] & kTriangleIdMask, below) << x;
    EXPECT_EQ(v.ids[v.index(9, 3, 0)], kEmptySample);
    EXPECT_EQ(v.ids[v.index(9, 5, 0)], kEmptySample);
    const std::vector<int> hits = test::hits_per_sample(m, w, h, 1);
    for (int c : hits) EXPECT_LE(c, 1);
  }
  {
    Mesh m;
    const uint32_t left =
        m.add_triangle(at_pixel(1.2f, 1.0f, 0.5f, w, h), at_pixel(5.5f, 1.0f, 0.5f, w, h),
                       at_pixel(5.5f, 12.0f, 0.5f, w, h));
    const uint32_t right =
        m.add_triangle(at_pixel(5.5f, 1.0f, 0.5f, w, h), at_pixel(9.8f, 1.0f, 0.5f, w, h),
                       at_pixel(5.5f, 12.0f, 0.5f, w, h));
    const VisibilityBuffer v = test::render(m.input(w, h, 1));
    for (int y = 1; y < 12; ++y) {
      EXPECT_EQ(v.ids[v.index(5, y, 0)] & kTriangleIdMask, right) << y;
    }
    EXPECT_EQ(v.ids[v.index(4, 2, 0)] & kTriangleIdMask, left);
    const std::vector<int> hits = test::hits_per_sample(m, w, h, 1);
    for (int c : hits) EXPECT_LE(c, 1);
  }
}

// A sliver whose bottom edge runs along a row of centres takes the whole row; the mirrored
// sliver, whose top edge runs there, takes nothing.
TEST(FillRule, SliverOnARowOfCentres) {
  const int w = 16, h = 16;
  Mesh top;
  top.add_triangle(at_pixel(0.0f, 4.5f, 0.5f, w, h), at_pixel(16.0f, 4.5f, 0.5f, w, h),
                   at_pixel(16.0f, 4.6f, 0.5f, w, h));
  EXPECT_TRUE(test::covered_pixels(test::render(top.input(w, h, 1)), 0).empty());
  Mesh bottom;
  bottom.add_triangle(at_pixel(0.0f, 4.5f, 0.5f, w, h), at_pixel(16.0f, 4.4f, 0.5f, w, h),
                      at_pixel(16.0f, 4.5f, 0.5f, w, h));
  EXPECT_EQ(as_set(test::covered_pixels(test::render(bottom.input(w, h, 1)), 0)),
            rect(0, 4, 15, 4));
  // Same for a column: a left edge on it takes the column, a right edge does not.
  Mesh left;
  left.add_triangle(at_pixel(7.5f, 0.0f, 0.5f, w, h), at_pixel(7.6f, 16.0f, 0.5f, w, h),
                    at_pixel(7.5f, 16.0f, 0.5f, w, h));
  EXPECT_EQ(as_set(test::covered_pixels(test::render(left.input(w, h, 1)), 0)), rect(7, 0, 7, 15));
  Mesh right;
  right.add_triangle(at_pixel(7.5f, 0.0f, 0.5f, w, h), at_pixel(7.5f, 16.0f, 0.5f, w, h),
                     at_pixel(7.4f, 16.0f, 0.5f, w, h));
  EXPECT_TRUE(test::covered_pixels(test::render(right.input(w, h, 1)), 0).empty());
}

TEST(Coverage, SubPixelTriangles) {
  const int w = 16, h = 16;
  Mesh none;  // between four centres
  none.add_triangle(at_pixel(3.6f, 3.6f, 0.5f, w, h), at_pixel(3.9f, 3.6f, 0.5f, w, h),
                    at_pixel(3.6f, 3.9f, 0.5f, w, h));
  EXPECT_EQ(setup_triangle_count(*setup(none.input(w, h, 1))), 0u);
  EXPECT_TRUE(test::covered_pixels(test::render(none.input(w, h, 1)), 0).empty());

  Mesh one;  // around the centre of pixel (5, 9)
  one.add_triangle(at_pixel(5.4f, 9.4f, 0.5f, w, h), at_pixel(5.7f, 9.45f, 0.5f, w, h),
                   at_pixel(5.45f, 9.7f, 0.5f, w, h));
  EXPECT_EQ(as_set(test::covered_pixels(test::render(one.input(w, h, 1)), 0)), rect(5, 9, 5, 9));

  Mesh sliver;  // long and thin, passing between rows of centres
  sliver.add_triangle(at_pixel(0.2f, 2.6f, 0.5f, w, h), at_pixel(15.8f, 3.3f, 0.5f, w, h),
                      at_pixel(15.8f, 3.35f, 0.5f, w, h));
  EXPECT_TRUE(test::covered_pixels(test::render(sliver.input(w, h, 1)), 0).empty());
}

TEST(Coverage, DegenerateAfterSnappingIsDropped) {
  const int w = 16, h = 16;
  Mesh m;  // collinear, and a triangle thinner than the sub-pixel grid
  m.add_triangle(at_pixel(1.0f, 1.0f, 0.5f, w, h), at_pixel(5.0f, 5.0f, 0.5f, w, h),
                 at_pixel(9.0f, 9.0f, 0.5f, w, h));
  m.add_triangle(at_pixel(1.0f, 1.0f, 0.5f, w, h), at_pixel(9.0f, 1.0f, 0.5f, w, h),
                 at_pixel(5.0f, 1.0f + 1.0f / 1024.0f, 0.5f, w, h));
  EXPECT_EQ(setup_triangle_count(*setup(m.input(w, h, 1))), 0u);
}

}  // namespace
}  // namespace glint::raster
