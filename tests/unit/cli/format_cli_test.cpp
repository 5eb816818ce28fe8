// `glint format` and `glint expand` as a user runs them: output, exit codes, in-place
// rewriting, and that formatted and expanded scenes render to the same pixels as the
// originals.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "glint/io/image_reader.h"
#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

using test::run_glint_in;
using test::slurp;
using test::write_text;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "format_cli_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

const fs::path kRoot = GLINT_SOURCE_DIR;

// Renders `scene` (relative to `dir`) to a 32-bit EXR and returns its pixels.
std::vector<float> render_pixels(const fs::path& dir, const std::string& scene,
                                 const std::string& out) {
  const test::GlintRun r =
      run_glint_in(dir, "render -q --bit-depth 32 -o '" + out + "' '" + scene + "'");
  EXPECT_EQ(r.code, 0) << scene << "\n" << r.err;
  if (r.code != 0) return {};
  const FloatImage img = io::read_image((dir / out).string());
  return std::vector<float>(img.pixels.begin(), img.pixels.end());
}

const char* kMessy =
    "glint 1\n"
    "// a light\n"
    "light key point { position [0 4 10.50] }  // the key\n"
    "\n\n"
    "object o { icosphere 2  material { diffuse [0.8 0.2 0.2] } }\n";

const char* kCanonical =
    "glint 1\n"
    "// a light\n"
    "light key point {\n"
    "  position [0 4 10.5]\n"
    "} // the key\n"
    "\n"
    "object o {\n"
    "  icosphere 2\n"
    "  material {\n"
    "    diffuse [0.8 0.2 0.2]\n"
    "  }\n"
    "}\n";

TEST(FormatCli, PrintsTheCanonicalLayout) {
  const fs::path d = scratch("print");
  write_text(d / "s.glint", kMessy);
  const test::GlintRun r = run_glint_in(d, "format s.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, kCanonical);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(slurp(d / "s.glint"), kMessy);  // printed, not rewritten
}

TEST(FormatCli, CheckNamesFilesNotInCanonicalLayout) {
  const fs::path d = scratch("check");
  write_text(d / "messy.glint", kMessy);
  write_text(d / "tidy.glint", kCanonical);
  test::GlintRun r = run_glint_in(d, "format --check tidy.glint");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
  r = run_glint_in(d, "format --check tidy.glint messy.glint");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "messy.glint\n");
  EXPECT_EQ(r.err, "");
}

TEST(FormatCli, InPlaceRewritesOnlyWhatIsNotCanonical) {
  const fs::path d = scratch("inplace");
  write_text(d / "messy.glint", kMessy);
  write_text(d / "tidy.glint", kCanonical);
  const auto tidy_time = fs::last_write_time(d / "tidy.glint");
  const test::GlintRun r = run_glint_in(d, "format -i messy.glint tidy.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(slurp(d / "messy.glint"), kCanonical);
  EXPECT_EQ(fs::last_write_time(d / "tidy.glint"), tidy_time);
  // No temporary file is left beside them.
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++files;
  EXPECT_EQ(files, 2u);
  EXPECT_EQ(run_glint_in(d, "format --check messy.glint").code, 0);
}

TEST(FormatCli, ASyntaxErrorIsReportedAndNothingIsFormatted) {
  const fs::path d = scratch("error");
  write_text(d / "bad.glint", "glint 1\nobject o { cube 1 scale 2 2 }\n");
  const test::GlintRun r = run_glint_in(d, "format -i bad.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "bad.glint:2:27: error: too many values for \"scale\" (it takes 1)\n"
            "    2 | object o { cube 1 scale 2 2 }\n"
            "      |                           ^\n"
            "hint: usage: scale S | [SX SY SZ]\n");
  EXPECT_EQ(slurp(d / "bad.glint"), "glint 1\nobject o { cube 1 scale 2 2 }\n");
}

TEST(FormatCli, UsageErrorsExitTwo) {
  const fs::path d = scratch("usage");
  write_text(d / "a.glint", kCanonical);
  write_text(d / "b.glint", kCanonical);
  test::GlintRun r = run_glint_in(d, "format a.glint b.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: format prints one scene, and 2 were given\n"
            "hint: use --check or -i for several files\n");
  EXPECT_EQ(run_glint_in(d, "format --check -i a.glint").code, 2);
  r = run_glint_in(kRoot, "format tests/data/gltf/Box/Box.glb");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: \"tests/data/gltf/Box/Box.glb\" is a glTF file, not a glint scene\n");
  r = run_glint_in(kRoot, "expand tests/data/gltf/Box/Box.glb");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("glint: error: \"tests/data/gltf/Box/Box.glb\" is a glTF file, not a "
                        "glint scene\n",
                        0),
            0u)
      << r.err;
  r = run_glint_in(d, "format missing.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("glint: error: cannot read scene file \"missing.glint\"", 0), 0u) << r.err;
}

// Formatting changes no pixel, includes included.
TEST(FormatCli, FormattedExamplesRenderTheSame) {
  const fs::path d = scratch("render_formatted");
  for (const char* name : {"shading_models.glint", "spot_ball.glint", "npr_cel.glint"}) {
    SCOPED_TRACE(name);
    const test::GlintRun f = run_glint_in(kRoot / "examples", std::string("format ") + name);
    ASSERT_EQ(f.code, 0) << f.err;
    // Next to the original, so that its includes resolve the same way.
    const fs::path formatted =
        kRoot / "examples" / (".formatted-" + std::to_string(getpid()) + name);
    write_text(formatted, f.out);
    const std::vector<float> a = render_pixels(kRoot / "examples", name, (d / "a.exr").string());
    const std::vector<float> b =
        render_pixels(kRoot / "examples", formatted.filename().string(), (d / "b.exr").string());
    fs::remove(formatted);
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b);
  }
}

// --- glint expand ---

const char* kIncluded =
    "glint 1\n"
    "material base { diffuse [0.8 0.2 0.2]  shininess $shine }\n";

const char* kScene =
    "glint 1\n"
    "// dropped: expand writes no comments\n"
    "image { size 40 30 }\n"
    "camera { position [0 0 12] }\n"
    "param shine = 2^4\n"
    "param n = 3\n"
    "include \"inc/mats.glint\"\n"
    "light key point { position [0 4 10] }\n"
    "repeat i 0..$n-1 {\n"
    "  light spot spot { position [($i-1)*3 4 2]  direction [0 -1 0]  cutoff 30deg  exponent "
    "2^$i }\n"
    "  object ball { icosphere 2  translate [($i - 1)*2.5 0 0]  scale 0.5+$i/4  material base  "
    "lights [spot key] }\n"
    "}\n";

const char* kExpanded =
    "glint 1\n"
    "image {\n"
    "  size 40 30\n"
    "}\n"
    "camera {\n"
    "  position [0 0 12]\n"
    "}\n"
    "material base {\n"
    "  diffuse [0.8 0.2 0.2]\n"
    "  shininess 16\n"
    "}\n"
    "light key point {\n"
    "  position [0 4 10]\n"
    "}\n"
    "light \"spot[0]\" spot {\n"
    "  position [-3 4 2]\n"
    "  direction [0 -1 0]\n"
    "  cutoff 30deg\n"
    "  exponent 1\n"
    "}\n"
    "object \"ball[0]\" {\n"
    "  icosphere 2\n"
    "  translate [-2.5 0 0]\n"
    "  scale 0.5\n"
    "  material base\n"
    "  lights [\"spot[0]\" key]\n"
    "}\n"
    "light \"spot[1]\" spot {\n"
    "  position [0 4 2]\n"
    "  direction [0 -1 0]\n"
    "  cutoff 30deg\n"
    "  exponent 2\n"
    "}\n"
    "object \"ball[1]\" {\n"
    "  icosphere 2\n"
    "  translate [0.0 0 0]\n"
    "  scale 0.75\n"
    "  material base\n"
    "  lights [\"spot[1]\" key]\n"
    "}\n"
    "light \"spot[2]\" spot {\n"
    "  position [3 4 2]\n"
    "  direction [0 -1 0]\n"
    "  cutoff 30deg\n"
    "  exponent 4\n"
    "}\n"
    "object \"ball[2]\" {\n"
    "  icosphere 2\n"
    "  translate [2.5 0 0]\n"
    "  scale 1.0\n"
    "  material base\n"
    "  lights [\"spot[2]\" key]\n"
    "}\n";

TEST(ExpandCli, WritesOutIncludesParamsExpressionsAndRepeats) {
  const fs::path d = scratch("expand");
  write_text(d / "inc" / "mats.glint", kIncluded);
  write_text(d / "scene.glint", kScene);
  const test::GlintRun r = run_glint_in(d, "expand scene.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, kExpanded);
  // The expansion is self-contained, already canonical, and renders the same pixels.
  write_text(d / "expanded.glint", r.out);
  EXPECT_EQ(run_glint_in(d, "format --check expanded.glint").code, 0);
  const std::vector<float> a = render_pixels(d, "scene.glint", "a.exr");
  const std::vector<float> b = render_pixels(d, "expanded.glint", "b.exr");
  ASSERT_EQ(a.size(), 40u * 30u * 4u);
  EXPECT_TRUE(a == b);
}

TEST(ExpandCli, SetAndIncludeDirectories) {
  const fs::path d = scratch("expand_set");
  write_text(d / "lib" / "mats.glint", kIncluded);
  write_text(d / "scene.glint",
             "glint 1\nparam shine = 2\ninclude \"mats.glint\"\n"
             "object o { cube 1  material base }\n");
  const test::GlintRun r = run_glint_in(d, "expand scene.glint -I lib --set shine=2^5");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "glint 1\n"
            "material base {\n"
            "  diffuse [0.8 0.2 0.2]\n"
            "  shininess 32\n"
            "}\n"
            "object o {\n"
            "  cube 1\n"
            "  material base\n"
            "}\n");
}

TEST(ExpandCli, ASceneErrorIsReportedAsCheckReportsIt) {
  const fs::path d = scratch("expand_error");
  write_text(d / "bad.glint", "glint 1\nparam a = 1\nobject o { cube $b }\n");
  const test::GlintRun r = run_glint_in(d, "expand bad.glint");
  const test::GlintRun c = run_glint_in(d, "check -q bad.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, c.err);
  EXPECT_NE(r.err.find("error: undefined parameter \"$b\""), std::string::npos) << r.err;
  EXPECT_EQ(run_glint_in(d, "expand bad.glint --set nope").code, 2);
}

// A path spelled in an included file is relative to that file; written out in the main file
// it is made relative to the main file's folder.
TEST(ExpandCli, PathsOfIncludedFilesAreRebased) {
  const fs::path d = scratch("expand_paths");
  fs::create_directories(d / "inc" / "models");
  fs::copy_file(kRoot / "tests/data/gltf/Box/Box.glb", d / "inc" / "models" / "box.glb");
  write_text(d / "inc" / "model.glint", "glint 1\ngltf box \"models/box.glb\" { scale 2 }\n");
  write_text(d / "scene.glint",
             "glint 1\nimage { size 24 16 }\ncamera { position [2 2 3]  look_at [0 0 0] }\n"
             "light key directional { direction [-1 -1 -1] }\ninclude \"inc/model.glint\"\n");
  const test::GlintRun r = run_glint_in(d, "expand scene.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("gltf box \"inc/models/box.glb\" {\n  scale 2\n}\n"), std::string::npos)
      << r.out;
  write_text(d / "expanded.glint", r.out);
  EXPECT_TRUE(render_pixels(d, "scene.glint", "a.exr") ==
              render_pixels(d, "expanded.glint", "b.exr"));
}

// Examples with includes, params, arithmetic, repeat and light linking: the expansion renders
// the same pixels.
TEST(ExpandCli, ExpandedScenesRenderTheSame) {
  const fs::path d = scratch("render_expanded");
  for (const char* name :
       {"examples/shading_models.glint", "examples/spot_ball.glint", "tests/spec/repeat.glint",
        "tests/spec/light_links.glint", "tests/spec/arithmetic.glint"}) {
    SCOPED_TRACE(name);
    const test::GlintRun e = run_glint_in(kRoot, std::string("expand ") + name);
    ASSERT_EQ(e.code, 0) << e.err;
    write_text(d / "expanded.glint", e.out);
    const std::vector<float> a = render_pixels(kRoot, name, (d / "a.exr").string());
    const std::vector<float> b = render_pixels(d, "expanded.glint", "b.exr");
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b);
  }
}

}  // namespace
}  // namespace glint
