// Output that tells the truth: the colour space each file is labelled with (read back through
// glint's OIIO read path, and with iinfo as the oracle), the same metadata in PNG, TIFF, JPEG
// and EXR, a bit depth per output, transparent backgrounds (premultiplied EXR, straight PNG)
// and the EXR-stays-linear rule for display/view from the scene or the command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "glint/color/color_pipeline.h"
#include "glint/io/image_writer.h"
#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

using test::run_glint;
using test::write_text;

fs::path dir_for_test() {
  return test::fresh_dir("output_cli_test",
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

std::map<std::string, std::string> metadata(const fs::path& p) {
  std::map<std::string, std::string> m;
  for (const auto& [k, v] : io::read_image_info(p.string()).metadata) m[k] = v;
  return m;
}

// `iinfo -v FILE`, the oracle for what OIIO itself reads from the file.
std::string iinfo(const fs::path& p) {
  const fs::path out = p.string() + ".iinfo";
  const std::string cmd = "iinfo -v '" + p.string() + "' >'" + out.string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return test::slurp(out);
}

bool have_iinfo() {
  return std::system("iinfo --help >/dev/null 2>&1") == 0;
}

const char* kScene = R"(glint 1
param k = 0.5
image { size 16 12  background [0.2 0.4 0.6] }
camera { position [0 0 3] }
light l point { position [0 0 5] }
object o { icosphere 1  material { diffuse [$k $k $k] } }
)";

TEST(OutputCli, EveryFormatCarriesTheSameMetadata) {
  const fs::path d = dir_for_test();
  write_text(d / "s.glint", kScene);
  const test::GlintRun r = run_glint("render s.glint -o a.png -o a.tif -o a.jpg -o a.exr", d);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"a.png", "a.tif", "a.jpg", "a.exr"}) {
    std::map<std::string, std::string> m = metadata(d / f);
    EXPECT_EQ(m["glint:version"], "0.1.0") << f;
    EXPECT_EQ(m["glint:scene"], "s.glint") << f;
    EXPECT_EQ(m["glint:params"], "k=0.5") << f;
    EXPECT_EQ(m["glint:ocio_config"], "embedded glint config") << f;
    EXPECT_EQ(m["glint:input_hash"].size(), 64u) << f;
    // The frame's work: an icosphere of subdivision 1 has 80 triangles.
    EXPECT_EQ(m["glint:triangles"], "80") << f;
    EXPECT_NE(m["glint:triangles_rasterized"], "") << f;
    EXPECT_NE(m["glint:samples_covered"], "0") << f;
    EXPECT_NE(m["glint:shaded"], "") << f;
    EXPECT_NE(m["glint:render_ms"].find('.'), std::string::npos) << f;
    EXPECT_EQ(m.count("ImageDescription"), 0u) << f << ": unpacked";
  }
  EXPECT_EQ(metadata(d / "a.png")["glint:output_transform"], "sRGB / Standard");
  EXPECT_EQ(metadata(d / "a.tif")["glint:output_transform"], "sRGB / Standard");
  EXPECT_EQ(metadata(d / "a.jpg")["glint:output_transform"], "sRGB / Standard");
  EXPECT_EQ(metadata(d / "a.exr").count("glint:output_transform"), 0u);
  // The same triangles in every file of one render.
  EXPECT_EQ(metadata(d / "a.png")["glint:shaded"], metadata(d / "a.exr")["glint:shaded"]);
  if (!have_iinfo()) GTEST_SKIP() << "no iinfo";
  // What OIIO itself reads: the attributes in PNG and EXR, the packed description in TIFF and
  // JPEG.
  EXPECT_NE(iinfo(d / "a.png").find("glint:scene: \"s.glint\""), std::string::npos);
  EXPECT_NE(iinfo(d / "a.exr").find("glint:scene: \"s.glint\""), std::string::npos);
  for (const char* f : {"a.tif", "a.jpg"}) {
    const std::string info = iinfo(d / f);
    // iinfo prints the description's newlines as \n.
    EXPECT_NE(info.find("ImageDescription: \"glint metadata\\nglint:version=0.1.0\\nglint:"
                        "scene=s.glint\\nglint:params=k=0.5\\n"),
              std::string::npos)
        << f << "\n"
        << info;
  }
}

TEST(OutputCli, ColorSpaceNamesWhatWasWritten) {
  const fs::path d = dir_for_test();
  write_text(d / "s.glint", kScene);
  ASSERT_EQ(run_glint("render s.glint -o a.png -o a.tif -o a.jpg -o a.exr", d).code, 0);
  EXPECT_EQ(metadata(d / "a.png")["oiio:ColorSpace"], "sRGB - Display");
  EXPECT_EQ(metadata(d / "a.tif")["oiio:ColorSpace"], "sRGB - Display");
  EXPECT_EQ(metadata(d / "a.jpg")["oiio:ColorSpace"], "sRGB - Display");
  EXPECT_EQ(metadata(d / "a.exr")["oiio:ColorSpace"], "Linear Rec.709 (sRGB)");
  EXPECT_EQ(metadata(d / "a.exr")["glint:colorspace"], "Linear Rec.709 (sRGB)");

  // The Raw view is data: not labelled sRGB, and its 8-bit values are the linear ones
  // quantised, as OpenGL writes them (background 0.2 0.4 0.6 -> 51 102 153).
  test::GlintRun r = run_glint("render s.glint --display sRGB --view Raw -o raw.png -o raw.tif", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(metadata(d / "raw.png")["oiio:ColorSpace"], "raw");
  EXPECT_EQ(metadata(d / "raw.tif")["oiio:ColorSpace"], "raw");
  const FloatImage raw = io::read_image((d / "raw.png").string());
  EXPECT_EQ(std::lround(raw.pixel(0, 0)[0] * 255), 51);
  EXPECT_EQ(std::lround(raw.pixel(0, 0)[1] * 255), 102);
  EXPECT_EQ(std::lround(raw.pixel(0, 0)[2] * 255), 153);

  // Scene-linear ACEScg in a PNG: written as asked, labelled ACEScg, and warned about.
  r = run_glint("render s.glint --colorspace ACEScg -o cg.png", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err,
            "glint: warning: \"cg.png\" gets scene-linear \"ACEScg\" values, and PNG is a "
            "display-referred format\n"
            "hint: write .exr for scene-linear data, or give a display and view\n");
  EXPECT_EQ(metadata(d / "cg.png")["oiio:ColorSpace"], "ACEScg");
  // An EXR of it is not warned about.
  r = run_glint("render s.glint --colorspace ACEScg -o cg.exr", d);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(metadata(d / "cg.exr")["oiio:ColorSpace"], "ACEScg");

  // A display-referred EXR is not labelled linear.
  r = run_glint("render s.glint --colorspace 'sRGB - Texture' -o tx.exr", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(metadata(d / "tx.exr")["oiio:ColorSpace"], "sRGB - Texture");

  if (!have_iinfo()) GTEST_SKIP() << "no iinfo";
  // OIIO itself: PNG keeps the name; TIFF carries it only in glint's description (OIIO writes
  // nothing for a name it does not know, so a raw TIFF is not read as sRGB); EXR as
  // glint:colorspace (OIIO reads every EXR as "Linear", whatever was written).
  EXPECT_NE(iinfo(d / "a.png").find("oiio:ColorSpace: \"sRGB - Display\""), std::string::npos);
  EXPECT_NE(iinfo(d / "raw.png").find("oiio:ColorSpace: \"raw\""), std::string::npos);
  EXPECT_NE(iinfo(d / "cg.png").find("oiio:ColorSpace: \"ACEScg\""), std::string::npos);
  const std::string raw_tif = iinfo(d / "raw.tif");
  EXPECT_EQ(raw_tif.find("oiio:ColorSpace: \"sRGB\""), std::string::npos) << raw_tif;
  EXPECT_NE(raw_tif.find("glint:colorspace=raw\\n"), std::string::npos) << raw_tif;
  EXPECT_NE(iinfo(d / "tx.exr").find("glint:colorspace: \"sRGB - Texture\""), std::string::npos);
}

// `-o a.png -o b.exr:32`: 8-bit PNG and float EXR from one render.
TEST(OutputCli, EachOutputMayNameItsBitDepth) {
  const fs::path d = dir_for_test();
  write_text(d / "s.glint", kScene);
  const test::GlintRun r = run_glint("render s.glint -o a.png -o b.exr:32 -o c.tif:16 -v", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote a.png\nwrote b.exr\nwrote c.tif\n", 0), 0u) << r.out;
  EXPECT_EQ(io::read_image_info((d / "a.png").string()).type, io::PixelType::uint8);
  EXPECT_EQ(io::read_image_info((d / "b.exr").string()).type, io::PixelType::float32);
  EXPECT_EQ(io::read_image_info((d / "c.tif").string()).type, io::PixelType::uint16);
  // Float: the background exactly as the scene gives it.
  EXPECT_EQ(io::read_image((d / "b.exr").string()).pixel(0, 0)[0], 0.2f);
  const test::GlintRun bad = run_glint("render s.glint -o a.jpg:16", d);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err,
            "glint: error: cannot write 16-bit \"a.jpg\"\n"
            "hint: PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)\n");
}

// The rule is one: a display and view never apply to EXR, from the block or the command line.
TEST(OutputCli, ExrStaysLinearUnderADisplayFromTheSceneOrTheCommandLine) {
  const fs::path d = dir_for_test();
  write_text(d / "block.glint",
             std::string(kScene) + "output { display \"sRGB\"  view \"ACES 1.0 - SDR Video\" }\n");
  write_text(d / "plain.glint", kScene);
  ASSERT_EQ(run_glint("render block.glint -o scene.exr:32 -o scene.png", d).code, 0);
  ASSERT_EQ(run_glint("render plain.glint --display sRGB --view 'ACES 1.0 - SDR Video' -o "
                      "cli.exr:32 -o cli.png",
                      d)
                .code,
            0);
  for (const char* f : {"scene.exr", "cli.exr"}) {
    const FloatImage img = io::read_image((d / f).string());
    EXPECT_EQ(img.pixel(0, 0)[0], 0.2f) << f;
    EXPECT_EQ(img.pixel(0, 0)[1], 0.4f) << f;
    EXPECT_EQ(img.pixel(0, 0)[2], 0.6f) << f;
    EXPECT_EQ(metadata(d / f)["oiio:ColorSpace"], "Linear Rec.709 (sRGB)") << f;
  }
  // The PNGs did get the view, the same from either place.
  const FloatImage a = io::read_image((d / "scene.png").string());
  const FloatImage b = io::read_image((d / "cli.png").string());
  EXPECT_EQ(a.pixels, b.pixels);
  const auto want =
      color::ColorPipeline::embedded().processor({"", "sRGB", "ACES 1.0 - SDR Video"});
  float bg[3] = {0.2f, 0.4f, 0.6f};
  want.apply_rgb(bg, 1);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(std::lround(a.pixel(0, 0)[k] * 255), std::lround(bg[k] * 255));
  EXPECT_EQ(metadata(d / "scene.png")["glint:output_transform"], "sRGB / ACES 1.0 - SDR Video");
}

// The stored codes of a 4-channel 8-bit image, pixel by pixel (row-major), as OIIO reads them
// without associating alpha: `oiiotool --dumpdata` prints each pixel's integers, then its
// floats in brackets.
std::vector<std::array<int, 4>> stored_codes(const fs::path& p) {
  const fs::path out = p.string() + ".dump";
  const std::string cmd = "oiiotool --iconfig oiio:UnassociatedAlpha 1 --dumpdata '" + p.string() +
                          "' >'" + out.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::vector<std::array<int, 4>> codes;
  std::istringstream text(test::slurp(out));
  std::string line;
  while (std::getline(text, line)) {
    const size_t colon = line.find("): ");
    if (line.find("Pixel (") == std::string::npos || colon == std::string::npos) continue;
    std::array<int, 4> c{};
    std::istringstream(line.substr(colon + 3)) >> c[0] >> c[1] >> c[2] >> c[3];
    codes.push_back(c);
  }
  return codes;
}

// `background none`: alpha is the covered fraction; EXR premultiplied (its colour is that of
// the render over black), PNG straight.
TEST(OutputCli, TransparentBackgroundPremultipliedInExrStraightInPng) {
  if (std::system("oiiotool --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  const fs::path d = dir_for_test();
  const std::string body = R"(
camera { position [0 0 3] }
light l point { position [1 2 5] }
object o { icosphere 2  material { diffuse [0.8 0.5 0.2] } }
)";
  write_text(d / "t.glint", "glint 1\nimage { size 24 18  samples 4  background none }" + body);
  write_text(d / "k.glint", "glint 1\nimage { size 24 18  samples 4  background [0 0 0] }" + body);
  test::GlintRun r = run_glint("render t.glint -o t.exr:32 -o t.png -o t.tif", d);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run_glint("render k.glint -o k.exr:32 -o k.png", d).code, 0);
  const FloatImage t = io::read_image((d / "t.exr").string());
  const FloatImage k = io::read_image((d / "k.exr").string());
  const FloatImage kpng = io::read_image((d / "k.png").string());
  ASSERT_EQ(io::read_image_info((d / "t.png").string()).channel_names.size(), 4u);
  ASSERT_EQ(io::read_image_info((d / "t.tif").string()).channel_names.size(), 4u);
  ASSERT_EQ(kpng.channels(), 3);
  const std::vector<std::array<int, 4>> png = stored_codes(d / "t.png");
  ASSERT_EQ(png.size(), size_t(t.width * t.height));
  EXPECT_EQ(stored_codes(d / "t.tif"), png);
  const auto srgb = color::ColorPipeline::embedded().processor({"", "sRGB", "Standard"});
  int partial = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const float* p = t.pixel(x, y);
      const std::array<int, 4>& code = png[size_t(y * t.width + x)];
      const float a = p[3];
      // Alpha is a multiple of 1/4 (4 samples), the colour exactly the opaque render's over
      // black: premultiplied.
      ASSERT_EQ(a * 4, std::round(a * 4)) << x << "," << y;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(p[c], k.pixel(x, y)[c]) << x << "," << y;
      ASSERT_EQ(code[3], std::lround(a * 255)) << x << "," << y;
      // PNG: the straight colour, display-encoded; 0 where nothing is covered.
      float straight[3] = {0, 0, 0};
      if (a > 0)
        for (int c = 0; c < 3; ++c) straight[c] = p[c] / a;
      srgb.apply_rgb(straight, 1);
      for (int c = 0; c < 3; ++c) {
        const long want = a > 0 ? std::lround(std::clamp(straight[c], 0.0f, 1.0f) * 255) : 0;
        ASSERT_EQ(code[size_t(c)], want) << x << "," << y << " " << c;
      }
      // Fully covered: the same codes as the opaque render's PNG.
      if (a == 1) {
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(code[size_t(c)], std::lround(kpng.pixel(x, y)[c] * 255)) << x << "," << y;
        }
      }
      partial += a > 0 && a < 1;
    }
  EXPECT_GT(partial, 0);
  // Off the object: transparent; on it: opaque.
  EXPECT_EQ(t.pixel(0, 0)[3], 0.0f);
  EXPECT_EQ(t.pixel(0, 0)[0], 0.0f);
  EXPECT_EQ(t.pixel(12, 9)[3], 1.0f);
  EXPECT_EQ(png[0][3], 0);
  EXPECT_EQ(png[size_t(9 * t.width + 12)][3], 255);
  // An opaque scene's EXR has alpha 1 everywhere, its PNG no alpha channel.
  EXPECT_EQ(k.pixel(0, 0)[3], 1.0f);
  EXPECT_EQ(metadata(d / "t.png")["oiio:ColorSpace"], "sRGB - Display");
}

// A sweep's frames are labelled and carry alpha exactly as glint render's files.
TEST(OutputCli, SweepFramesAreLabelledAndTransparentAsRenderOutputs) {
  if (std::system("oiiotool --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  const fs::path d = dir_for_test();
  write_text(d / "t.glint", R"(glint 1
param k = 0.5
image { size 24 18  samples 4  background none }
camera { position [0 0 3] }
light l point { position [1 2 5] }
object o { icosphere 2  material { diffuse [$k 0.5 0.2] } }
)");
  test::GlintRun r = run_glint("sweep t.glint --param k=0.25,0.75 -o 'f_{k}.png'", d);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run_glint("render t.glint --set k=0.75 -o r.png -o r.exr", d).code, 0);
  ASSERT_EQ(run_glint("sweep t.glint --param k=0.75 -o 'e_{k}.exr'", d).code, 0);
  EXPECT_EQ(metadata(d / "f_0.75.png")["oiio:ColorSpace"], "sRGB - Display");
  EXPECT_EQ(metadata(d / "e_0.75.exr")["oiio:ColorSpace"], "Linear Rec.709 (sRGB)");
  EXPECT_EQ(stored_codes(d / "f_0.75.png"), stored_codes(d / "r.png"));
  const FloatImage e = io::read_image((d / "e_0.75.exr").string());
  const FloatImage re = io::read_image((d / "r.exr").string());
  ASSERT_EQ(e.channels(), 4);
  EXPECT_EQ(e.pixel(0, 0)[3], 0.0f);
  EXPECT_EQ(e.pixel(12, 9)[3], 1.0f);
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(e.pixel(x, y)[c], re.pixel(x, y)[c]) << x << "," << y;
}

}  // namespace
}  // namespace glint
