// The glint program as a user runs it: exit codes, messages, outputs, and an end-to-end
// render of an examples/ scene checked against the lighting equation evaluated by hand.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "glint/color/color_pipeline.h"
#include "glint/io/image_writer.h"
#include "glint/render/camera.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "cli_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs glint with `args` (shell syntax) from the repository root.
Outcome glint(const std::string& args) {
  static int n = 0;
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "cli_test";
  fs::create_directories(dir);
  // ctest runs tests in parallel processes: the pid keeps their capture files apart.
  const std::string id = std::to_string(getpid()) + "-" + std::to_string(n++);
  const fs::path out = dir / ("out" + id + ".txt");
  const fs::path err = dir / ("err" + id + ".txt");
  const std::string cmd = std::string("cd '") + GLINT_SOURCE_DIR + "' && env -u OCIO '" +
                          GLINT_EXE + "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                          "' </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* kTiny = R"(glint 1
image { size 32 24 }
camera { position [0 0 3] }
light l point { position [0 0 5] }
object o { icosphere 1  material { diffuse [0.5 0.5 0.5] } }
)";

TEST(Cli, Version) {
  const Outcome r = glint("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("glint 0.1.0 (commit ", 0), 0u) << r.out;  // the rest: usage_cli_test
}

TEST(Cli, HelpListsSubcommandsAndFlags) {
  Outcome r = glint("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("render"), std::string::npos);
  EXPECT_NE(r.out.find("check"), std::string::npos);
  r = glint("render --help");
  EXPECT_EQ(r.code, 0);
  for (const char* flag : {"--output", "--set", "--threads", "--ocio", "--display", "--view",
                           "--colorspace", "--quiet", "--verbose", "--bit-depth"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(glint("").code, 2);
  EXPECT_EQ(glint("frobnicate").code, 2);
  EXPECT_EQ(glint("render").code, 2);
  EXPECT_EQ(glint("render a.glint --threads 0").code, 2);
  EXPECT_EQ(glint("render a.glint --display sRGB").code, 2);  // --view missing
  EXPECT_EQ(glint("render a.glint --quiet --verbose").code, 2);
  EXPECT_EQ(glint("render a.glint --bit-depth 12").code, 2);
}

TEST(Cli, RenderWritesPngAndExrFromOneRender) {
  const fs::path d = scratch("render");
  write(d / "tiny.glint", kTiny);
  const Outcome r = glint("render " + (d / "tiny.glint").string() + " -o " +
                          (d / "a.png").string() + " -o " + (d / "a.exr").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + (d / "a.png").string() + "\nwrote " + (d / "a.exr").string() + "\n");
  EXPECT_EQ(r.err, "");
  const io::ImageFileInfo png = io::read_image_info((d / "a.png").string());
  EXPECT_EQ(png.width, 32);
  EXPECT_EQ(png.height, 24);
  EXPECT_EQ(png.type, io::PixelType::uint8);
  const io::ImageFileInfo exr = io::read_image_info((d / "a.exr").string());
  EXPECT_EQ(exr.type, io::PixelType::half);
  bool scene_recorded = false;
  for (const auto& [k, v] : exr.metadata)
    if (k == "glint:scene") scene_recorded = v == (d / "tiny.glint").string();
  EXPECT_TRUE(scene_recorded);
  // Only the two images are left behind: no temporary files.
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file();
  EXPECT_EQ(files, 3);
}

TEST(Cli, OutputIntoADirectoryAndQuiet) {
  const fs::path d = scratch("dir");
  write(d / "tiny.glint", kTiny);
  fs::create_directories(d / "out");
  const Outcome r =
      glint("render -q " + (d / "tiny.glint").string() + " -o " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::exists(d / "out" / "tiny.png"));
}

TEST(Cli, SceneErrorsExitTwoWithDiagnostics) {
  const fs::path d = scratch("bad");
  write(d / "bad.glint", "glint 1\nobject o { icosphere 1  shading phongg }\n");
  const Outcome r = glint("render " + (d / "bad.glint").string() + " -o " + (d / "x.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.glint:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error:"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

TEST(Cli, MissingSceneFileExitsTwo) {
  const Outcome r = glint("render /nonexistent/scene.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scene.glint"), std::string::npos) << r.err;
}

TEST(Cli, SetFlags) {
  const fs::path d = scratch("set");
  write(d / "p.glint", std::string(kTiny) + "param k = 0.5\n");
  Outcome r = glint("check " + (d / "p.glint").string() + " --set nothere=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nothere"), std::string::npos) << r.err;
  r = glint("check " + (d / "p.glint").string() + " --set novalue");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--set expects NAME=VALUE"), std::string::npos) << r.err;
  r = glint("check " + (d / "p.glint").string() + " --set k=0.25");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(Cli, CheckReportsEveryFile) {
  const fs::path d = scratch("check");
  write(d / "good.glint", kTiny);
  write(d / "bad.glint", "glint 1\nimage { size 0 10 }\n");
  Outcome r = glint("check " + (d / "good.glint").string());
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, (d / "good.glint").string() + ": ok\n");
  r = glint("check " + (d / "good.glint").string() + " " + (d / "bad.glint").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.glint:2:"), std::string::npos) << r.err;
}

// At the misspelled string, with the suggestion and the choices on the hint line.
TEST(Cli, CheckValidatesOutputColourNamesAtTheString) {
  const fs::path d = scratch("outnames");
  write(d / "o.glint", std::string(kTiny) + "output { display \"sRGB\"  view \"Standrd\" }\n");
  const Outcome r = glint("check " + (d / "o.glint").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, (d / "o.glint").string() +
                       ":6:31: error: unknown view \"Standrd\" in embedded glint config for "
                       "display \"sRGB\"\n"
                       "    6 | output { display \"sRGB\"  view \"Standrd\" }\n"
                       "      |                               ^~~~~~~~~\n"
                       "hint: did you mean \"Standard\"? valid views: \"Standard\", "
                       "\"ACES 1.0 - SDR Video\", \"Raw\"\n");
  EXPECT_EQ(glint("render -q " + (d / "o.glint").string() + " -o " + (d / "x.png").string()).code,
            2);
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

TEST(Cli, DevicesAndPipesAreNotScenes) {
  Outcome r = glint("check /dev/zero");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

TEST(Cli, UnwritableOutputExitsOneAndLeavesNothing) {
  const fs::path d = scratch("unwritable");
  write(d / "tiny.glint", kTiny);
  const Outcome r = glint("render " + (d / "tiny.glint").string() + " -o " +
                          (d / "no" / "such" / "dir" / "x.png").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("x.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "no"));
}

TEST(Cli, UnknownFormatAndBadDepthAreUsageErrors) {
  const fs::path d = scratch("format");
  write(d / "tiny.glint", kTiny);
  Outcome r = glint("render " + (d / "tiny.glint").string() + " -o " + (d / "x.bmp").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown image format"), std::string::npos);
  r = glint("render " + (d / "tiny.glint").string() + " -o " + (d / "x.jpg").string() +
            " --bit-depth 16");
  EXPECT_EQ(r.code, 2);
  r = glint("render " + (d / "tiny.glint").string() + " -o " + (d / "x.png").string() +
            " --display sRGB --view Nope");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("Nope"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

// A failed -o does not abandon the others: each is attempted, the failure reported, exit 1.
TEST(Cli, EveryOutputIsAttemptedAndReported) {
  const fs::path d = scratch("every");
  write(d / "tiny.glint", kTiny);
  const std::string bad = (d / "no" / "a.png").string();
  const Outcome r = glint("render " + (d / "tiny.glint").string() + " -o " + bad + " -o " +
                          (d / "b.png").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "glint: error: cannot write \"" + bad + "\": no directory \"" +
                       (d / "no").string() +
                       "\"\nhint: create it, or pass --mkdir to create missing output folders\n");
  EXPECT_EQ(r.out, "wrote " + (d / "b.png").string() + "\n");
  EXPECT_TRUE(fs::exists(d / "b.png"));
}

TEST(Cli, WerrorIsAcceptedByRenderAndCheck) {
  const fs::path d = scratch("werror");
  write(d / "tiny.glint", kTiny);
  EXPECT_EQ(glint("check --werror " + (d / "tiny.glint").string()).code, 0);
  EXPECT_EQ(
      glint("render --werror -q " + (d / "tiny.glint").string() + " -o " + (d / "x.png").string())
          .code,
      0);
  EXPECT_NE(glint("render --help").out.find("--werror"), std::string::npos);
  EXPECT_NE(glint("check --help").out.find("--werror"), std::string::npos);
}

TEST(Cli, DebugLayersInExr) {
  const fs::path d = scratch("debug");
  write(d / "tiny.glint", kTiny);
  const Outcome r = glint("render " + (d / "tiny.glint").string() + " -o " +
                          (d / "x.exr").string() + " --debug-light l");
  ASSERT_EQ(r.code, 0) << r.err;
  const io::ImageFileInfo info = io::read_image_info((d / "x.exr").string());
  EXPECT_EQ(info.channel_names.size(), 19u);
  EXPECT_EQ(glint("render " + (d / "tiny.glint").string() + " -o " + (d / "y.exr").string() +
                  " --debug-light nolight")
                .code,
            2);
}

// The issue's oracle: glint's 8-bit PNG equals oiiotool's display transform of glint's own
// float EXR within 1/255, with glint's embedded config (serialized for oiiotool) and with the
// ASWF CG config from ../shared (--ocio).
void expect_png_matches_oiiotool(const std::string& config, const std::string& display,
                                 const std::string& view, const fs::path& d) {
  const std::string ocio = config.empty() ? "" : " --ocio '" + config + "'";
  const std::string transform = " --display '" + display + "' --view '" + view + "'";
  // Small, with HDR values (clamp off) so the tone-mapping views see more than [0, 1].
  const std::string scene = (d / "hdr.glint").string();
  write(scene, R"(glint 1
image { size 160 120  background [0.02 0.03 0.05] }
camera { position [0 1 4]  look_at [0 0 0] }
lighting { clamp off }
light key point { position [2 3 3]  diffuse [3 2.5 2]  specular [4 4 4] }
light fill directional { direction [1 -0.2 -0.5]  diffuse [0.1 0.2 0.5] }
object s { icosphere 3  material { diffuse [0.8 0.3 0.2]  specular [1 1 1]  shininess 30 }
           shading phong }
object f { plane 4  translate [0 -1 0]  scale 3  material { diffuse [0.5 0.5 0.5] }  shading gouraud }
)");
  ASSERT_EQ(glint("render " + scene + " --bit-depth 32 -o " + (d / "l.exr").string() + ocio).code,
            0);
  const Outcome r = glint("render " + scene + " -o " + (d / "l.png").string() + ocio + transform);
  ASSERT_EQ(r.code, 0) << r.err;
  std::string cfg = config;
  if (cfg.empty()) {
    cfg = (d / "embedded.ocio").string();
    std::ofstream(cfg) << color::ColorPipeline::embedded().serialize();
  }
  const std::string source =
      config.empty() ? color::ColorPipeline::embedded().linear_source() : "Linear Rec.709 (sRGB)";
  const std::string cmd = "oiiotool --colorconfig '" + cfg + "' '" + (d / "l.exr").string() +
                          "' --ch R,G,B --ociodisplay:from=\"" + source + "\" '" + display + "' '" +
                          view + "' --iscolorspace sRGB -d uint8 -o '" +
                          (d / "oracle.png").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const FloatImage a = io::read_image((d / "l.png").string());
  const FloatImage b = io::read_image((d / "oracle.png").string());
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  int worst = 0;
  size_t differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int k = 0; k < 3; ++k) {
        const int diff = int(std::lround(std::abs(a.pixel(x, y)[k] - b.pixel(x, y)[k]) * 255));
        worst = std::max(worst, diff);
        differing += diff != 0;
      }
  EXPECT_LE(worst, 1) << display << " / " << view;
  std::printf("[oracle] %s / %s: max %d code(s), %zu samples differ\n", display.c_str(),
              view.c_str(), worst, differing);
}

TEST(Cli, PngEqualsOiiotoolOnGlintsExr) {
  if (std::system("oiiotool --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  const fs::path d = scratch("oracle");
  expect_png_matches_oiiotool("", "sRGB", "Standard", d);
  expect_png_matches_oiiotool("", "sRGB", "ACES 1.0 - SDR Video", d);
  const std::string cg =
      std::string(GLINT_SHARED_DIR) + "/ocio/cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio";
  if (!fs::exists(cg)) GTEST_SKIP() << cg << " missing";
  expect_png_matches_oiiotool(cg, "sRGB - Display", "ACES 1.0 - SDR Video", d);
  expect_png_matches_oiiotool(cg, "sRGB - Display", "Un-tone-mapped", d);
}

// examples/spot_ball.glint end to end: the floor pixel straight below the image centre must
// equal the GL lighting equation evaluated here in double for the floor point that pixel
// sees (the floor is flat, so every sample of the pixel lies on it), and the corner pixel
// must be the background. Float EXR: 1e-4; PNG: the sRGB encoding of those values ±1 code.
TEST(Cli, EndToEndExampleMatchesTheEquation) {
  const fs::path d = scratch("e2e");
  const Outcome r =
      glint("render examples/spot_ball.glint --bit-depth 32 -o " + (d / "s.exr").string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(glint("render examples/spot_ball.glint -o " + (d / "s.png").string()).code, 0);
  const FloatImage exr = io::read_image((d / "s.exr").string());
  const FloatImage png = io::read_image((d / "s.png").string());
  ASSERT_EQ(exr.width, 800);
  ASSERT_EQ(exr.height, 600);

  // Background: [0.05 0.05 0.08] linear; sRGB-encoded 8-bit codes 63 63 80.
  EXPECT_EQ(exr.pixel(0, 0)[0], 0.05f);
  EXPECT_EQ(exr.pixel(0, 0)[2], 0.08f);
  EXPECT_EQ(std::lround(png.pixel(0, 0)[0] * 255), 63);
  EXPECT_EQ(std::lround(png.pixel(0, 0)[2] * 255), 80);

  // The floor point seen through pixel (400, 560).
  Camera cam;
  cam.position = vec3(0, 1.5f, 5);
  cam.look_at = vec3(0, 0.5f, 0);
  cam.fov_y_deg = 45;
  const glm::dmat4 view(render::view_matrix(cam));
  const glm::dmat4 inv = glm::inverse(glm::dmat4(render::projection_matrix(cam, 800, 600)) * view);
  const int px = 400, py = 560;
  const double xn = 2.0 * (px + 0.5) / 800 - 1, yn = 1 - 2.0 * (py + 0.5) / 600;
  glm::dvec4 a = inv * glm::dvec4(xn, yn, -1, 1), b = inv * glm::dvec4(xn, yn, 1, 1);
  const glm::dvec3 p0 = glm::dvec3(a) / a.w, p1 = glm::dvec3(b) / b.w;
  const glm::dvec3 hit = p0 + (-p0.y / (p1.y - p0.y)) * (p1 - p0);
  ASSERT_LT(std::abs(hit.x), 5.0);
  ASSERT_LT(std::abs(hit.z), 5.0);

  // The equation in eye space (matte_floor, blinn_phong, non-local viewer).
  const glm::dvec3 P = glm::dvec3(view * glm::dvec4(hit, 1));
  const glm::dvec3 n = glm::normalize(glm::dvec3(view * glm::dvec4(0, 1, 0, 0)));
  const glm::dvec3 ka(0.35, 0.35, 0.35), kd(0.6, 0.6, 0.58), ks(0.15), v(0, 0, 1);
  const double shininess = 8;
  glm::dvec3 c = ka * 0.2;  // scene ambient 0.2
  {  // key: spot at [2 4 3], direction [-0.5 -1 -0.6], cutoff 30°, exponent 20, att [1 0 0.02]
    const glm::dvec3 lp = glm::dvec3(view * glm::dvec4(2, 4, 3, 1));
    const glm::dvec3 sd = glm::normalize(glm::dvec3(view * glm::dvec4(-0.5, -1, -0.6, 0)));
    const glm::dvec3 L = glm::normalize(lp - P);
    const double dist = glm::length(lp - P);
    const double att = 1.0 / (1 + 0.02 * dist * dist);
    const double s = glm::dot(-L, sd);
    const double spot = s > std::cos(glm::radians(30.0)) ? std::pow(s, 20) : 0.0;
    const double nl = glm::dot(n, L);
    glm::dvec3 term(0.0);
    if (nl > 0) {
      term += nl * kd * glm::dvec3(1, 0.95, 0.85);
      term += std::pow(std::max(glm::dot(n, glm::normalize(L + v)), 0.0), shininess) * ks;
    }
    c += att * spot * term;
  }
  {  // fill: directional, travelling [1 -0.3 -0.4], diffuse [0.15 0.18 0.3], no specular
    const glm::dvec3 L = glm::normalize(glm::dvec3(view * glm::dvec4(-1, 0.3, 0.4, 0)));
    c += std::max(glm::dot(n, L), 0.0) * kd * glm::dvec3(0.15, 0.18, 0.3);
  }
  c = glm::clamp(c, 0.0, 1.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(exr.pixel(px, py)[k], c[k], 1e-4) << k;
    const double lin = c[k];
    const double srgb = lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
    EXPECT_NEAR(png.pixel(px, py)[k] * 255.0, std::round(srgb * 255.0), 1.0) << k;
  }
  EXPECT_GT(c[0], 0.1);  // the pixel is inside the spot: the test sees the key light
}

}  // namespace
}  // namespace glint
