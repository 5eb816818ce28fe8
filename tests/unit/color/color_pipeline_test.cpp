#include "glint/color/color_pipeline.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "glint/core/error.h"

namespace fs = std::filesystem;
using glint::FloatImage;
using glint::color::ColorPipeline;
using glint::color::ConfigOrigin;
using glint::color::OutputTransform;

namespace {

const std::string kCgConfig =
    std::string(GLINT_SHARED_DIR) + "/ocio/cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio";

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("glint_color_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::array<float, 3> apply(const ColorPipeline::Processor& p, float r, float g, float b) {
  float rgba[4] = {r, g, b, 0.5f};
  p.apply_rgba(rgba, 1);
  EXPECT_EQ(rgba[3], 0.5f);  // alpha untouched
  return {rgba[0], rgba[1], rgba[2]};
}

void expect_rgb(const std::array<float, 3>& got, float r, float g, float b) {
  EXPECT_NEAR(got[0], r, 1e-5f);
  EXPECT_NEAR(got[1], g, 1e-5f);
  EXPECT_NEAR(got[2], b, 1e-5f);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const glint::Error& e) {
    return e.what();
  }
  return "<no error>";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(ColorEmbedded, DescribesItself) {
  const ColorPipeline p = ColorPipeline::embedded();
  EXPECT_EQ(p.describe(), "embedded glint config");
  EXPECT_EQ(p.origin(), ConfigOrigin::embedded);
  EXPECT_EQ(p.linear_source(), "Linear Rec.709 (sRGB)");
  EXPECT_FALSE(p.linear_source_from_role());
  EXPECT_EQ(p.displays(), (std::vector<std::string>{"sRGB"}));
  EXPECT_EQ(p.views("sRGB"), (std::vector<std::string>{"Standard", "ACES 1.0 - SDR Video", "Raw"}));
  EXPECT_EQ(p.default_display(), "sRGB");
  EXPECT_EQ(p.default_view("sRGB"), "Standard");
  const auto cs = p.colorspaces();
  for (const char* name :
       {"Linear Rec.709 (sRGB)", "sRGB - Texture", "ACEScg", "ACES2065-1", "raw"}) {
    EXPECT_NE(std::find(cs.begin(), cs.end(), name), cs.end()) << name;
  }
}

TEST(ColorEmbedded, OpenWithoutPathOrEnvIsEmbedded) {
  EXPECT_EQ(ColorPipeline::open("", "").origin(), ConfigOrigin::embedded);
}

TEST(ColorEmbedded, StandardViewIsThePiecewiseSrgbCurve) {
  const ColorPipeline p = ColorPipeline::embedded();
  const auto proc = p.processor({});  // the default: sRGB / Standard
  EXPECT_EQ(proc.label(), "sRGB / Standard");
  EXPECT_EQ(proc.resolved().display, "sRGB");
  EXPECT_EQ(proc.resolved().view, "Standard");
  EXPECT_EQ(proc.source(), "Linear Rec.709 (sRGB)");
  expect_rgb(apply(proc, 0.18f, 0.18f, 0.18f), 0.461356f, 0.461356f, 0.461356f);
  expect_rgb(apply(proc, 1.f, 1.f, 1.f), 1.f, 1.f, 1.f);
  expect_rgb(apply(proc, 0.5f, 0.2f, 0.1f), 0.735357f, 0.484529f, 0.349190f);
  expect_rgb(apply(proc, 1.f, 0.f, 0.f), 1.f, 0.f, 0.f);
  expect_rgb(apply(proc, -0.02f, 0.3f, 0.01f), -0.258464f, 0.583831f, 0.099853f);  // no clamp
}

TEST(ColorEmbedded, AcesView) {
  const auto proc = ColorPipeline::embedded().processor({"", "sRGB", "ACES 1.0 - SDR Video"});
  EXPECT_EQ(proc.label(), "sRGB / ACES 1.0 - SDR Video");
  expect_rgb(apply(proc, 0.18f, 0.18f, 0.18f), 0.355954f, 0.355954f, 0.355954f);
  expect_rgb(apply(proc, 1.f, 1.f, 1.f), 0.811971f, 0.811971f, 0.811971f);
  expect_rgb(apply(proc, 0.5f, 0.2f, 0.1f), 0.623427f, 0.394111f, 0.251187f);
  expect_rgb(apply(proc, 1.f, 0.f, 0.f), 0.803756f, -0.097859f, 0.024502f);
}

TEST(ColorEmbedded, RawViewAndColorspaces) {
  const ColorPipeline p = ColorPipeline::embedded();
  expect_rgb(apply(p.processor({"", "", "Raw"}), 0.18f, 2.f, -1.f), 0.18f, 2.f, -1.f);
  // Names are matched case-insensitively and through aliases, then reported canonically.
  const auto tx = p.processor({"srgb_tx", "", ""});
  EXPECT_EQ(tx.label(), "sRGB - Texture");
  EXPECT_EQ(tx.resolved().colorspace, "sRGB - Texture");
  expect_rgb(apply(tx, 0.18f, 0.5f, 0.2f), 0.461356f, 0.735357f, 0.484529f);
  EXPECT_EQ(p.processor({"", "srgb", "standard"}).label(), "sRGB / Standard");
  expect_rgb(apply(p.processor({"lin_rec709", "", ""}), 0.3f, 0.2f, 0.1f), 0.3f, 0.2f, 0.1f);
  // Through ACEScg and back is the identity; white stays white.
  expect_rgb(apply(p.processor({"ACEScg", "", ""}), 1.f, 1.f, 1.f), 1.f, 1.f, 1.f);
  const auto to_cg = apply(p.processor({"ACEScg", "", ""}), 1.f, 0.f, 0.f);
  EXPECT_NEAR(to_cg[0], 0.6131f, 1e-3f);  // Rec.709 red in AP1
}

TEST(ColorEmbedded, ApplyImageTouchesOnlyRgb) {
  const auto proc = ColorPipeline::embedded().processor({});
  FloatImage img;
  img.width = 5000;  // more than one chunk
  img.height = 1;
  img.channel_names = {"A", "diffuse.R", "B", "G", "R"};
  for (int i = 0; i < img.width; ++i) {
    img.pixels.insert(img.pixels.end(), {0.25f, 0.18f, 0.1f, 0.2f, 0.5f});
  }
  proc.apply(img);
  for (int i = 0; i < img.width; i += 997) {
    const float* px = img.pixel(i, 0);
    EXPECT_EQ(px[0], 0.25f);
    EXPECT_EQ(px[1], 0.18f);
    EXPECT_NEAR(px[4], 0.735357f, 1e-5f);
    EXPECT_NEAR(px[3], 0.484529f, 1e-5f);
    EXPECT_NEAR(px[2], 0.349190f, 1e-5f);
  }
  FloatImage no_b;
  no_b.width = 1;
  no_b.height = 1;
  no_b.channel_names = {"R", "G"};
  no_b.pixels = {0.f, 0.f};
  EXPECT_THROW(proc.apply(no_b), glint::Error);
}

TEST(ColorEmbedded, UnknownNamesListTheChoices) {
  const ColorPipeline p = ColorPipeline::embedded();
  std::string e = error_of([&] { p.processor({"", "sRBG", ""}); });
  EXPECT_TRUE(contains(e, "unknown display \"sRBG\"")) << e;
  EXPECT_TRUE(contains(e, "did you mean \"sRGB\"?")) << e;
  EXPECT_TRUE(contains(e, "valid displays: \"sRGB\"")) << e;

  e = error_of([&] { p.processor({"", "sRGB", "ACES"}); });
  EXPECT_TRUE(contains(e, "unknown view \"ACES\"")) << e;
  EXPECT_TRUE(contains(e, "\"Standard\", \"ACES 1.0 - SDR Video\", \"Raw\"")) << e;

  e = error_of([&] { p.processor({"", "sRGB", "aces"}); });
  EXPECT_TRUE(contains(e, "did you mean \"ACES 1.0 - SDR Video\"?")) << e;

  e = error_of([&] { p.processor({"", "", "Standart"}); });
  EXPECT_TRUE(contains(e, "did you mean \"Standard\"?")) << e;

  e = error_of([&] { p.processor({"ACEScgg", "", ""}); });
  EXPECT_TRUE(contains(e, "unknown colour space \"ACEScgg\"")) << e;
  EXPECT_TRUE(contains(e, "did you mean \"ACEScg\"?")) << e;
  EXPECT_TRUE(contains(e, "\"sRGB - Texture\"")) << e;

  e = error_of([&] { p.processor({"zzzzzzzzzzzz", "", ""}); });
  EXPECT_FALSE(contains(e, "did you mean")) << e;
  EXPECT_TRUE(contains(e, "\"zzzzzzzzzzzz\" in embedded glint config; valid colour spaces: ")) << e;

  e = error_of([&] { p.processor({"ACEScg", "sRGB", ""}); });
  EXPECT_TRUE(contains(e, "excludes")) << e;

  EXPECT_THROW(p.views("nope"), glint::Error);
}

TEST(ColorEmbedded, SerializedConfigLoadsAndAgrees) {
  const std::string path = temp_path("embedded.ocio");
  std::ofstream(path) << ColorPipeline::embedded().serialize();
  const ColorPipeline p = ColorPipeline::open(path, "");
  EXPECT_EQ(p.origin(), ConfigOrigin::explicit_path);
  EXPECT_EQ(p.describe(), path);
  EXPECT_EQ(p.linear_source(), "Linear Rec.709 (sRGB)");
  expect_rgb(apply(p.processor({}), 0.18f, 0.18f, 0.18f), 0.461356f, 0.461356f, 0.461356f);
  expect_rgb(apply(p.processor({"", "", "ACES 1.0 - SDR Video"}), 1.f, 1.f, 1.f), 0.811971f,
             0.811971f, 0.811971f);
  if (std::system("command -v ociocheck > /dev/null 2>&1") == 0) {
    const std::string cmd = "ociocheck --iconfig '" + path + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  fs::remove(path);
}

TEST(ColorConfigFile, BrokenConfigsAreErrors) {
  std::string e = error_of([] { ColorPipeline::open("/nonexistent/x.ocio", ""); });
  EXPECT_TRUE(contains(e, "\"/nonexistent/x.ocio\"")) << e;
  EXPECT_TRUE(contains(e, "no such file")) << e;

  e = error_of([] { ColorPipeline::open("", "/nonexistent/env.ocio"); });
  EXPECT_TRUE(contains(e, "/nonexistent/env.ocio")) << e;
  EXPECT_TRUE(contains(e, "$OCIO")) << e;

  const std::string junk = temp_path("junk.ocio");
  std::ofstream(junk) << "ocio_profile_version: 2\nroles: [this is: not valid\n";
  e = error_of([&] { ColorPipeline::open(junk, ""); });
  EXPECT_TRUE(contains(e, "cannot load OCIO config \"" + junk + "\": ")) << e;
  fs::remove(junk);

  EXPECT_THROW(ColorPipeline::open(fs::temp_directory_path().string(), ""), glint::Error);
}

TEST(ColorConfigFile, FallsBackToSceneLinearRole) {
  const std::string path = temp_path("role.ocio");
  std::ofstream(path) << R"(ocio_profile_version: 2
roles:
  default: lin_p3
  scene_linear: lin_p3
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  sRGB:
    - !<View> {name: Raw, colorspace: raw}
colorspaces:
  - !<ColorSpace>
    name: lin_p3
  - !<ColorSpace>
    name: raw
    isdata: true
)";
  const ColorPipeline p = ColorPipeline::open(path, "");
  EXPECT_EQ(p.linear_source(), "lin_p3");
  EXPECT_TRUE(p.linear_source_from_role());
  fs::remove(path);
}

class ColorCgConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCgConfig)) GTEST_SKIP() << kCgConfig << " missing";
    // The CG config's inactive_colorspaces names spaces it lacks; OCIO warns on every load.
    glint::color::silence_ocio_logging();
  }
};

TEST_F(ColorCgConfig, LoadsAndPicksLinearRec709) {
  const ColorPipeline p = ColorPipeline::open(kCgConfig, "");
  EXPECT_EQ(p.describe(), kCgConfig);
  EXPECT_EQ(p.linear_source(), "Linear Rec.709 (sRGB)");  // not scene_linear (ACEScg)
  EXPECT_FALSE(p.linear_source_from_role());
  EXPECT_EQ(p.default_display(), "sRGB - Display");
  EXPECT_EQ(p.default_view("sRGB - Display"), "ACES 1.0 - SDR Video");
  EXPECT_EQ(p.processor({}).label(), "sRGB - Display / ACES 1.0 - SDR Video");
  // $OCIO is used when no path is given, and an explicit path beats it.
  EXPECT_EQ(ColorPipeline::open("", kCgConfig).origin(), ConfigOrigin::env_ocio);
  EXPECT_EQ(ColorPipeline::open(kCgConfig, "/nonexistent.ocio").origin(),
            ConfigOrigin::explicit_path);
}

TEST_F(ColorCgConfig, MatchesTheEmbeddedConfig) {
  const ColorPipeline cg = ColorPipeline::open("", kCgConfig);
  const ColorPipeline em = ColorPipeline::embedded();
  const std::pair<OutputTransform, OutputTransform> pairs[] = {
      {{"", "sRGB - Display", "Un-tone-mapped"}, {"", "sRGB", "Standard"}},
      {{"", "sRGB - Display", "ACES 1.0 - SDR Video"}, {"", "sRGB", "ACES 1.0 - SDR Video"}},
      {{"sRGB - Texture", "", ""}, {"sRGB - Texture", "", ""}},
      {{"ACEScg", "", ""}, {"ACEScg", "", ""}},
      {{"ACES2065-1", "", ""}, {"ACES2065-1", "", ""}}};
  for (const auto& [a, b] : pairs) {
    const auto pa = cg.processor(a);
    const auto pb = em.processor(b);
    std::vector<float> x, y;
    for (int i = 0; i <= 3000; ++i) {
      const float v = 16.f * float(i) / 3000.f;
      x.insert(x.end(), {v, v * 0.5f, 0.02f + v * 0.1f});
    }
    x.insert(x.end(), {-0.02f, 0.3f, 0.01f, 1.f, 0.f, 0.f});
    y = x;
    pa.apply_rgb(x.data(), x.size() / 3);
    pb.apply_rgb(y.data(), y.size() / 3);
    float max_diff = 0.f;
    for (size_t i = 0; i < x.size(); ++i) max_diff = std::max(max_diff, std::abs(x[i] - y[i]));
    EXPECT_LT(max_diff, 1e-5f) << pa.label();
  }
  expect_rgb(apply(cg.processor({"", "sRGB - Display", "Un-tone-mapped"}), 0.18f, 0.18f, 0.18f),
             0.461356f, 0.461356f, 0.461356f);
}

// The Diagnostics entry point: each unknown name at its own location, the suggestion and the
// choices on the hint line.
TEST(ColorEmbedded, UnknownNamesAreLocatedDiagnostics) {
  const ColorPipeline p = ColorPipeline::embedded();
  OutputTransform t;
  t.display = "sRGB", t.display_loc = {0, 4, 10, 6};
  t.view = "Standart", t.view_loc = {0, 4, 25, 10};
  glint::Diagnostics diags;
  EXPECT_FALSE(p.processor(t, diags));
  ASSERT_EQ(diags.items().size(), 1u);
  const glint::Diagnostic& d = diags.items()[0];
  EXPECT_EQ(d.message, "unknown view \"Standart\" in embedded glint config for display \"sRGB\"");
  EXPECT_EQ(d.hint,
            "did you mean \"Standard\"? valid views: \"Standard\", \"ACES 1.0 - SDR Video\", "
            "\"Raw\"");
  EXPECT_EQ(d.loc.column, 25u);

  t.display = "sRBG";
  EXPECT_FALSE(p.processor(t, diags));
  ASSERT_EQ(diags.items().size(), 2u);
  EXPECT_EQ(diags.items()[1].message, "unknown display \"sRBG\" in embedded glint config");
  EXPECT_EQ(diags.items()[1].hint, "did you mean \"sRGB\"? valid displays: \"sRGB\"");
  EXPECT_EQ(diags.items()[1].loc.column, 10u);

  OutputTransform cs;
  cs.colorspace = "zzzzzzzzzzzz", cs.colorspace_loc = {0, 2, 3, 14};
  EXPECT_FALSE(p.processor(cs, diags));
  ASSERT_EQ(diags.items().size(), 3u);
  EXPECT_EQ(diags.items()[2].hint.rfind("valid colour spaces: \"Linear Rec.709 (sRGB)\"", 0), 0u)
      << diags.items()[2].hint;
  EXPECT_EQ(diags.items()[2].loc.column, 3u);

  const auto ok = p.processor({"", "srgb", "standard"}, diags);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->label(), "sRGB / Standard");
  EXPECT_EQ(diags.items().size(), 3u);
}

TEST(ColorConfigFile, OpenReportsIntoDiagnostics) {
  glint::Diagnostics diags;
  EXPECT_FALSE(ColorPipeline::open("/nonexistent/x.ocio", "", diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message,
            "cannot load OCIO config \"/nonexistent/x.ocio\": no such file");
  EXPECT_FALSE(diags.items()[0].loc.valid());
  EXPECT_TRUE(ColorPipeline::open("", "", diags));
  EXPECT_EQ(diags.items().size(), 1u);
}
