// Golden image: `glint render CesiumMilkTruck.glb` (a glTF file given directly) compared with
// tests/scenes/gltf_truck/reference.png; the README there explains the image and the
// tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "glint/io/image_reader.h"
#include "support/image_compare.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

TEST(GltfGolden, TruckRenderedDirectlyMatchesReference) {
  const fs::path src(GLINT_SOURCE_DIR);
  const fs::path out = fs::temp_directory_path() / "glint_gltf_golden_truck.png";
  fs::remove(out);
  const std::string cmd = std::string("'") + GLINT_EXE + "' render '" +
                          (src / "tests/data/gltf/CesiumMilkTruck/CesiumMilkTruck.glb").string() +
                          "' -o '" + out.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const FloatImage got = io::read_image(out.string());
  const FloatImage want = io::read_image((src / "tests/scenes/gltf_truck/reference.png").string());
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  ASSERT_EQ(got.channels(), want.channels());
  // Every channel within one 8-bit code value, and at most 0.1% of the pixels different.
  const test::ImageDifference diff = test::compare_images(got, want);
  EXPECT_LE(diff.worst, test::kGoldenMaxChannelDiff);
  EXPECT_LE(double(diff.differing), test::kGoldenMaxDifferingFraction * got.width * got.height)
      << diff.differing;
  const size_t c = size_t(want.channels());
  // The image is not empty: the truck covers a good part of the frame.
  size_t lit = 0;
  for (size_t p = 0; p < size_t(want.width) * size_t(want.height); ++p)
    lit += want.pixels[p * c] > 0.0f ? 1 : 0;
  EXPECT_GT(lit, size_t(want.width) * size_t(want.height) / 10);
}

}  // namespace
}  // namespace glint
