// The OpenImageIO module (src/io/oiio_module.h) is loaded only when an image file is written or
// read: `glint check` and `glint --version` run without it, `glint render` fails without it
// with the located load error, and this test binary finds it from the build tree.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "glint/io/image_writer.h"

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
  EXPECT_EQ(r.out, "glint 0.1.0\n");
  EXPECT_EQ(r.err, "");
}

TEST(OiioModule, CheckRunsWithoutTheModule) {
  const Outcome r = glint_without_module("check examples/lights.glint");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
}

TEST(OiioModule, RenderWithoutTheModuleFailsNamingItsPath) {
  const fs::path dir = scratch();
  std::ofstream(dir / "tiny.glint") << "glint 1\nimage { size 8 6 }\ncamera { position [0 0 3] }\n"
                                       "light l point { position [0 0 5] }\n"
                                       "object o { icosphere 1 }\n";
  const fs::path png = dir / "tiny.png";
  fs::remove(png);
  const Outcome r = glint_without_module("render '" + (dir / "tiny.glint").string() + "' -o '" +
                                         png.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "glint: error: cannot write \"" + png.string() +
                       "\": cannot load the image module ($GLINT_OIIO_MODULE): " + kMissing +
                       ": cannot open shared object file: No such file or directory\n");
  EXPECT_FALSE(fs::exists(png));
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

}  // namespace
}  // namespace glint
