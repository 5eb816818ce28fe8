// Golden image: `glint render CesiumMilkTruck.glb` (a glTF file given directly) compared with
// tests/scenes/gltf_truck/reference.png; the README there explains the image and the
// tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "glint/io/image_reader.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

// Every channel within one 8-bit code value, and at most 0.1% of the pixels different.
constexpr float kMaxChannelDiff = 1.0f / 255.0f + 1e-6f;
constexpr double kMaxDifferingFraction = 0.001;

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
  const size_t c = size_t(got.channels());
  size_t differing = 0;
  float worst = 0.0f;
  for (size_t p = 0; p < size_t(got.width) * size_t(got.height); ++p) {
    bool differs = false;
    for (size_t k = 0; k < c; ++k) {
      const float d = std::abs(got.pixels[p * c + k] - want.pixels[p * c + k]);
      worst = std::max(worst, d);
      differs = differs || d > 0.0f;
    }
    differing += differs ? 1 : 0;
  }
  EXPECT_LE(worst, kMaxChannelDiff);
  EXPECT_LE(double(differing), kMaxDifferingFraction * got.width * got.height) << differing;
  // The image is not empty: the truck covers a good part of the frame.
  size_t lit = 0;
  for (size_t p = 0; p < size_t(want.width) * size_t(want.height); ++p)
    lit += want.pixels[p * c] > 0.0f ? 1 : 0;
  EXPECT_GT(lit, size_t(want.width) * size_t(want.height) / 10);
}

}  // namespace
}  // namespace glint
