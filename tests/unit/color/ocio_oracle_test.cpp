// glint's colour output (ColorPipeline + io::write_image) against oiiotool's, which applies
// the same config through OIIO: every sample within one code.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "glint/color/color_pipeline.h"
#include "glint/core/error.h"
#include "glint/io/image_writer.h"

namespace fs = std::filesystem;
using glint::FloatImage;
using glint::color::ColorPipeline;
using glint::io::PixelType;

namespace {

const std::string kCgConfig =
    std::string(GLINT_SHARED_DIR) + "/ocio/cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio";

// Row 0: ramp 0..1; row 1: ramp 0..16; row 2: colour ramps and negatives; row 3: patches.
FloatImage test_image() {
  constexpr int kWidth = 512;
  FloatImage img;
  img.width = kWidth;
  img.height = 4;
  img.channel_names = {"R", "G", "B", "A"};
  img.pixels.resize(size_t(kWidth) * 4 * 4);
  const float patches[][3] = {{0.18f, 0.18f, 0.18f}, {1.f, 1.f, 1.f},    {16.f, 16.f, 16.f},
                              {1.f, 0.f, 0.f},       {0.5f, 0.2f, 0.1f}, {-0.02f, 0.3f, 0.01f},
                              {0.f, 0.f, 1.f},       {0.f, 1.f, 0.f},    {0.02f, 0.9f, 4.f}};
  for (int x = 0; x < kWidth; ++x) {
    const float t = float(x) / float(kWidth - 1);
    const float rows[4][3] = {{t, t, t},
                              {16.f * t, 16.f * t, 16.f * t},
                              {t * 2.f, 1.f - t, 0.5f * t * t - 0.05f},
                              {patches[x % 9][0], patches[x % 9][1], patches[x % 9][2]}};
    for (int y = 0; y < 4; ++y) {
      float* px = img.pixel(x, y);
      px[0] = rows[y][0];
      px[1] = rows[y][1];
      px[2] = rows[y][2];
      px[3] = 1.f;
    }
  }
  return img;
}

bool have_oiiotool() {
  return std::system("command -v oiiotool > /dev/null 2>&1") == 0;
}

class OcioOracle : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_oiiotool()) GTEST_SKIP() << "oiiotool not found";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = fs::temp_directory_path() /
            ("glint_oracle_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override {
    if (!m_dir.empty()) fs::remove_all(m_dir);
  }

  // Writes the test image as a float EXR, then glint's and oiiotool's display images from it.
  void check(const ColorPipeline& pipeline, const std::string& config_file,
             const std::string& display, const std::string& view, PixelType type) {
    SCOPED_TRACE(config_file + ": " + display + " / " + view);
    const std::string exr = (m_dir / "in.exr").string();
    const std::string ours = (m_dir / "glint.png").string();
    const std::string oracle = (m_dir / "oracle.png").string();
    const FloatImage img = test_image();
    glint::io::write_image(exr, img, {PixelType::float32, {}});

    // glint's way: the EXR's floats (read back, as a tool would) through the pipeline.
    FloatImage display_img = glint::io::read_image(exr);
    const auto proc = pipeline.processor({"", display, view});
    proc.apply(display_img);
    glint::io::write_image(ours, display_img, {type, {}});

    const std::string depth = type == PixelType::uint8 ? "uint8" : "uint16";
    const std::string cmd = "oiiotool --colorconfig '" + config_file + "' '" + exr +
                            "' --ociodisplay:from=\"" + pipeline.linear_source() + "\" \"" +
                            display + "\" \"" + view + "\" --iscolorspace sRGB --ch R,G,B -d " +
                            depth + " -o '" + oracle + "' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

    const FloatImage a = glint::io::read_image(ours);
    const FloatImage b = glint::io::read_image(oracle);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    ASSERT_EQ(a.channel_names, b.channel_names);
    const double max = type == PixelType::uint8 ? 255.0 : 65535.0;
    long worst = 0;
    int mismatches = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
      const long d = std::labs(std::lround(a.pixels[i] * max) - std::lround(b.pixels[i] * max));
      worst = std::max(worst, d);
      mismatches += d != 0;
    }
    EXPECT_LE(worst, 1);
    RecordProperty("mismatches", mismatches);
    EXPECT_EQ(mismatches, 0) << "samples one code off (allowed, but not expected)";
  }

  fs::path m_dir;
};

}  // namespace

TEST_F(OcioOracle, CgConfigAgreesWithOiiotool) {
  if (!fs::exists(kCgConfig)) GTEST_SKIP() << kCgConfig << " missing";
  const ColorPipeline cg = ColorPipeline::open(kCgConfig, "");
  for (PixelType type : {PixelType::uint8, PixelType::uint16}) {
    check(cg, kCgConfig, "sRGB - Display", "ACES 1.0 - SDR Video", type);
    check(cg, kCgConfig, "sRGB - Display", "Un-tone-mapped", type);
  }
}

TEST_F(OcioOracle, EmbeddedConfigAgreesWithOiiotool) {
  const std::string file = (m_dir / "embedded.ocio").string();
  const ColorPipeline embedded = ColorPipeline::embedded();
  std::ofstream(file) << embedded.serialize();
  for (PixelType type : {PixelType::uint8, PixelType::uint16}) {
    check(embedded, file, "sRGB", "Standard", type);
    check(embedded, file, "sRGB", "ACES 1.0 - SDR Video", type);
  }
}
