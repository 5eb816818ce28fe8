// Runs the glint executable as a user would, for the CLI tests: a shell command line in a
// folder, with optional standard input, capturing the exit code, stdout and stderr. $OCIO and
// $GLINT_PATH are unset so that the machine's environment cannot change the outcome.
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

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  if (!p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh folder under the build tree for one test (ctest runs tests in parallel processes).
inline std::filesystem::path fresh_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(GLINT_BINARY_DIR) / suite / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// `exe ARGS` run in `cwd`, stdin from `stdin_path` (empty: /dev/null), `env` prepended
// (VAR=VALUE ... or empty).
inline GlintRun run_program(const std::string& exe, const std::string& args,
                            const std::filesystem::path& cwd, const std::string& stdin_path = {},
                            const std::string& env = {}) {
  static int n = 0;
  const std::string id = std::to_string(::getpid()) + "-" + std::to_string(n++);
  const std::filesystem::path out = cwd / (".out" + id), err = cwd / (".err" + id);
  const std::string cmd = "cd '" + cwd.string() + "' && env -u OCIO -u GLINT_PATH " + env + " '" +
                          exe + "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                          "' <'" + (stdin_path.empty() ? "/dev/null" : stdin_path) + "'";
  const int status = std::system(cmd.c_str());
  GlintRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline GlintRun run_glint(const std::string& args, const std::filesystem::path& cwd,
                          const std::string& stdin_path = {}, const std::string& env = {}) {
  return run_program(GLINT_EXE, args, cwd, stdin_path, env);
}

// The same with the folder first: `glint ARGS` run in `dir`.
inline GlintRun run_glint_in(const std::filesystem::path& dir, const std::string& args) {
  return run_program(GLINT_EXE, args, dir);
}

}  // namespace glint::test
