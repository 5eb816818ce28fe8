#include "glint/raster/sample_pattern.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "glint/raster/visibility.h"

namespace glint::raster {
namespace {

TEST(SamplePattern, OneSampleIsThePixelCentre) {
  const auto s = sample_offsets(1);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].x, 0.5f);
  EXPECT_EQ(s[0].y, 0.5f);
}

TEST(SamplePattern, UnsupportedCountsAreEmpty) {
  for (int n : {0, 2, 3, 8, 32, -1}) {
    EXPECT_FALSE(is_supported_sample_count(n)) << n;
    EXPECT_TRUE(sample_offsets(n).empty()) << n;
  }
}

class PatternTest : public testing::TestWithParam<int> {};

// Distinct, inside the pixel, on the 1/256 grid, and n-rooks: every sample has its own column
// and row at 1/16 pixel resolution, so near-axis edges get `n` coverage levels.
TEST_P(PatternTest, OffsetsAreDistinctExactAndNRooks) {
  const int n = GetParam();
  ASSERT_TRUE(is_supported_sample_count(n));
  const auto s = sample_offsets(n);
  ASSERT_EQ(int(s.size()), n);
  std::set<float> xs, ys;
  std::set<std::pair<float, float>> points;
  for (const vec2& p : s) {
    EXPECT_GE(p.x, 0.0f);
    EXPECT_LT(p.x, 1.0f);
    EXPECT_GE(p.y, 0.0f);
    EXPECT_LT(p.y, 1.0f);
    EXPECT_EQ(p.x * 256.0f, std::floor(p.x * 256.0f));
    EXPECT_EQ(p.y * 256.0f, std::floor(p.y * 256.0f));
    xs.insert(p.x);
    ys.insert(p.y);
    points.insert({p.x, p.y});
  }
  EXPECT_EQ(int(points.size()), n);
  EXPECT_EQ(int(xs.size()), n);
  EXPECT_EQ(int(ys.size()), n);
  // Centred: the mean offset is within 1/32 pixel of the centre.
  vec2 mean(0.0f);
  for (const vec2& p : s) mean += p / float(n);
  EXPECT_NEAR(mean.x, 0.5f, 1.0f / 32.0f);
  EXPECT_NEAR(mean.y, 0.5f, 1.0f / 32.0f);
}

INSTANTIATE_TEST_SUITE_P(Counts, PatternTest, testing::Values(1, 4, 16));

TEST(Visibility, StartsEmpty) {
  const VisibilityBuffer v = make_visibility(3, 2, 4);
  EXPECT_EQ(v.ids.size(), 24u);
  EXPECT_EQ(v.depth.size(), 24u);
  for (uint32_t id : v.ids) EXPECT_EQ(id, kEmptySample);
  for (float d : v.depth) EXPECT_EQ(d, 1.0f);
  EXPECT_EQ(v.index(2, 1, 3), 23u);
}

}  // namespace
}  // namespace glint::raster
