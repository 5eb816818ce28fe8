// A scene's `sweep { }` block (format/SPEC.md §17) as a user meets it: `glint render` of the
// scene renders the sweep, pixel for pixel what `glint sweep` with the same flags writes;
// `glint sweep` of it takes what its flags leave out from the block; `glint batch` renders
// every frame and skips up-to-date frames; `glint check` reports the VALUES and the pattern
// at their characters in the scene; `glint format` keeps the block, `glint expand` drops it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "glint/io/image_reader.h"
#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

using test::GlintRun;
using test::run_glint_in;
using test::slurp;
using test::write_text;

constexpr const char* kScene = R"(glint 1
image { size 32 24 }
camera { position [0 0 3] }
param shininess = 32
param x = 0
light l point { position [0 2 5] }
object o { icosphere 1  translate [$x 0 0]
           material { diffuse [0.5 0.5 0.5]  specular [1 1 1]  shininess $shininess } }
)";

constexpr const char* kBlock = R"(sweep {
  param shininess "1:64:log3"
  param x "0,0.25"
  file "out/f_{shininess}_{x}.png"
  sheet "out/sheet.png"
  manifest "out/m.csv"
  manifest "out/m.json"
}
)";

// The frames of kBlock, in frame order.
const std::vector<std::string> kFrames = {"out/f_1_0.png",  "out/f_1_0.25.png",
                                          "out/f_8_0.png",  "out/f_8_0.25.png",
                                          "out/f_64_0.png", "out/f_64_0.25.png"};

// The flags that say what kBlock says.
constexpr const char* kFlags =
    "--param shininess=1:64:log3 --param x=0,0.25 -o 'out/f_{shininess}_{x}.png' "
    "--sheet out/sheet.png --manifest out/m.csv --manifest out/m.json";

fs::path scratch(const std::string& name, bool with_block) {
  const fs::path d = test::fresh_dir("sweep_block_cli_test", name);
  write_text(d / "ball.glint", std::string(kScene) + (with_block ? kBlock : ""));
  return d;
}

void expect_same_pixels(const fs::path& a, const fs::path& b) {
  const FloatImage x = io::read_image(a.string());
  const FloatImage y = io::read_image(b.string());
  ASSERT_EQ(x.width, y.width) << a;
  ASSERT_EQ(x.height, y.height) << a;
  ASSERT_EQ(x.channel_names, y.channel_names) << a;
  EXPECT_EQ(x.pixels, y.pixels) << a << " and " << b << " differ";
}

TEST(SweepBlockCli, RenderOfASweepSceneIsTheSweepPixelForPixel) {
  const fs::path with = scratch("render", true);
  const GlintRun r = run_glint_in(with, "render ball.glint --werror");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::string wrote;
  for (const std::string& f : kFrames) wrote += "wrote " + f + "\n";
  wrote += "wrote out/sheet.png\nwrote out/m.csv\nwrote out/m.json\n";
  EXPECT_EQ(r.out, wrote);

  const fs::path without = scratch("sweep", false);
  const GlintRun s = run_glint_in(without, std::string("sweep ball.glint --werror ") + kFlags);
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(s.out, wrote);
  for (const std::string& f : kFrames) expect_same_pixels(with / f, without / f);
  expect_same_pixels(with / "out/sheet.png", without / "out/sheet.png");
  EXPECT_EQ(slurp(with / "out/m.csv"), slurp(without / "out/m.csv"));
  EXPECT_EQ(slurp(with / "out/m.json"), slurp(without / "out/m.json"));
  EXPECT_EQ(slurp(with / "out/m.csv"),
            "index,file,shininess,x\n"
            "0,out/f_1_0.png,1,0\n1,out/f_1_0.25.png,1,0.25\n"
            "2,out/f_8_0.png,8,0\n3,out/f_8_0.25.png,8,0.25\n"
            "4,out/f_64_0.png,64,0\n5,out/f_64_0.25.png,64,0.25\n");
  // Frame 3 is the scene at shininess 8, x 0.25: the one image `glint render --set` gives
  // of the scene without the block.
  const GlintRun one =
      run_glint_in(without, "render ball.glint --set shininess=8 --set x=0.25 -o one.png");
  ASSERT_EQ(one.code, 0) << one.err;
  expect_same_pixels(with / kFrames[3], without / "one.png");

  // `glint render` renders every frame again (it never skips), and -o is the pattern; the
  // block's sheet and manifests stay where the block puts them.
  const GlintRun again = run_glint_in(with, "render ball.glint -o 'g_{#}.png' --quiet");
  ASSERT_EQ(again.code, 0) << again.err;
  for (int i = 0; i < 6; ++i) {
    expect_same_pixels(with / ("g_" + std::to_string(i) + ".png"), with / kFrames[size_t(i)]);
  }
  // A folder: the block's files under it, at their paths relative to the scene's folder.
  const GlintRun dir = run_glint_in(with, "render ball.glint -o into/ --quiet");
  ASSERT_EQ(dir.code, 0) << dir.err;
  for (const std::string& f : kFrames) expect_same_pixels(with / "into" / f, with / f);
  EXPECT_NE(
      slurp(with / "into/out/m.json").find("{\"index\": 5, \"file\": \"into/out/f_64_0.25.png\""),
      std::string::npos);
}

TEST(SweepBlockCli, RenderRefusesWhatASweepCannotDo) {
  const fs::path d = scratch("refuse", true);
  GlintRun r = run_glint_in(d, "render ball.glint -o a.png -o b.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: \"ball.glint\" declares a sweep: give one -o (a pattern such as "
            "out/frame_{#}.png, or a folder), not 2\n");
  r = run_glint_in(d, "render ball.glint --set shininess=4");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "ball.glint:10:9: error: parameter \"shininess\" is swept and set with --set\n"
            "   10 |   param shininess \"1:64:log3\"\n"
            "      |         ^~~~~~~~~\n"
            "hint: drop the --set, or sweep the one value\n");
  r = run_glint_in(d, "render ball.glint -o one.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("<-o>:1:1: error: frames 0 and 1 would both write \"one.png\" (5 frames "
                       "repeat an earlier frame's file)\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_FALSE(fs::exists(d / "one.png"));
}

// Which wins: each flag replaces its own part of the block, and nothing else.
TEST(SweepBlockCli, SweepTakesWhatItsFlagsLeaveOutFromTheBlock) {
  const fs::path d = scratch("override", true);
  // No flags: the block.
  GlintRun r = run_glint_in(d, "sweep ball.glint --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string& f : kFrames) EXPECT_TRUE(fs::exists(d / f)) << f;
  // -o replaces `file` (from the current folder); the sheet and manifests stay the block's.
  fs::remove_all(d / "out");
  r = run_glint_in(d, "sweep ball.glint -o 'g_{#}.png'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "wrote g_0.png\nwrote g_1.png\nwrote g_2.png\nwrote g_3.png\nwrote g_4.png\n"
            "wrote g_5.png\nwrote out/sheet.png\nwrote out/m.csv\nwrote out/m.json\n");
  // --sheet and --manifest replace `sheet` and every `manifest`.
  r = run_glint_in(d, "sweep ball.glint -o 'g_{#}.png' --sheet s.png --manifest n.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote s.png\nwrote n.csv\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("m.json"), std::string::npos) << r.out;
  // --param replaces every `param` (and zip), the block's `file` stays: it names {x}, which
  // is no longer swept, an error at the pattern's character in the scene.
  r = run_glint_in(d, "sweep ball.glint --param shininess=2,4");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "ball.glint:12:27: error: unknown placeholder {x} in the output pattern\n"
            "   12 |   file \"out/f_{shininess}_{x}.png\"\n"
            "      |                           ^~~\n"
            "hint: did you mean {#}?\n");
  // --zip without --param zips the block's parameters: 3 and 2 values do not pair.
  r = run_glint_in(d, "sweep ball.glint --zip");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "ball.glint:11:9: error: a zip pairs equal numbers of values, but \"shininess\" has "
            "3 and \"x\" has 2\n"
            "   11 |   param x \"0,0.25\"\n"
            "      |         ^\n"
            "hint: give every parameter the same count, or sweep a grid (without --zip)\n");
}

TEST(SweepBlockCli, BatchRendersEveryFrameAndSkipsUpToDateFrames) {
  const fs::path d = test::fresh_dir("sweep_block_cli_test", "batch");
  write_text(d / "scenes/ball.glint", std::string(kScene) + kBlock);
  write_text(d / "scenes/plain.glint", kScene);
  GlintRun r = run_glint_in(d, "batch scenes -o rendered --report r.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("batch: 2 rendered, 0 up to date, 0 failed\n"), std::string::npos) << r.out;
  for (const std::string& f : kFrames) EXPECT_TRUE(fs::exists(d / "rendered" / f)) << f;
  EXPECT_TRUE(fs::exists(d / "rendered/out/sheet.png"));
  EXPECT_TRUE(fs::exists(d / "rendered/plain.png"));
  const std::string report = slurp(d / "r.json");
  EXPECT_NE(report.find("\"outputs\": [\n        \"rendered/out/f_1_0.png\","), std::string::npos)
      << report;
  EXPECT_NE(report.find("\"shininess\": \"1,8,64\""), std::string::npos) << report;
  // The frames are what `glint render` of the scene writes next to it.
  const GlintRun here = run_glint_in(d / "scenes", "render ball.glint --quiet");
  ASSERT_EQ(here.code, 0) << here.err;
  for (const std::string& f : kFrames) {
    expect_same_pixels(d / "rendered" / f, d / "scenes" / f);
  }
  // Again: up to date, frame by frame; one frame removed is the one rendered again.
  r = run_glint_in(d, "batch scenes -o rendered");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("batch: 0 rendered, 2 up to date, 0 failed\n"), std::string::npos) << r.out;
  fs::remove(d / "rendered" / kFrames[4]);
  r = run_glint_in(d, "batch scenes -o rendered");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote rendered/out/f_64_0.png\nwrote rendered/out/sheet.png\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("wrote rendered/out/f_1_0.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("batch: 1 rendered, 1 up to date, 0 failed\n"), std::string::npos) << r.out;
}

TEST(SweepBlockCli, CheckReportsTheValuesAtTheirCharacterInTheScene) {
  const fs::path d = test::fresh_dir("sweep_block_cli_test", "check");
  // An escaped quote before the mistake: the caret still stands under the `2`.
  write_text(d / "s.glint", std::string(kScene) +
                                "param model = phong\n"
                                "object tag { cube 1  shading $model }\n"
                                "sweep { param model \"\\\"a b\\\",1:2\"  file \"{#}.png\" }\n");
  GlintRun r = run_glint_in(d, "check s.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "s.glint:11:30: error: malformed range \"1:2\"\n"
            "   11 | sweep { param model \"\\\"a b\\\",1:2\"  file \"{#}.png\" }\n"
            "      |                              ^~~\n"
            "hint: a range is FIRST:LAST:COUNT or FIRST:LAST:logCOUNT, e.g. 1:128:8 or "
            "1:128:log8\n");
  // The good block checks clean, and writes nothing.
  write_text(d / "ok.glint", std::string(kScene) + kBlock);
  r = run_glint_in(d, "check ok.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "ok.glint: ok\n");
  EXPECT_FALSE(fs::exists(d / "out"));
  // The block's paths are confined to the scene's folder unless --allow-outside.
  write_text(d / "sub/up.glint",
             std::string(kScene) + "sweep { param x \"0,1\"  sheet \"../up_sheet.png\" }\n");
  r = run_glint_in(d, "check sub/up.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "sub/up.glint:9:30: error: sweep sheet \"../up_sheet.png\" is outside the scene's "
            "folder (it resolves to \"" +
                fs::weakly_canonical(d).generic_string() + "/up_sheet.png\")");
  EXPECT_EQ(run_glint_in(d, "check sub/up.glint --allow-outside").code, 0);
  // deps: the block reads nothing.
  r = run_glint_in(d, "deps ok.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "ok.glint\n");
}

TEST(SweepBlockCli, FormatWritesTheBlockInTheCanonicalLayout) {
  const fs::path d = test::fresh_dir("sweep_block_cli_test", "format");
  write_text(d / "s.glint",
             "glint 1\nparam shininess = 32\n"
             "object o { icosphere 1 material { shininess $shininess } }\n"
             "sweep { param shininess \"1:128:log8\"   zip off\n"
             "  // the frames\n"
             "  file \"out/{shininess}.png\" manifest \"out/m.csv\" }\n");
  const GlintRun r = run_glint_in(d, "format s.glint");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string canonical =
      "glint 1\n"
      "param shininess = 32\n"
      "object o {\n"
      "  icosphere 1\n"
      "  material {\n"
      "    shininess $shininess\n"
      "  }\n"
      "}\n"
      "sweep {\n"
      "  param shininess \"1:128:log8\"\n"
      "  zip off\n"
      "  // the frames\n"
      "  file \"out/{shininess}.png\"\n"
      "  manifest \"out/m.csv\"\n"
      "}\n";
  EXPECT_EQ(r.out, canonical);
  write_text(d / "t.glint", canonical);
  EXPECT_EQ(run_glint_in(d, "format --check t.glint").code, 0);
  EXPECT_EQ(run_glint_in(d, "check t.glint").code, 0);
  // expand leaves the block out with the params it names: one image of these values.
  const GlintRun e = run_glint_in(d, "expand t.glint --set shininess=8");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.out,
            "glint 1\n"
            "object o {\n"
            "  icosphere 1\n"
            "  material {\n"
            "    shininess 8\n"
            "  }\n"
            "}\n");
}

}  // namespace
}  // namespace glint
