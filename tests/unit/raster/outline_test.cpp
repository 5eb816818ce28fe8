// Image-space outlines on hand-built visibility buffers: object, depth and normal
// discontinuities, per-object selection, and which side of an edge is marked.
#include "glint/raster/outline.h"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <utility>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::at_pixel;
using Pixels = std::set<std::pair<int, int>>;

// Adds the axis-aligned square [x0, x1) × [y0, y1) at depth z as two triangles.
void add_square(test::Mesh& m, int w, int h, float x0, float y0, float x1, float y1, float z) {
  const uint32_t a = m.add_vertex(at_pixel(x0, y0, z, w, h));
  const uint32_t b = m.add_vertex(at_pixel(x1, y0, z, w, h));
  const uint32_t c = m.add_vertex(at_pixel(x1, y1, z, w, h));
  const uint32_t d = m.add_vertex(at_pixel(x0, y1, z, w, h));
  m.add_triangle(a, b, c);
  m.add_triangle(a, c, d);
}

Pixels marked(const std::vector<float>& cov, int w, int h) {
  Pixels p;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float c = cov[size_t(y) * size_t(w) + size_t(x)];
      EXPECT_TRUE(c == 0.0f || c == 1.0f) << x << "," << y;  // one sample per pixel
      if (c > 0.0f) p.insert({x, y});
    }
  return p;
}

TEST(Outline, SquareOnBackgroundIsItsBorderPixels) {
  const int w = 64, h = 64;
  test::Mesh m;
  add_square(m, w, h, 16, 16, 48, 48, 0.25f);
  const VisibilityBuffer vis = test::render(m.input(w, h, 1));
  const uint32_t objects[] = {0, 0};
  uint8_t enabled[] = {1};
  OutlineInput in{objects, {}, enabled};
  std::vector<float> cov;
  outline_coverage(vis, in, OutlineParams{}, cov);
  // The square's own outermost ring of pixels, never the background beside it.
  Pixels expected;
  for (int k = 16; k < 48; ++k) {
    expected.insert({k, 16}), expected.insert({k, 47});
    expected.insert({16, k}), expected.insert({47, k});
  }
  EXPECT_EQ(marked(cov, w, h), expected);
  enabled[0] = 0;
  outline_coverage(vis, in, OutlineParams{}, cov);
  EXPECT_TRUE(marked(cov, w, h).empty());
  VisibilityBuffer torn = vis;
  torn.ids.resize(10);
  EXPECT_THROW(outline_coverage(torn, in, OutlineParams{}, cov), Error);
}

TEST(Outline, OnlyTheSelectedObjectAndOnTheNearerSide) {
  // Object 0: [16, 48)² at depth 0.25; object 1: [32, 60) × [20, 40) at depth 0.5, behind it,
  // visible for x >= 48. Only object 1 is outlined: its ring against the background (column
  // 59, rows 20 and 39 for x in [48, 59]) and its border with object 0, marked on the nearer
  // object 0 (column 47, rows 20..39). Object 0's own border with the background is not.
  const int w = 64, h = 64;
  test::Mesh m;
  add_square(m, w, h, 16, 16, 48, 48, 0.25f);
  add_square(m, w, h, 32, 20, 60, 40, 0.5f);
  const VisibilityBuffer vis = test::render(m.input(w, h, 1));
  const uint32_t objects[] = {0, 0, 1, 1};
  const uint8_t enabled[] = {0, 1};
  std::vector<float> cov;
  outline_coverage(vis, {objects, {}, enabled}, OutlineParams{}, cov);
  Pixels expected;
  for (int y = 20; y < 40; ++y) expected.insert({47, y}), expected.insert({59, y});
  for (int x = 48; x < 60; ++x) expected.insert({x, 20}), expected.insert({x, 39});
  EXPECT_EQ(expected.size(), 62u);
  EXPECT_EQ(marked(cov, w, h), expected);
}

TEST(Outline, DepthStepInsideOneObjectInEyeSpace) {
  // One object, two squares overlapping in [32, 48) × [16, 48). Near 1, far 10: window depth z
  // is eye distance 10 / (10 - 9 z), so 0.25 -> 1.290 and 0.9 -> 5.263 (a 308% step: an
  // outline on the near square's right column x = 47), while 0.25 -> 0.26 is 1.290 -> 1.306
  // (1.2% < 10%: none).
  const int w = 64, h = 64;
  OutlineParams p;
  p.near_plane = 1.0f;
  p.far_plane = 10.0f;
  const uint32_t objects[] = {0, 0, 0, 0};
  const uint8_t enabled[] = {1};
  for (float z_far : {0.9f, 0.26f}) {
    test::Mesh m;
    add_square(m, w, h, 0, 0, 48, 64, 0.25f);
    add_square(m, w, h, 32, 0, 64, 64, z_far);  // covers the image with the first
    const VisibilityBuffer vis = test::render(m.input(w, h, 1));
    std::vector<float> cov;
    outline_coverage(vis, {objects, {}, enabled}, p, cov);
    Pixels expected;
    if (z_far == 0.9f)
      for (int y = 0; y < 64; ++y) expected.insert({47, y});
    EXPECT_EQ(marked(cov, w, h), expected) << z_far;
  }
}

TEST(Outline, NormalStepAndTheBackFacingFlip) {
  // One object filling the image, two triangles meeting on the diagonal x = y, equal depth.
  // Normals 60° apart: an outline along the diagonal (45° threshold), on the earlier pixel of
  // each pair; 30° apart: none. A back-facing triangle given the opposite normal faces the
  // same way once flipped: none.
  const int w = 32, h = 32;
  const uint32_t objects[] = {0, 0};
  const uint8_t enabled[] = {1};
  auto run = [&](bool second_back, vec3 n0, vec3 n1) {
    test::Mesh m;
    const uint32_t a = m.add_vertex(at_pixel(0, 0, 0.5f, w, h));
    const uint32_t b = m.add_vertex(at_pixel(32, 0, 0.5f, w, h));
    const uint32_t c = m.add_vertex(at_pixel(32, 32, 0.5f, w, h));
    const uint32_t d = m.add_vertex(at_pixel(0, 32, 0.5f, w, h));
    m.add_triangle(a, b, c);
    if (second_back)
      m.add_triangle(a, d, c);
    else
      m.add_triangle(a, c, d);
    const VisibilityBuffer vis = test::render(m.input(w, h, 1));
    const vec3 normals[] = {n0, n1};
    std::vector<float> cov;
    outline_coverage(vis, {objects, normals, enabled}, OutlineParams{}, cov);
    return std::pair(marked(cov, w, h), vis);
  };
  const float c60 = 0.5f, s60 = 0.8660254f, c30 = 0.8660254f, s30 = 0.5f;
  const auto [sharp, vis] = run(false, {0, 0, 1}, {s60, 0, c60});
  ASSERT_FALSE(sharp.empty());
  for (const auto& [x, y] : sharp) {
    // Marked pixels touch the other triangle: a 4-neighbour with the other id.
    const uint32_t id = vis.ids[vis.index(x, y, 0)];
    bool touches = false;
    for (auto [dx, dy] : {std::pair(-1, 0), std::pair(1, 0), std::pair(0, -1), std::pair(0, 1)}) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < w && ny < h)
        touches = touches || vis.ids[vis.index(nx, ny, 0)] != id;
    }
    EXPECT_TRUE(touches) << x << "," << y;
  }
  EXPECT_GE(sharp.size(), 31u);  // at least one per row the diagonal crosses
  EXPECT_TRUE(run(false, {0, 0, 1}, {s30, 0, c30}).first.empty());
  EXPECT_TRUE(run(true, {0, 0, 1}, {0, 0, -1}).first.empty());
  EXPECT_FALSE(run(false, {0, 0, 1}, {0, 0, -1}).first.empty());
}

TEST(Outline, FractionOfSamplesAndThreadIdentity) {
  const int w = 150, h = 130;
  test::Mesh m;
  m.add_triangle(at_pixel(10, 10, 0.3f, w, h), at_pixel(140, 30, 0.6f, w, h),
                 at_pixel(40, 120, 0.45f, w, h));
  m.add_triangle(at_pixel(90, 5, 0.2f, w, h), at_pixel(145, 125, 0.7f, w, h),
                 at_pixel(60, 110, 0.5f, w, h));
  const VisibilityBuffer vis = test::render(m.input(w, h, 16));
  const uint32_t objects[] = {0, 1};
  const uint8_t enabled[] = {1, 1};
  std::vector<float> one, four;
  par::task_arena(1).execute([&] { outline_coverage(vis, {objects, {}, enabled}, {}, one); });
  par::task_arena(4).execute([&] { outline_coverage(vis, {objects, {}, enabled}, {}, four); });
  EXPECT_EQ(std::memcmp(one.data(), four.data(), one.size() * sizeof(float)), 0);
  bool fractional = false;
  for (float c : one) {
    EXPECT_EQ(c * 16.0f, std::floor(c * 16.0f));  // whole samples out of 16
    fractional = fractional || (c > 0.0f && c < 1.0f);
  }
  EXPECT_TRUE(fractional);  // slanted edges split pixels' samples
}

}  // namespace
}  // namespace glint::raster
