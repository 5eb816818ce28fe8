// plan_outputs: every naming rule, the format and bit-depth checks, and the EXR-stays-linear
// rule, on hand-built output blocks (no files, no rendering).
#include "glint/batch/output_plan.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "glint/core/source_manager.h"

namespace glint::batch {
namespace {

using color::OutputTransform;
using io::ImageFormat;
using io::PixelType;

struct Planned {
  std::vector<OutputPlan> plans;
  std::string diagnostics;  // formatted
};

// The output block's text, so that its locations can be printed with a caret.
constexpr const char* kBlockText =
    "glint 1\noutput { file \"out/x.exr\"  colorspace \"ACEScg\"  bit_depth 16 }\n";

struct Fixture {
  SourceManager sources;
  OutputSettings block;  // empty: no output block
  Fixture() { sources.add("scenes/s.glint", kBlockText); }
  // The block of kBlockText with only the fields asked for.
  OutputSettings scene_block(bool file, bool colorspace, bool bit_depth) const {
    OutputSettings o;
    o.loc = {0, 2, 1, 6};
    if (file) o.path = "out/x.exr", o.file_loc = {0, 2, 15, 11};
    if (colorspace) o.colorspace = "ACEScg", o.colorspace_loc = {0, 2, 39, 8};
    if (bit_depth) o.bit_depth = 16, o.bit_depth_loc = {0, 2, 59, 2};
    return o;
  }
  Planned plan(const OutputSettings& scene, const std::vector<RequestedOutput>& requested,
               int bits = 0, const ColorSettings& color = {}) const {
    Diagnostics diags;
    Planned p;
    p.plans = plan_outputs("scenes/s.glint", scene, requested, bits, color, diags);
    p.diagnostics = format_diagnostics(diags, sources);
    return p;
  }
};

std::vector<std::string> paths(const Planned& p) {
  std::vector<std::string> out;
  for (const OutputPlan& o : p.plans) out.push_back(o.path);
  return out;
}

TEST(PlanOutputs, DefaultIsSceneStemPngInTheCurrentDirectory) {
  const Fixture f;
  const Planned p = f.plan({}, {});
  EXPECT_EQ(p.diagnostics, "");
  ASSERT_EQ(paths(p), (std::vector<std::string>{"s.png"}));
  EXPECT_EQ(p.plans[0].format, ImageFormat::png);
  EXPECT_EQ(p.plans[0].type, PixelType::uint8);
  EXPECT_FALSE(p.plans[0].linear);
  EXPECT_FALSE(p.plans[0].loc.valid());
  // No names anywhere: the config's default display and view.
  EXPECT_EQ(p.plans[0].transform.display, "");
  EXPECT_EQ(p.plans[0].transform.colorspace, "");
}

TEST(PlanOutputs, OutputBlockFileIsRelativeToTheSceneFile) {
  const Fixture f;
  const OutputSettings block = f.scene_block(true, false, false);
  const Planned p = f.plan(block, {});
  EXPECT_EQ(p.diagnostics, "");
  ASSERT_EQ(paths(p), (std::vector<std::string>{"scenes/out/x.exr"}));
  EXPECT_EQ(p.plans[0].format, ImageFormat::exr);
  EXPECT_EQ(p.plans[0].type, PixelType::half);
  EXPECT_TRUE(p.plans[0].linear);
  EXPECT_EQ(p.plans[0].loc.column, 15u);  // write errors point at the `file` string
}

TEST(PlanOutputs, MinusOReplacesTheOutputBlockFile) {
  const Fixture f;
  const Planned p = f.plan(f.scene_block(true, false, false), {{"a.png"}, {"b/c.tif"}});
  EXPECT_EQ(p.diagnostics, "");
  EXPECT_EQ(paths(p), (std::vector<std::string>{"a.png", "b/c.tif"}));
  EXPECT_FALSE(p.plans[0].loc.valid());
  EXPECT_EQ(p.plans[1].format, ImageFormat::tiff);
}

TEST(PlanOutputs, DirectoriesGetTheDefaultName) {
  const Fixture f;
  // No output block: SCENE.png; with one: its file name (not its directory).
  EXPECT_EQ(paths(f.plan({}, {{"renders", true}, {"more/", true}})),
            (std::vector<std::string>{"renders/s.png", "more/s.png"}));
  EXPECT_EQ(paths(f.plan(f.scene_block(true, false, false), {{"renders", true}})),
            (std::vector<std::string>{"renders/x.exr"}));
}

TEST(PlanOutputs, UnknownExtensionIsAnErrorAndTheOthersArePlanned) {
  const Fixture f;
  const Planned p = f.plan({}, {{"x.bmp"}, {"y.png"}, {"noext"}});
  EXPECT_EQ(p.diagnostics,
            "error: cannot write \"x.bmp\": unknown image format\n"
            "hint: use .png, .exr, .tif, .tiff, .jpg or .jpeg\n"
            "error: cannot write \"noext\": unknown image format\n"
            "hint: use .png, .exr, .tif, .tiff, .jpg or .jpeg\n");
  EXPECT_EQ(paths(p), (std::vector<std::string>{"y.png"}));
}

TEST(PlanOutputs, ExtensionsInAnyCase) {
  const Fixture f;
  const Planned p = f.plan({}, {{"a.PNG"}, {"b.Exr"}, {"c.JPEG"}, {"d.TIFF"}});
  EXPECT_EQ(p.diagnostics, "");
  ASSERT_EQ(p.plans.size(), 4u);
  EXPECT_EQ(p.plans[0].format, ImageFormat::png);
  EXPECT_EQ(p.plans[1].format, ImageFormat::exr);
  EXPECT_EQ(p.plans[2].format, ImageFormat::jpeg);
  EXPECT_EQ(p.plans[3].format, ImageFormat::tiff);
}

TEST(PlanOutputs, BitDepthPicksThePixelType) {
  const Fixture f;
  Planned p = f.plan({}, {{"a.png"}, {"b.tif"}, {"c.exr"}}, 16);
  EXPECT_EQ(p.diagnostics, "");
  ASSERT_EQ(p.plans.size(), 3u);
  EXPECT_EQ(p.plans[0].type, PixelType::uint16);
  EXPECT_EQ(p.plans[1].type, PixelType::uint16);
  EXPECT_EQ(p.plans[2].type, PixelType::half);
  p = f.plan({}, {{"c.exr"}}, 32);
  ASSERT_EQ(p.plans.size(), 1u);
  EXPECT_EQ(p.plans[0].type, PixelType::float32);
  p = f.plan({}, {{"a.png"}, {"c.exr"}, {"j.jpg"}}, 0);
  ASSERT_EQ(p.plans.size(), 3u);
  EXPECT_EQ(p.plans[0].type, PixelType::uint8);
  EXPECT_EQ(p.plans[1].type, PixelType::half);
  EXPECT_EQ(p.plans[2].type, PixelType::uint8);
}

TEST(PlanOutputs, BadBitDepthFromTheCommandLine) {
  const Fixture f;
  const Planned p = f.plan({}, {{"x.jpg"}, {"y.png"}, {"z.exr"}}, 8);
  EXPECT_EQ(p.diagnostics,
            "error: cannot write 8-bit \"z.exr\"\n"
            "hint: PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)\n");
  EXPECT_EQ(paths(p), (std::vector<std::string>{"x.jpg", "y.png"}));
}

// The block's bit_depth applies to -o files too; a format that cannot store it is an error
// at the block's value.
TEST(PlanOutputs, BadBitDepthFromTheOutputBlockIsLocated) {
  const Fixture f;
  const Planned p = f.plan(f.scene_block(true, false, true), {{"x.jpg"}, {"y.png"}});
  EXPECT_EQ(p.diagnostics,
            "scenes/s.glint:2:59: error: cannot write 16-bit \"x.jpg\"\n"
            "    2 | output { file \"out/x.exr\"  colorspace \"ACEScg\"  bit_depth 16 }\n"
            "      |                                                           ^~\n"
            "hint: PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)\n");
  ASSERT_EQ(paths(p), (std::vector<std::string>{"y.png"}));
  EXPECT_EQ(p.plans[0].type, PixelType::uint16);
  // --bit-depth overrides the block's, and then the error has no location.
  EXPECT_EQ(f.plan(f.scene_block(true, false, true), {{"x.jpg"}}, 8).diagnostics, "");
}

TEST(PlanOutputs, ExrStaysLinearUnderTheBlocksDisplayAndView) {
  const Fixture f;
  OutputSettings block;
  block.display = "sRGB", block.display_loc = {0, 2, 10, 6};
  block.view = "Standard", block.view_loc = {0, 2, 20, 10};
  const Planned p = f.plan(block, {{"a.png"}, {"b.exr"}});
  ASSERT_EQ(p.plans.size(), 2u);
  EXPECT_FALSE(p.plans[0].linear);
  EXPECT_EQ(p.plans[0].transform.display, "sRGB");
  EXPECT_EQ(p.plans[0].transform.view, "Standard");
  EXPECT_EQ(p.plans[0].transform.display_loc.column, 10u);
  EXPECT_EQ(p.plans[0].transform.view_loc.column, 20u);
  EXPECT_TRUE(p.plans[1].linear);
  EXPECT_EQ(p.plans[1].transform.display, "");
  EXPECT_EQ(p.plans[1].transform.view, "");
}

TEST(PlanOutputs, TheBlocksColorspaceAppliesToExrToo) {
  const Fixture f;
  const Planned p = f.plan(f.scene_block(false, true, false), {{"a.png"}, {"b.exr"}});
  ASSERT_EQ(p.plans.size(), 2u);
  for (const OutputPlan& o : p.plans) {
    EXPECT_FALSE(o.linear) << o.path;
    EXPECT_EQ(o.transform.colorspace, "ACEScg") << o.path;
    EXPECT_EQ(o.transform.colorspace_loc.column, 39u) << o.path;
  }
}

// The EXR-stays-linear rule does not depend on where the display and view came from: the
// command line's replace the block's (its colour space included) for PNG, TIFF and JPEG, and
// EXR stays scene-linear, as under the block's display and view.
TEST(PlanOutputs, CommandLineDisplayLeavesExrLinearToo) {
  const Fixture f;
  ColorSettings c;
  c.display = "sRGB", c.view = "Raw";
  const Planned p = f.plan(f.scene_block(false, true, false), {{"a.png"}, {"b.exr"}}, 0, c);
  ASSERT_EQ(p.plans.size(), 2u);
  EXPECT_FALSE(p.plans[0].linear);
  EXPECT_EQ(p.plans[0].transform.colorspace, "");
  EXPECT_EQ(p.plans[0].transform.display, "sRGB");
  EXPECT_EQ(p.plans[0].transform.view, "Raw");
  EXPECT_FALSE(p.plans[0].transform.display_loc.valid());
  EXPECT_TRUE(p.plans[1].linear);
  EXPECT_EQ(p.plans[1].transform.colorspace, "");
  EXPECT_EQ(p.plans[1].transform.display, "");
  EXPECT_EQ(p.plans[1].transform.view, "");
}

TEST(PlanOutputs, EachOutputMayCarryItsOwnBitDepth) {
  const Fixture f;
  // -o a.png -o b.exr:32 --bit-depth 16: b's own 32 wins, a takes --bit-depth.
  Planned p = f.plan({}, {{"a.png"}, {"b.exr", false, 32}}, 16);
  EXPECT_EQ(p.diagnostics, "");
  ASSERT_EQ(p.plans.size(), 2u);
  EXPECT_EQ(p.plans[0].type, PixelType::uint16);
  EXPECT_EQ(p.plans[1].type, PixelType::float32);
  // The output's own depth wins over the block's too, and its error has no location.
  p = f.plan(f.scene_block(false, false, true), {{"a.png", false, 8}, {"j.jpg", false, 16}});
  ASSERT_EQ(p.plans.size(), 1u);
  EXPECT_EQ(p.plans[0].type, PixelType::uint8);
  EXPECT_EQ(p.diagnostics,
            "error: cannot write 16-bit \"j.jpg\"\n"
            "hint: PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)\n");
}

TEST(PlanOutputs, SplitBitDepthTakesOneOrTwoDigitsAfterTheLastColon) {
  const auto split = [](const std::string& arg) {
    const RequestedOutput o = split_bit_depth(arg);
    return o.path + "|" + std::to_string(o.bit_depth);
  };
  EXPECT_EQ(split("b.exr:32"), "b.exr|32");
  EXPECT_EQ(split("out/a.png:16"), "out/a.png|16");
  EXPECT_EQ(split("a.png"), "a.png|0");
  EXPECT_EQ(split("a:b.png"), "a:b.png|0");
  EXPECT_EQ(split("a.png:"), "a.png:|0");
  EXPECT_EQ(split("a.png:128"), "a.png:128|0");
  EXPECT_EQ(split(":8"), ":8|0");
}

TEST(PlanOutputs, CommandLineColorspaceAppliesToExr) {
  const Fixture f;
  ColorSettings c;
  c.colorspace = "ACES2065-1";
  OutputSettings block;
  block.display = "sRGB", block.view = "Standard";
  const Planned p = f.plan(block, {{"a.png"}, {"b.exr"}}, 0, c);
  ASSERT_EQ(p.plans.size(), 2u);
  for (const OutputPlan& o : p.plans) {
    EXPECT_FALSE(o.linear) << o.path;
    EXPECT_EQ(o.transform.colorspace, "ACES2065-1") << o.path;
    EXPECT_EQ(o.transform.display, "") << o.path;
    EXPECT_FALSE(o.transform.colorspace_loc.valid()) << o.path;
  }
}

}  // namespace
}  // namespace glint::batch
