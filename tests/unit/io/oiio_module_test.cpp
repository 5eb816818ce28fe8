// The OpenImageIO module (src/io/oiio_module.h) is loaded only when an EXR, TIFF or JPEG file is
// written or an image file read: `glint check`, `glint --version` and PNG output run without
// it, `glint render` to EXR fails without it with the located load error, and this test binary
// finds it from the build tree.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "glint/io/image_reader.h"
#include "glint/io/image_writer.h"
#include "io/oiio_module.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

fs::path scratch() {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "oiio_module_test" / std::to_string(getpid());
  fs::create_directories(p);
  return p;
}

constexpr const char* kMissing = "/nonexistent/libglint_oiio.so";

// Runs glint with `args` from the repository root, the module looked for at kMissing only.
Outcome glint_without_module(const std::string& args) {
  const fs::path dir = scratch();
  const fs::path out = dir / "out.txt";
  const fs::path err = dir / "err.txt";
  const std::string cmd = std::string("cd '") + GLINT_SOURCE_DIR +
                          "' && env -u OCIO GLINT_OIIO_MODULE=" + kMissing + " '" + GLINT_EXE +
                          "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                          "' </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

TEST(OiioModule, VersionRunsWithoutTheModule) {
  const Outcome r = glint_without_module("--version");
  EXPECT_EQ(r.code, 0);
  // The whole text is checked in usage_cli_test.cpp; OIIO's version comes without the module.
  EXPECT_EQ(r.out.rfind("glint 0.1.0 (commit ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nOpenImageIO 2.4.7.1 (image module, loaded on first use)\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(OiioModule, CheckRunsWithoutTheModule) {
  const Outcome r = glint_without_module("check examples/lights.glint");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
}

constexpr const char* kTinyScene =
    "glint 1\nimage { size 8 6 }\ncamera { position [0 0 3] }\n"
    "light l point { position [0 0 5] }\nobject o { icosphere 1 }\n";

TEST(OiioModule, RenderToExrWithoutTheModuleFailsNamingItsPath) {
  const fs::path dir = scratch();
  std::ofstream(dir / "tiny.glint") << kTinyScene;
  const fs::path exr = dir / "tiny.exr";
  fs::remove(exr);
  const Outcome r = glint_without_module("render '" + (dir / "tiny.glint").string() + "' -o '" +
                                         exr.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "glint: error: cannot write \"" + exr.string() +
                       "\": cannot load the image module ($GLINT_OIIO_MODULE): " + kMissing +
                       ": cannot open shared object file: No such file or directory\n");
  EXPECT_FALSE(fs::exists(exr));
}

// PNG is encoded, and glint's PNG headers read, by libpng in glint itself (src/io/png_file.h):
// a PNG render, a PNG sweep and a PNG batch, rendered or up to date, never load the module.
TEST(OiioModule, PngRendersSweepsAndBatchesRunWithoutTheModule) {
  const fs::path dir = scratch();
  std::ofstream(dir / "tiny.glint")
      << "glint 1\nparam s = 8\nimage { size 8 6 }\ncamera { position [0 0 3] }\n"
         "light l point { position [0 0 5] }\n"
         "object o { icosphere 1  material { shininess $s } }\n";
  const std::vector<std::string> outputs = {"tiny.png", "s_0.png", "s_1.png", "b/tiny.png"};
  for (const std::string& name : outputs) fs::remove(dir / name);
  auto arg = [&](const std::string& name) {
    return std::string(" '").append((dir / name).string()).append("'");
  };
  Outcome r = glint_without_module("render" + arg("tiny.glint") + " -o" + arg("tiny.png"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  r = glint_without_module("sweep" + arg("tiny.glint") + " --param s=1,2 -q -o" + arg("s_{#}.png"));
  EXPECT_EQ(r.code, 0) << r.err;
  r = glint_without_module("batch" + arg("tiny.glint") + " -q -o" + arg("b"));
  EXPECT_EQ(r.code, 0) << r.err;
  // Again: the up-to-date check reads the PNG's metadata without the module too.
  r = glint_without_module("batch" + arg("tiny.glint") + " -o" + arg("b"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("batch: 0 rendered, 1 up to date, 0 failed"), std::string::npos) << r.out;
  for (const std::string& name : outputs) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(dir / name));
    const io::ImageFileInfo info = io::read_image_info((dir / name).string());  // loads it here
    EXPECT_EQ(info.width, 8);
    EXPECT_EQ(info.height, 6);
  }
}

// In this process the module comes from the build tree (GLINT_OIIO_MODULE unset by ctest).
TEST(OiioModule, TestBinariesLoadItFromTheBuildTree) {
  if (std::getenv("GLINT_OIIO_MODULE") != nullptr) GTEST_SKIP() << "GLINT_OIIO_MODULE is set";
  FloatImage img;
  img.width = 2;
  img.height = 1;
  img.channel_names = {"R", "G", "B"};
  img.pixels.resize(6);
  for (size_t i = 0; i < 6; ++i) img.pixels[i] = float(i) / 5.f;
  const std::string path = (scratch() / "two.png").string();
  io::write_image(path, img, {io::PixelType::uint8, {}});
  const FloatImage back = io::read_image(path);
  ASSERT_EQ(back.pixels.size(), 6u);
  EXPECT_EQ(back.pixels[0], 0.f);
  EXPECT_EQ(back.pixels[5], 1.f);
  EXPECT_EQ(std::lround(back.pixels[1] * 255.f), 51);  // 0.2 stored as 51 of 255
  EXPECT_NE(slurp("/proc/self/maps").find("/libglint_oiio.so"), std::string::npos);
}

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

const io::OiioModule& module() {
  std::string why;
  const io::OiioModule* m = io::oiio_module(why);
  if (m == nullptr) throw std::runtime_error(why);
  return *m;
}

FloatImage constant(int width, int height, float value) {
  FloatImage img;
  img.width = width;
  img.height = height;
  img.channel_names = {"R", "G", "B"};
  img.pixels.resize(size_t(width) * size_t(height) * 3);
  for (float& v : img.pixels) v = value;
  return img;
}

// The contact sheet's operations, behind the same seam.
TEST(OiioModule, ResizeKeepsAConstantImageConstant) {
  const FloatImage src = constant(8, 4, 0.5f);
  FloatImage out;
  std::string why;
  ASSERT_TRUE(module().resize(src, 2, 1, out, why)) << why;
  EXPECT_EQ(out.width, 2);
  EXPECT_EQ(out.height, 1);
  EXPECT_EQ(out.channel_names, src.channel_names);
  ASSERT_EQ(out.pixels.size(), 6u);
  for (float v : out.pixels) EXPECT_NEAR(v, 0.5f, 1e-6f);
}

TEST(OiioModule, TextIsDrawnInsideItsMeasuredExtent) {
  if (!fs::exists(kFont)) GTEST_SKIP() << kFont << " missing (fonts-dejavu-core)";
  io::TextExtent e;
  std::string why;
  ASSERT_TRUE(module().text_size("Hg", 20, kFont, e, why)) << why;
  EXPECT_LT(e.xbegin, e.xend);
  EXPECT_LT(e.ybegin, 0);  // H rises above the baseline
  EXPECT_GT(e.yend, 0);    // g descends below it
  FloatImage img = constant(64, 32, 0.f);
  const int x = 10, baseline = 22;
  ASSERT_TRUE(module().render_text(img, x, baseline, "Hg", 20, kFont, {1.f, 1.f, 1.f}, why)) << why;
  int lit = 0, outside = 0;
  for (int py = 0; py < img.height; ++py) {
    for (int px = 0; px < img.width; ++px) {
      if (img.pixel(px, py)[0] == 0.f) continue;
      ++lit;
      const bool inside = px >= x + e.xbegin && px < x + e.xend && py >= baseline + e.ybegin &&
                          py < baseline + e.yend;
      outside += inside ? 0 : 1;
    }
  }
  EXPECT_GT(lit, 20);
  EXPECT_EQ(outside, 0);
}

TEST(OiioModule, AMissingFontIsAReason) {
  io::TextExtent e;
  std::string why;
  EXPECT_FALSE(module().text_size("Hg", 20, "/nonexistent/font.ttf", e, why));
  EXPECT_EQ(why, "OpenImageIO cannot draw text with this font");
}

}  // namespace
}  // namespace glint
