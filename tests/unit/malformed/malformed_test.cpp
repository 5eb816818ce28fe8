// The malformed-input corpus, tests/malformed/: every <case>.glint is checked by the built
// glint (`glint check`, run from the repository root) and must give the exit code and the
// first diagnostic line that its <case>.expected holds (two lines; the repository's own
// absolute path is written $SRC there). The generated cases come
// from scripts/make_malformed.py; see there to add one.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace glint {
namespace {

const fs::path kCorpus = fs::path(GLINT_SOURCE_DIR) / "tests" / "malformed";

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(kCorpus)) {
    if (e.is_regular_file() && e.path().extension() == ".glint") {
      names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The first line of `s`, with the repository's absolute path written as $SRC: an output path
// that escapes is reported as what it resolves to, and that differs between checkouts.
std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  const std::string root = fs::weakly_canonical(GLINT_SOURCE_DIR).string();
  for (size_t at = line.find(root); at != std::string::npos; at = line.find(root, at)) {
    line.replace(at, root.size(), "$SRC");
  }
  return line;
}

class Malformed : public ::testing::TestWithParam<std::string> {};

TEST_P(Malformed, FirstDiagnosticAndExitCode) {
  const std::string name = GetParam();
  const fs::path expected_file = kCorpus / (name + ".expected");
  ASSERT_TRUE(fs::is_regular_file(expected_file)) << "missing " << expected_file;
  std::istringstream expected(slurp(expected_file));
  std::string code_line, diag_line;
  std::getline(expected, code_line);
  std::getline(expected, diag_line);

  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "malformed_test";
  fs::create_directories(dir);
  const fs::path err = dir / (name + "." + std::to_string(getpid()) + ".err");
  const std::string cmd = std::string("cd '") + GLINT_SOURCE_DIR + "' && env -u OCIO '" +
                          GLINT_EXE + "' check 'tests/malformed/" + name +
                          ".glint' >/dev/null 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  const std::string stderr_text = slurp(err);
  fs::remove(err);
  ASSERT_TRUE(WIFEXITED(status)) << "glint did not exit normally";
  EXPECT_EQ(std::to_string(WEXITSTATUS(status)), code_line);
  EXPECT_EQ(first_line(stderr_text), diag_line);
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(case_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

TEST(MalformedCorpus, HasAtLeast200Cases) {
  EXPECT_GE(case_names().size(), 200u);
}

}  // namespace
}  // namespace glint
