// What a processor says it writes (the oiio:ColorSpace label of the file) and whether that is
// scene-linear (warned about in display-referred formats), in the embedded and the ASWF CG
// configs.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "glint/color/color_pipeline.h"

namespace glint::color {
namespace {

TEST(OutputLabel, EmbeddedConfig) {
  const ColorPipeline p = ColorPipeline::embedded();
  const auto standard = p.processor({"", "sRGB", "Standard"});
  EXPECT_EQ(standard.encoded_colorspace(), "sRGB - Display");
  EXPECT_FALSE(standard.scene_linear());
  EXPECT_EQ(p.processor({"", "sRGB", "ACES 1.0 - SDR Video"}).encoded_colorspace(),
            "sRGB - Display");
  // The default display and view resolve the same way.
  EXPECT_EQ(p.processor({}).encoded_colorspace(), "sRGB - Display");
  // Raw is data: not sRGB, and not "scene-linear" either (its values are written on purpose).
  const auto raw = p.processor({"", "sRGB", "Raw"});
  EXPECT_EQ(raw.encoded_colorspace(), "raw");
  EXPECT_FALSE(raw.scene_linear());
  for (const char* linear : {"ACEScg", "ACES2065-1", "lin_rec709"}) {
    const auto t = p.processor({linear, "", ""});
    EXPECT_TRUE(t.scene_linear()) << linear;
  }
  EXPECT_EQ(p.processor({"lin_rec709", "", ""}).encoded_colorspace(), "Linear Rec.709 (sRGB)");
  const auto tex = p.processor({"srgb_tx", "", ""});
  EXPECT_EQ(tex.encoded_colorspace(), "sRGB - Texture");
  EXPECT_FALSE(tex.scene_linear());
  EXPECT_FALSE(p.processor({"raw", "", ""}).scene_linear());
  EXPECT_FALSE(p.processor({"sRGB - Display", "", ""}).scene_linear());
}

TEST(OutputLabel, AswfCgConfig) {
  const std::string cg =
      std::string(GLINT_SHARED_DIR) + "/ocio/cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio";
  if (!std::filesystem::exists(cg)) GTEST_SKIP() << cg << " missing";
  const ColorPipeline p = ColorPipeline::open(cg, "");
  EXPECT_EQ(p.processor({"", "sRGB - Display", "ACES 1.0 - SDR Video"}).encoded_colorspace(),
            "sRGB - Display");
  EXPECT_EQ(p.processor({"", "sRGB - Display", "Raw"}).encoded_colorspace(), "Raw");
  EXPECT_TRUE(p.processor({"ACEScg", "", ""}).scene_linear());
  EXPECT_FALSE(p.processor({"ACEScct", "", ""}).scene_linear());
  EXPECT_FALSE(p.processor({"sRGB - Texture", "", ""}).scene_linear());
}

}  // namespace
}  // namespace glint::color
