// `glint sweep` as a user runs it: exit codes, the located --param error, the wrote lines and
// what --verbose says about re-shading.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace {

using Outcome = glint::test::GlintRun;
using glint::test::slurp;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "sweep_cli_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  std::ofstream(p / "ball.glint") << R"(glint 1
image { size 32 24 }
camera { position [0 0 3] }
param shininess = 32
param x = 0
light l point { position [0 2 5] }
object o { icosphere 1  translate [$x 0 0]
           material { diffuse [0.5 0.5 0.5]  specular [1 1 1]  shininess $shininess } }
)";
  return p;
}

// Runs glint with `args` (shell syntax) in `dir`.
Outcome glint(const fs::path& dir, const std::string& args) {
  return glint::test::run_glint(args, dir);
}

TEST(SweepCli, WritesEveryFrameAndSaysWhichWereReshaded) {
  const fs::path d = scratch("reshade");
  const Outcome r = glint(d,
                          "sweep ball.glint --param shininess=1:64:log3 -o 'f_{shininess}.png' "
                          "--manifest m.csv --sheet sheet.png -v");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote f_1.png\nwrote f_8.png\nwrote f_64.png\nwrote sheet.png\n"
                       "wrote m.csv\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("sweep: 3 frames, grid of shininess (3)\n"
                       "frame 0: rendered fully: the base frame\n"
                       "frames 1-2: re-shaded from frame 0's visibility (only shading "
                       "parameters differ)\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(d / "m.csv"), "index,file,shininess\n0,f_1.png,1\n1,f_8.png,8\n2,f_64.png,64\n");
  // Again: every frame is up to date.
  const Outcome again = glint(d,
                              "sweep ball.glint --param shininess=1:64:log3 -o "
                              "'f_{shininess}.png' -v");
  EXPECT_EQ(again.code, 0);
  EXPECT_NE(again.out.find("frames 0-2: up to date, not rendered (--force renders them)\n"),
            std::string::npos)
      << again.out;
}

TEST(SweepCli, GeometryFramesAreRenderedFullyWithTheReason) {
  const fs::path d = scratch("geometry");
  const Outcome r = glint(d, "sweep ball.glint --param x=0,0.5 --param shininess=4,16 -v -q");
  // -q and -v exclude each other.
  EXPECT_EQ(r.code, 2);
  const Outcome v = glint(d, "sweep ball.glint --param x=0,0.5 --param shininess=4,16 -v");
  EXPECT_EQ(v.code, 0) << v.err;
  EXPECT_NE(v.out.find("wrote ball_0.png\n"), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("frame 2: rendered fully: the geometry of object \"o\" changed\n"
                       "frame 3: rendered fully: the geometry of object \"o\" changed\n"
                       "frame 1: re-shaded"),
            std::string::npos)
      << v.out;
}

TEST(SweepCli, BadValuesAreLocatedInTheFlag) {
  const fs::path d = scratch("bad");
  const Outcome r = glint(d, "sweep ball.glint --param shininess=1:128:x8");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "<--param>:1:17: error: malformed count \"x8\"\n"
            "    1 | shininess=1:128:x8\n"
            "      |                 ^~\n"
            "hint: the count is a whole number, or log and a whole number: 8 or log8\n");
  const Outcome collide = glint(d, "sweep ball.glint --param shininess=1,2 -o same.png");
  EXPECT_EQ(collide.code, 2);
  EXPECT_EQ(collide.err,
            "<-o>:1:1: error: frames 0 and 1 would both write \"same.png\"\n"
            "    1 | same.png\n"
            "      | ^~~~~~~~\n"
            "hint: put {#} or a swept parameter such as {shininess} in the output pattern\n");
  EXPECT_FALSE(fs::exists(d / "same.png"));
  EXPECT_EQ(glint(d, "sweep ball.glint").code, 2);  // --param is required
}

}  // namespace
