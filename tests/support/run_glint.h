// Runs the glint program as a user does, for the CLI tests: exit code, stdout and stderr of
// one command. Header-only, test code only (GLINT_EXE and GLINT_BINARY_DIR come from
// tests/CMakeLists.txt). The older CLI test files still carry their own copy of this.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace glint::test {

struct GlintRun {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// `glint ARGS` (shell syntax) run in `dir`, without $OCIO and $GLINT_PATH.
inline GlintRun run_glint(const std::filesystem::path& dir, const std::string& args) {
  static int n = 0;
  const std::filesystem::path capture = std::filesystem::path(GLINT_BINARY_DIR) / "run_glint";
  std::filesystem::create_directories(capture);
  // ctest runs tests in parallel processes: the pid keeps their capture files apart.
  const std::string id = std::to_string(getpid()) + "-" + std::to_string(n++);
  const std::filesystem::path out = capture / ("out" + id + ".txt");
  const std::filesystem::path err = capture / ("err" + id + ".txt");
  const std::string cmd = "cd '" + dir.string() + "' && env -u OCIO -u GLINT_PATH '" + GLINT_EXE +
                          "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                          "' </dev/null";
  const int status = std::system(cmd.c_str());
  GlintRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace glint::test
