// Runs every tests/diagnostics/<case>.glint and compares the formatted diagnostics with
// <case>.expected byte for byte. An optional <case>.args holds one `--set NAME=VALUE` per
// line. Paths are passed relative to the source tree (the test changes into it), so the
// expected text is the same on every machine. GLINT_UPDATE_EXPECTED=1 rewrites the files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "glint/scene/load.h"

namespace glint::scene {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> cases() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / "tests/diagnostics")) {
    if (e.is_regular_file() && e.path().extension() == ".glint") {
      names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

class DiagnosticsCase : public testing::TestWithParam<std::string> {};

TEST_P(DiagnosticsCase, MatchesExpected) {
  const std::string name = GetParam();
  fs::path root(GLINT_SOURCE_DIR);
  fs::path old_cwd = fs::current_path();
  fs::current_path(root);
  const std::string rel = "tests/diagnostics/" + name;

  LoadOptions options;
  if (fs::exists(rel + ".args")) {
    std::istringstream args(read_file(rel + ".args"));
    std::string line;
    while (std::getline(args, line)) {
      if (line.rfind("--set ", 0) != 0) continue;
      std::string kv = line.substr(6);
      size_t eq = kv.find('=');
      options.overrides.push_back(
          {kv.substr(0, eq), eq == std::string::npos ? "" : kv.substr(eq + 1)});
    }
  }
  SourceManager sm;
  Diagnostics diags;
  auto scene = load_scene(rel + ".glint", options, sm, diags);
  std::string actual = format_diagnostics(diags, sm);
  fs::current_path(old_cwd);

  // A case whose diagnostics are warnings only loads; every other case fails.
  const bool errors = diags.has_errors();
  EXPECT_EQ(bool(scene), !errors) << "a scene loads exactly when it has no errors";
  EXPECT_FALSE(diags.items().empty()) << "every diagnostics case reports something";
  fs::path expected_path = root / (rel + ".expected");
  if (const char* update = std::getenv("GLINT_UPDATE_EXPECTED"); update && *update == '1') {
    std::ofstream(expected_path, std::ios::binary) << actual;
  }
  ASSERT_TRUE(fs::exists(expected_path)) << "missing " << expected_path;
  EXPECT_EQ(actual, read_file(expected_path));
}

INSTANTIATE_TEST_SUITE_P(Diagnostics, DiagnosticsCase, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

TEST(DiagnosticsSuite, HasEnoughCases) {
  EXPECT_GE(cases().size(), 25u);
}

}  // namespace
}  // namespace glint::scene
