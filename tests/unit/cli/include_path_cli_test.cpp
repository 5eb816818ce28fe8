// The include search path on the command line: -I folders, then $GLINT_PATH, both after the
// including file's own folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

using Outcome = test::GlintRun;

void write(const fs::path& p, const std::string& text) {
  test::write_text(p, text);
}

// Runs `glint check` in `dir` with `env` (VAR=VALUE or empty) and `args`.
Outcome check(const fs::path& dir, const std::string& env, const std::string& args) {
  return test::run_glint("check -q " + args, dir, {}, env);
}

class IncludePath : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this file in parallel processes.
    dir = fs::path(GLINT_BINARY_DIR) / "include_path_cli_test" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    write(dir / "scene" / "s.glint", "glint 1\ninclude \"lib.glint\"\n");
    write(dir / "first" / "lib.glint", "glint 1\nmaterial shared { diffuse [1 0 0] }\n");
    write(dir / "second" / "lib.glint", "glint 1\nbroken here\n");
  }
  fs::path dir;
};

TEST_F(IncludePath, WithoutASearchPathTheIncludeIsMissing) {
  const Outcome r = check(dir, "", "scene/s.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot read included file \"scene/lib.glint\""), std::string::npos)
      << r.err;
}

TEST_F(IncludePath, DashIFindsTheInclude) {
  const Outcome r = check(dir, "", "-I first scene/s.glint");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST_F(IncludePath, GlintPathIsSearchedAfterDashI) {
  // -I first wins over $GLINT_PATH's broken copy; $GLINT_PATH alone finds the broken one.
  EXPECT_EQ(check(dir, "GLINT_PATH=second", "-I first scene/s.glint").code, 0);
  const Outcome r = check(dir, "GLINT_PATH=:second:", "scene/s.glint");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("second/lib.glint:2:1: error"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace glint
