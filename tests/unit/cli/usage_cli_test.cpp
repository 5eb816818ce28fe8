// The conventions users bring to a command line: `glint help [COMMAND]`, an unknown command
// named with the closest one, every usage error prefixed "glint: error:", the program called
// glint whatever argv[0] is, a --set vector split by the shell, --version, reading the scene
// from standard input, and -o into a missing folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "glint/io/image_writer.h"
#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

using test::run_glint;
using test::write_text;

fs::path dir_for_test() {
  return test::fresh_dir("usage_cli_test",
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

const char* kTiny = R"(glint 1
image { size 8 6 }
camera { position [0 0 3] }
light l point { position [0 0 5] }
object o { icosphere 1  material { diffuse [0.5 0.5 0.5] } }
)";

TEST(UsageCli, UnknownCommandIsNamedWithTheClosestOne) {
  const fs::path d = dir_for_test();
  const test::GlintRun r = run_glint("rendr scene.glint", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: unknown command \"rendr\"; did you mean \"render\"?\n"
            "hint: run 'glint help' for the commands\n");
  EXPECT_EQ(run_glint("frobnicate", d).err,
            "glint: error: unknown command \"frobnicate\"\n"
            "hint: run 'glint help' for the commands\n");
}

TEST(UsageCli, HelpPrintsTheUsageOfGlintOrOfOneCommand) {
  const fs::path d = dir_for_test();
  test::GlintRun r = run_glint("help", d);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, run_glint("--help", d).out);
  EXPECT_NE(r.out.find("Usage: glint [OPTIONS] SUBCOMMAND"), std::string::npos) << r.out;
  for (const char* cmd : {"render", "batch", "sweep", "check", "deps", "serve", "help"})
    EXPECT_NE(r.out.find(std::string("\n  ") + cmd), std::string::npos) << cmd;
  r = run_glint("help render", d);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, run_glint("render --help", d).out);
  EXPECT_EQ(r.out.rfind("Render scenes", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("Usage: glint render [OPTIONS] scenes..."), std::string::npos) << r.out;
  r = run_glint("help chek", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "glint: error: unknown command \"chek\"; did you mean \"check\"?\n");
}

// argv[0] is whatever path ran the program; the usage names it glint.
TEST(UsageCli, UsageNamesGlintNotArgvZero) {
  const fs::path d = dir_for_test();
  fs::create_symlink(GLINT_EXE, d / "renamed-binary");
  const test::GlintRun r = test::run_program((d / "renamed-binary").string(), "check --help", d);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Usage: glint check"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("renamed-binary"), std::string::npos) << r.out;
}

TEST(UsageCli, EveryCli11ErrorHasGlintsPrefixAndAHint) {
  const fs::path d = dir_for_test();
  test::GlintRun r = run_glint("render a.glint --bogus", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: The following argument was not expected: --bogus\n"
            "hint: run 'glint help render' for the usage\n");
  r = run_glint("render a.glint --threads 0", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: --threads: Value 0 not in range 1 to 1024\n"
            "hint: run 'glint help render' for the usage\n");
  r = run_glint("", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: A subcommand is required\n"
            "hint: run 'glint help' for the usage\n");
}

TEST(UsageCli, ASetVectorSplitByTheShellGetsAHintToQuote) {
  const fs::path d = dir_for_test();
  write_text(d / "s.glint", std::string(kTiny) + "param c = [1 1 1]\n");
  // What the shell passes for an unquoted `--set c=[1 0 0]`.
  test::GlintRun r = run_glint("render s.glint --set c=[1 0 0] -o x.png", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: --set \"c=[1\" is cut short: the shell split the vector at its "
            "spaces\nhint: quote it: --set 'c=[1 0 0]'\n");
  EXPECT_FALSE(fs::exists(d / "x.png"));
  r = run_glint("check s.glint --set=c=[0.5 0.25 1]", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: --set \"c=[0.5\" is cut short: the shell split the vector at its "
            "spaces\nhint: quote it: --set 'c=[0.5 0.25 1]'\n");
  // Quoted, it is one argument and fine.
  r = run_glint("check -q s.glint --set 'c=[1 0 0]'", d);
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(UsageCli, VersionNamesGlintItsCommitAndTheLibraries) {
  const fs::path d = dir_for_test();
  // No image module to load: --version must not need it.
  const test::GlintRun r =
      run_glint("--version", d, {}, "GLINT_OIIO_MODULE=/nonexistent/libglint_oiio.so");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> lines;
  for (size_t b = 0, e; (e = r.out.find('\n', b)) != std::string::npos; b = e + 1)
    lines.push_back(r.out.substr(b, e - b));
  ASSERT_EQ(lines.size(), 6u) << r.out;
  EXPECT_EQ(lines[0].rfind("glint 0.1.0 (commit ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("unknown"), 13u) << "configured from a git checkout: " << lines[0];
  EXPECT_EQ(lines[1], "scene format: glint 1");
  EXPECT_EQ(lines[2], "OpenImageIO 2.4.7.1 (image module, loaded on first use)");
  EXPECT_EQ(lines[3], "libpng 1.6.39 (PNG files)");
  EXPECT_EQ(lines[4], "OpenColorIO 2.1.2");
  EXPECT_EQ(lines[5].rfind("oneTBB ", 0), 0u) << lines[5];
  EXPECT_NE(lines[5].find(" (interface "), std::string::npos) << lines[5];
}

TEST(UsageCli, CheckOfSeveralScenesNamesTheSceneInSetErrors) {
  const fs::path d = dir_for_test();
  write_text(d / "a.glint",
             "glint 1\nparam k = 1\nimage { size 8 $k }\ncamera { position [0 0 3] }\n"
             "object o { icosphere 1 }\n");
  write_text(d / "b.glint", kTiny);
  const test::GlintRun r = run_glint("check a.glint b.glint --set k=2", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "a.glint: ok\n");
  EXPECT_EQ(r.err,
            "<--set>:1:1: error: --set names no parameter \"k\" (scene \"b.glint\")\n"
            "    1 | k=2\n"
            "      | ^\n"
            "hint: the scene defines no parameters\n");
  // One scene: the scene is the one on the line, and the message stays as it was.
  EXPECT_EQ(run_glint("check b.glint --set k=2", d).err,
            "<--set>:1:1: error: --set names no parameter \"k\"\n"
            "    1 | k=2\n"
            "      | ^\n"
            "hint: the scene defines no parameters\n");
}

TEST(UsageCli, RenderDashReadsTheSceneFromStandardInput) {
  const fs::path d = dir_for_test();
  // The include resolves against the current directory.
  write_text(d / "lib" / "grey.glint", "glint 1\nmaterial grey { diffuse [0.5 0.5 0.5] }\n");
  write_text(d / "in.glint", R"(glint 1
include "lib/grey.glint"
image { size 8 6  background [0.2 0.4 0.6] }
camera { position [0 0 3] }
object o { icosphere 1  material grey }
)");
  test::GlintRun r = run_glint("render - -o x.png", d, (d / "in.glint").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote x.png\n");
  const io::ImageFileInfo info = io::read_image_info((d / "x.png").string());
  bool named = false;
  for (const auto& [k, v] : info.metadata) named = named || (k == "glint:scene" && v == "<stdin>");
  EXPECT_TRUE(named);
  // Without -o or an output block: stdin.png.
  r = run_glint("render -q -", d, (d / "in.glint").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "stdin.png"));
  // Diagnostics name <stdin>.
  write_text(d / "bad.glint", "glint 1\nobject o { icosphere 1  shading phongg }\n");
  r = run_glint("render - -o y.png", d, (d / "bad.glint").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("<stdin>:2:", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(d / "y.png"));
  r = run_glint("render - - -o z.png", d, (d / "in.glint").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "glint: error: the scene \"-\" (standard input) is given 2 times\n");
}

// -o into a missing folder is an error that names --mkdir; with it, the folder is made.
TEST(UsageCli, OutputIntoAMissingFolderNeedsMkdir) {
  const fs::path d = dir_for_test();
  write_text(d / "s.glint", kTiny);
  test::GlintRun r = run_glint("render s.glint -o new/sub/x.png", d);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "glint: error: cannot write \"new/sub/x.png\": no directory \"new/sub\"\n"
            "hint: create it, or pass --mkdir to create missing output folders\n");
  EXPECT_FALSE(fs::exists(d / "new"));
  r = run_glint("render s.glint --mkdir -o new/sub/x.png", d);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote new/sub/x.png\n");
  EXPECT_TRUE(fs::is_regular_file(d / "new" / "sub" / "x.png"));
}

}  // namespace
}  // namespace glint
