// The glint command-line subcommands: argv -> batch::Job -> run_job -> printed diagnostics and
// "wrote X" -> exit code. The CLI is the only code that prints or picks an exit code: 0 ok,
// 1 runtime or I/O failure (or, for `glint batch`, any failed scene), 2 scene or usage
// error, 130 / 143 interrupted by SIGINT / SIGTERM.
#pragma once

#include <string>
#include <vector>

#include "glint/scene/build.h"

namespace glint::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitScene = 2;

enum class Verbosity { quiet, normal, verbose };

// The flags that render and batch share.
struct RenderFlags {
  std::vector<std::string> sets;  // NAME=VALUE
  int threads = 0;                // 0: all cores
  std::string ocio;
  std::string display, view, colorspace;
  int bit_depth = 0;
  int png_compression = -1;  // --png-compression; -1: the command's default
  bool debug_layers = false;
  std::string debug_light;
  bool werror = false;                    // warnings are errors
  std::vector<std::string> include_dirs;  // -I
  scene::LoadOptions limits;              // --allow-outside, --max-*
  Verbosity verbosity = Verbosity::normal;
};

struct RenderArgs {
  std::vector<std::string> scenes;   // "-": standard input
  std::vector<std::string> outputs;  // -o, may repeat; a directory gets SCENE-STEM.png
  bool mkdir = false;                // --mkdir: create missing output folders
  RenderFlags flags;
};

struct BatchArgs {
  std::vector<std::string> paths;  // scene files and folders
  std::string out_dir;             // -o
  int jobs = 1;                    // -j
  bool force = false;
  std::string report;  // --report FILE.json
  std::string shard;   // --shard K/N
  RenderFlags flags;
};

struct SweepArgs {
  std::string scene;
  std::vector<std::string> params;  // --param NAME=VALUES, may repeat
  bool zip = false;
  std::string pattern;                 // -o; empty: the default pattern (SPEC, "sweep")
  std::string sheet;                   // --sheet FILE
  std::vector<std::string> manifests;  // --manifest FILE.csv|FILE.json, may repeat
  int jobs = 1;                        // -j
  bool force = false;                  // render up-to-date frames too
  bool no_reshade = false;             // render every frame fully
  RenderFlags flags;
};

struct CheckArgs {
  std::vector<std::string> scenes;
  std::vector<std::string> sets;
  std::string ocio;
  bool werror = false;
  std::vector<std::string> include_dirs;  // -I
  scene::LoadOptions limits;              // --allow-outside, --max-*
  Verbosity verbosity = Verbosity::normal;
};

struct DepsArgs {
  std::string scene;
  std::vector<std::string> sets;
};

struct ServeArgs {
  std::string scene;
  std::string bind = "127.0.0.1";
  int port = 8080;
  bool open = false;
  std::string ocio, display, view;
  int threads = 0;
};

// `glint format SCENE... [--check | -i]` (format_command.cpp).
struct FormatArgs {
  std::vector<std::string> scenes;
  bool check = false;     // exit 1, naming each file, when one is not in canonical layout
  bool in_place = false;  // -i: rewrite each file that is not (atomically)
};

// `glint expand SCENE [--set NAME=VALUE]... [-I DIR]...` (expand_command.cpp).
struct ExpandArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::vector<std::string> include_dirs;  // -I
  scene::LoadOptions limits;              // --max-*
};

int run_render(const RenderArgs& args);
int run_batch(const BatchArgs& args);
int run_sweep(const SweepArgs& args);  // sweep_command.cpp
int run_check(const CheckArgs& args);
int run_deps(const DepsArgs& args);
int run_serve(const ServeArgs& args);
int run_format(const FormatArgs& args);
int run_expand(const ExpandArgs& args);

}  // namespace glint::cli
