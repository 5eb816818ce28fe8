// The glint command-line subcommands: argv -> batch::Job -> run_job -> printed diagnostics and
// "wrote X" -> exit code. The CLI is the only code that prints or picks an exit code: 0 ok,
// 1 runtime or I/O failure, 2 scene or usage error.
#pragma once

#include <string>
#include <vector>

namespace glint::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitScene = 2;

enum class Verbosity { quiet, normal, verbose };

struct RenderArgs {
  std::string scene;
  std::vector<std::string> outputs;  // -o, may repeat; a directory gets SCENE-STEM.png
  std::vector<std::string> sets;     // NAME=VALUE
  int threads = 0;
  std::string ocio;
  std::string display, view, colorspace;
  int bit_depth = 0;
  bool debug_layers = false;
  std::string debug_light;
  bool werror = false;  // warnings are errors
  Verbosity verbosity = Verbosity::normal;
};

struct CheckArgs {
  std::vector<std::string> scenes;
  std::vector<std::string> sets;
  std::string ocio;
  bool werror = false;
  Verbosity verbosity = Verbosity::normal;
};

int run_render(const RenderArgs& args);
int run_check(const CheckArgs& args);

}  // namespace glint::cli
