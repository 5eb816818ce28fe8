// Binning: tile boundaries, triangles spanning many tiles, slivers skipping empty tiles.
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "raster/frame_setup.h"
#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::at_pixel;
using test::Mesh;

std::set<std::pair<int, int>> binned_tiles(const FrameSetup& s) {
  std::set<std::pair<int, int>> r;
  for (int t = 0; t < s.tiles_x * s.tiles_y; ++t) {
    if (s.tile_start[size_t(t) + 1] > s.tile_start[size_t(t)])
      r.insert({t % s.tiles_x, t / s.tiles_x});
  }
  return r;
}

TEST(Binning, TileCountsRoundUp) {
  Mesh m;
  const FrameSetupPtr s = setup(m.input(130, 64, 1));
  EXPECT_EQ(tile_count_x(*s), 3);
  EXPECT_EQ(tile_count_y(*s), 1);
}

// A square exactly on tile (1, 1)'s boundary: binned there only, and it fills that tile.
TEST(Binning, SquareOnTileBoundaries) {
  const int w = 256, h = 256;
  Mesh m;
  const vec4 a = at_pixel(64, 64, 0.5f, w, h), b = at_pixel(128, 64, 0.5f, w, h);
  const vec4 c = at_pixel(128, 128, 0.5f, w, h), d = at_pixel(64, 128, 0.5f, w, h);
  m.add_triangle(a, b, c);
  m.add_triangle(a, c, d);
  const FrameSetupPtr s = setup(m.input(w, h, 1));
  EXPECT_EQ(binned_tiles(*s), (std::set<std::pair<int, int>>{{1, 1}}));
  const VisibilityBuffer v = test::render(m.input(w, h, 1));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool inside = x >= 64 && x < 128 && y >= 64 && y < 128;
      ASSERT_EQ(v.ids[v.index(x, y, 0)] != kEmptySample, inside) << x << "," << y;
    }
  }
}

// A one-pixel square around a tile corner whose corners sit on pixel centres: its bottom-left
// centre (63.5, 64.5) is in, the other three are on its right or top edges. Binned into the
// four tiles its box touches; drawn in one.
TEST(Binning, PixelAtATileCorner) {
  const int w = 128, h = 128;
  Mesh m;
  const vec4 a = at_pixel(63.5f, 63.5f, 0.5f, w, h), b = at_pixel(64.5f, 63.5f, 0.5f, w, h);
  const vec4 c = at_pixel(64.5f, 64.5f, 0.5f, w, h), d = at_pixel(63.5f, 64.5f, 0.5f, w, h);
  m.add_triangle(a, b, c);
  m.add_triangle(a, c, d);
  const VisibilityBuffer v = test::render(m.input(w, h, 1));
  std::vector<std::pair<int, int>> all = test::covered_pixels(v, 0);
  for (const auto& p : test::covered_pixels(v, 1)) all.push_back(p);
  EXPECT_EQ(all, (std::vector<std::pair<int, int>>{{63, 64}}));
}

// A large triangle over a 10×8-tile frame covers exactly the analytic set of pixels, and a
// diagonal sliver is binned into the tiles along its length only, not its whole box.
TEST(Binning, ManyTilesAndDiagonalSliver) {
  const int w = 640, h = 512;
  Mesh big;
  big.add_triangle(at_pixel(0, 0, 0.5f, w, h), at_pixel(640, 0, 0.5f, w, h),
                   at_pixel(0, 512, 0.5f, w, h));
  const VisibilityBuffer v = test::render(big.input(w, h, 1));
  size_t covered = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Inside iff (x + 0.5) / 640 + (y + 0.5) / 512 < 1 (the hypotenuse is a bottom-right edge).
      const bool inside = (x + 0.5) * 512 + (y + 0.5) * 640 < 640.0 * 512.0;
      ASSERT_EQ(v.ids[v.index(x, y, 0)] != kEmptySample, inside) << x << "," << y;
      covered += inside;
    }
  }
  EXPECT_GT(covered, size_t(w * h / 2 - w - h));

  Mesh sliver;
  sliver.add_triangle(at_pixel(2, 1, 0.5f, w, h), at_pixel(638, 509, 0.5f, w, h),
                      at_pixel(636, 510, 0.5f, w, h));
  const FrameSetupPtr s = setup(sliver.input(w, h, 1));
  const auto tiles = binned_tiles(*s);
  EXPECT_LT(tiles.size(), 30u);  // of 80 in its box
  EXPECT_TRUE(tiles.count({0, 0}) && tiles.count({9, 7}));
  EXPECT_FALSE(tiles.count({9, 0}) || tiles.count({0, 7}));
  // Every pixel it covers lies in a binned tile, and each tile's bin holds it once.
  const VisibilityBuffer sv = test::render(sliver.input(w, h, 1));
  const auto px = test::covered_pixels(sv, 0);
  EXPECT_GT(px.size(), 500u);
  for (const auto& [x, y] : px) EXPECT_TRUE(tiles.count({x / kTileSize, y / kTileSize}));
  EXPECT_EQ(size_t(s->tile_start.back()), tiles.size());
}

// Bins keep submission order across setup chunks: many overlapping triangles at equal depth,
// more than one chunk's worth, leave the first one visible.
TEST(Binning, SubmissionOrderAcrossChunks) {
  const int w = 64, h = 64;
  Mesh m;
  for (int i = 0; i < 20000; ++i) {
    const float z = 0.5f;
    m.add_triangle(at_pixel(0, 0, z, w, h), at_pixel(64, 0, z, w, h), at_pixel(0, 64, z, w, h));
  }
  const VisibilityBuffer v = test::render(m.input(w, h, 1));
  for (const auto& [x, y] : test::covered_pixels(v, 0)) EXPECT_LT(x + y, 63);
  EXPECT_EQ(test::covered_pixels(v, 0).size(), 63u * 64u / 2u);
}

}  // namespace
}  // namespace glint::raster
