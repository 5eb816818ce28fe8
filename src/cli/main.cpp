// glint's command line: parses flags with CLI11, installs the interrupt handler and dispatches
// to the subcommands.
#include <signal.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "glint/color/color_pipeline.h"
#include "glint/core/diagnostic.h"
#include "glint/core/parallel.h"
#include "glint/core/version.h"
#include "glint/io/image_writer.h"
#include "glint/io/oiio_version.h"
#include "glint/io/png_version.h"

namespace {

using namespace glint::cli;

// SIGINT and SIGTERM abandon the jobs in flight: their temporary files are unlinked (the only
// files a job has open; finished images are complete and renamed) and the process exits 128 +
// the signal, as a shell reports it. Rerunning the batch resumes: finished outputs are up to
// date. Only async-signal-safe calls here.
extern "C" void on_interrupt(int sig) {
  glint::io::remove_temp_files_in_flight();
  static const char kMessage[] = "\nglint: interrupted\n";
  [[maybe_unused]] const ssize_t n = ::write(2, kMessage, sizeof kMessage - 1);
  ::_exit(128 + sig);
}

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// An option that takes exactly one value each time it is given, so that `--set x=1 SCENE`
// leaves SCENE to the positional arguments.
CLI::Option* one_per_use(CLI::Option* o) {
  return o->allow_extra_args(false);
}

// The flags of render and batch.
// The loader's budgets and confinement (format/SPEC.md §13, Limits), for every command that loads.
void add_limit_flags(CLI::App* cmd, glint::scene::LoadOptions& l) {
  cmd->add_flag("--allow-outside", l.allow_outside,
                "Let the scene's output and sweep blocks write outside the scene file's folder");
  cmd->add_option("--max-includes", l.max_include_files, "Files one scene may read")
      ->type_name("N");
  cmd->add_option("--max-source-bytes", l.max_source_bytes, "Bytes of scene text in all")
      ->type_name("N");
  cmd->add_option("--max-expression-work", l.max_expression_work,
                  "Heightfield expression nodes x vertices evaluated")
      ->type_name("N");
  cmd->add_option("--max-triangles", l.max_frame_triangles, "Triangles of one frame")
      ->type_name("N");
}

void add_render_flags(CLI::App* cmd, RenderFlags& f) {
  add_limit_flags(cmd, f.limits);
  one_per_use(cmd->add_option("--set", f.sets,
                              "Override a scene parameter: NAME=VALUE (may "
                              "repeat)"))
      ->type_name("NAME=VALUE");
  one_per_use(cmd->add_option("-I,--include-dir", f.include_dirs,
                              "Search DIR for includes after the including file's folder (may "
                              "repeat; then $GLINT_PATH)"))
      ->type_name("DIR");
  cmd->add_option("--threads", f.threads, "Render threads in all (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--ocio", f.ocio, "OpenColorIO config file (default: $OCIO, else built-in)")
      ->type_name("CONFIG");
  auto* display = cmd->add_option("--display", f.display, "OCIO display for PNG/TIFF/JPEG");
  auto* view = cmd->add_option("--view", f.view, "OCIO view of the display");
  auto* cs = cmd->add_option("--colorspace", f.colorspace,
                             "OCIO colour space to write instead of a display/view");
  display->needs(view);
  view->needs(display);
  cs->excludes(display)->excludes(view);
  cmd->add_option("--bit-depth", f.bit_depth, "8 or 16 (PNG, TIFF); 16 or 32 (EXR)")
      ->check(CLI::IsMember({8, 16, 32}));
  cmd->add_option("--png-compression", f.png_compression,
                  "PNG zlib level, 0 (fastest) to 9 (smallest); the pixels are the same at "
                  "every level (default: 6, sweep frames 1)")
      ->type_name("LEVEL")
      ->check(CLI::Range(0, 9));
  cmd->add_flag("--debug-layers", f.debug_layers,
                "EXR: add ambient, diffuse, specular and emission layers");
  cmd->add_option("--debug-light", f.debug_light,
                  "EXR: also n.l, spot factor and attenuation of this light (implies "
                  "--debug-layers)")
      ->type_name("NAME");
  cmd->add_flag("--werror", f.werror, "Treat warnings as errors (exit 2)");
  auto* q = cmd->add_flag("-q,--quiet")->description("Print only errors");
  auto* v = cmd->add_flag("-v,--verbose")->description("Print timings and statistics");
  q->excludes(v);
}

void finish_render_flags(CLI::App* cmd, RenderFlags& f) {
  f.verbosity = cmd->count("-q")   ? Verbosity::quiet
                : cmd->count("-v") ? Verbosity::verbose
                                   : Verbosity::normal;
  if (!f.debug_light.empty()) f.debug_layers = true;
}

// Set by CMakeLists.txt at configure time: `git describe --always --dirty`, or "unknown".
#ifndef GLINT_GIT_COMMIT
#define GLINT_GIT_COMMIT "unknown"
#endif

// What `glint --version` prints: glint and the libraries that decide its output. OIIO's is the
// version the image module was built against, so that --version does not load the module.
std::string version_text() {
  return std::string("glint ") + glint::kVersion + " (commit " + GLINT_GIT_COMMIT +
         ")\nscene format: glint " + std::to_string(glint::kFormatVersion) + "\nOpenImageIO " +
         glint::io::oiio_build_version() + " (image module, loaded on first use)\nlibpng " +
         glint::io::png_runtime_version() + " (PNG files)\nOpenColorIO " +
         glint::color::ocio_version() + "\n" + glint::par::runtime_version();
}

// Every CLI11 error as glint prints its own: "glint: error: ...", then where to read more.
std::string failure_message(const CLI::App* app, const CLI::Error& e) {
  std::string help = "glint help";
  for (const CLI::App* sub : app->get_subcommands()) help += " " + sub->get_name();
  return std::string("glint: error: ") + e.what() + "\nhint: run '" + help + "' for the usage\n";
}

// Checks CLI11 cannot make: an unknown command with the closest name, and a --set vector the
// shell split at its spaces (`--set c=[1 0 0]` arrives as "c=[1", "0", "0]"). Prints the error
// and returns false.
bool precheck(int argc, char** argv, const std::vector<std::string>& commands) {
  if (argc >= 2 && argv[1][0] != '-' &&
      std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
    const std::string close = glint::suggest(argv[1], commands);
    std::fprintf(
        stderr, "glint: error: unknown command \"%s\"%s\nhint: run 'glint help' for the commands\n",
        argv[1], close.empty() ? "" : ("; did you mean \"" + close + "\"?").c_str());
    return false;
  }
  for (int i = 1; i < argc; ++i) {
    std::string value;
    if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      value = argv[++i];
    } else if (std::strncmp(argv[i], "--set=", 6) == 0) {
      value = argv[i] + 6;
    } else {
      continue;
    }
    const auto depth = [](const std::string& s) {
      return std::count(s.begin(), s.end(), '[') - std::count(s.begin(), s.end(), ']');
    };
    if (depth(value) <= 0) continue;
    std::string joined = value;
    for (int j = i + 1; j < argc && depth(joined) > 0; ++j) joined += std::string(" ") + argv[j];
    if (depth(joined) != 0) continue;  // not a split vector: the parameter's own error follows
    std::fprintf(stderr,
                 "glint: error: --set \"%s\" is cut short: the shell split the vector at its "
                 "spaces\nhint: quote it: --set '%s'\n",
                 value.c_str(), joined.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"glint: a scene-description batch renderer for shading studies", "glint"};
  app.require_subcommand(1);
  app.failure_message(failure_message);
  app.set_version_flag("--version", version_text);

  RenderArgs r;
  CLI::App* render = app.add_subcommand("render", "Render scenes to PNG, EXR, TIFF or JPEG");
  render->add_option("scenes", r.scenes, "Scene files (.glint); - reads one from standard input")
      ->required();
  render->add_flag("--mkdir", r.mkdir, "Create the output files' missing folders");
  one_per_use(
      render->add_option("-o,--output", r.outputs,
                         "Output image; may repeat (one render, several files). FILE:BITS "
                         "gives it its own bit depth (b.exr:32). A directory gets SCENE.png. "
                         "Default: the scene's output block, else SCENE.png. With several "
                         "scenes, only directories"))
      ->type_name("OUT");
  add_render_flags(render, r.flags);

  BatchArgs b;
  CLI::App* batch = app.add_subcommand(
      "batch", "Render every scene of folders and files into a mirrored output folder");
  batch->add_option("paths", b.paths, "Scene files and folders (searched recursively)")->required();
  batch->add_option("-o,--output", b.out_dir, "Output folder (created)")
      ->required()
      ->type_name("OUTDIR");
  batch->add_option("-j,--jobs", b.jobs, "Scenes rendered at once (they share the threads)")
      ->check(CLI::Range(1, 64));
  batch->add_flag("--force", b.force, "Render up-to-date scenes too");
  batch->add_option("--report", b.report, "Write a JSON report of every job")
      ->type_name("FILE.json");
  batch
      ->add_option("--shard", b.shard,
                   "Render only shard K of N (job i when i mod N = K-1); default: the "
                   "Slurm array task, else all")
      ->type_name("K/N");
  add_render_flags(batch, b.flags);

  SweepArgs s;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Render a scene once per parameter value: a grid or a zip, a contact sheet, a "
      "manifest (from --param, else the scene's sweep block)");
  sweep->add_option("scene", s.scene, "Scene file (.glint)")->required();
  one_per_use(sweep->add_option("--param", s.params,
                                "Sweep a scene parameter: NAME=1,5,10 (a list), NAME=1:128:8 "
                                "(8 values, linear), NAME=1:128:log8 (log); may repeat: a grid, "
                                "the first slowest; replaces the scene's sweep block's "
                                "params and zip"))
      ->type_name("NAME=VALUES");
  sweep->add_flag("--zip", s.zip, "Pair the k-th values of every --param instead of a grid");
  sweep
      ->add_option("-o,--output", s.pattern,
                   "Output pattern: {NAME}, {scene}, {#} (frame index, zero-padded), #### "
                   "(default: the output block's file with _{#}, else {scene}_{#}.png)")
      ->type_name("PATTERN");
  sweep->add_option("--sheet", s.sheet, "Also write a contact sheet of every frame")
      ->type_name("FILE");
  one_per_use(sweep->add_option("--manifest", s.manifests,
                                "Also write the frames' values and files (.csv or .json; may "
                                "repeat)"))
      ->type_name("FILE");
  sweep->add_option("-j,--jobs", s.jobs, "Frames rendered at once (they share the threads)")
      ->check(CLI::Range(1, 64));
  sweep->add_flag("--force", s.force, "Render up-to-date frames too");
  sweep->add_flag("--no-reshade", s.no_reshade,
                  "Rasterize every frame instead of re-shading shading-only changes");
  add_render_flags(sweep, s.flags);

  CheckArgs c;
  CLI::App* check = app.add_subcommand("check", "Parse and validate scenes without rendering");
  check->add_option("scenes", c.scenes, "Scene files")->required();
  one_per_use(
      check->add_option("--set", c.sets, "Override a scene parameter: NAME=VALUE (may repeat)"))
      ->type_name("NAME=VALUE");
  check
      ->add_option("--ocio", c.ocio,
                   "OpenColorIO config to check output names against (default: $OCIO, else "
                   "built-in)")
      ->type_name("CONFIG");
  check->add_flag("--werror", c.werror, "Treat warnings as errors (exit 2)");
  add_limit_flags(check, c.limits);
  one_per_use(check->add_option("-I,--include-dir", c.include_dirs,
                                "Search DIR for includes after the including file's folder (may "
                                "repeat; then $GLINT_PATH)"))
      ->type_name("DIR");
  auto* cq = check->add_flag("-q,--quiet")->description("Print only errors");

  DepsArgs d;
  CLI::App* deps =
      app.add_subcommand("deps", "Print the files a scene reads, one per line (for make/ninja)");
  deps->add_option("scene", d.scene, "Scene file")->required();
  one_per_use(
      deps->add_option("--set", d.sets, "Override a scene parameter: NAME=VALUE (may repeat)"))
      ->type_name("NAME=VALUE");

  ServeArgs sv;
  CLI::App* serve =
      app.add_subcommand("serve", "Live preview of a scene in the browser, re-rendered on save");
  serve->add_option("scene", sv.scene, "Scene file")->required();
  serve->add_option("--port", sv.port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535));
  serve->add_option("--bind", sv.bind, "Address to listen on (default 127.0.0.1)");
  serve->add_flag("--open", sv.open, "Open the page in the default browser");
  serve->add_option("--ocio", sv.ocio, "OpenColorIO config file")->type_name("CONFIG");
  serve->add_option("--display", sv.display, "OCIO display")
      ->needs(serve->add_option("--view", sv.view, "OCIO view"));
  serve->add_option("--threads", sv.threads, "Render threads")->check(CLI::Range(1, 1024));

  FormatArgs fa;
  CLI::App* format =
      app.add_subcommand("format", "Print a scene in canonical layout, comments kept");
  format->add_option("scenes", fa.scenes, "Scene files (one, unless --check or -i)")->required();
  auto* fcheck = format->add_flag(
      "--check", fa.check,
      "Print nothing but the names of files not in canonical layout; exit 1 if any");
  format->add_flag("-i,--in-place", fa.in_place, "Rewrite the files in canonical layout")
      ->excludes(fcheck);

  ExpandArgs ea;
  CLI::App* expand = app.add_subcommand(
      "expand", "Print a scene with includes, params, expressions and repeats written out");
  expand->add_option("scene", ea.scene, "Scene file")->required();
  one_per_use(
      expand->add_option("--set", ea.sets, "Override a scene parameter: NAME=VALUE (may repeat)"))
      ->type_name("NAME=VALUE");
  one_per_use(expand->add_option("-I,--include-dir", ea.include_dirs,
                                 "Search DIR for includes after the including file's folder (may "
                                 "repeat; then $GLINT_PATH)"))
      ->type_name("DIR");
  add_limit_flags(expand, ea.limits);

  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Print the usage of glint or of one command");
  help->add_option("command", help_topic, "A command");

  std::vector<std::string> commands;
  for (const CLI::App* sub : {render, batch, sweep, check, deps, serve, format, expand, help}) {
    commands.push_back(sub->get_name());
  }
  if (!precheck(argc, argv, commands)) return kExitScene;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitScene;
  }

  if (*help) {
    if (help_topic.empty()) {
      // app.help() would print the selected subcommand's (help's own) usage.
      std::fputs(app.get_formatter()->make_help(&app, "glint", CLI::AppFormatMode::Normal).c_str(),
                 stdout);
      return kExitOk;
    }
    if (std::find(commands.begin(), commands.end(), help_topic) == commands.end()) {
      const std::string close = glint::suggest(help_topic, commands);
      std::fprintf(stderr, "glint: error: unknown command \"%s\"%s\n", help_topic.c_str(),
                   close.empty() ? "" : ("; did you mean \"" + close + "\"?").c_str());
      return kExitScene;
    }
    std::fputs(app.get_subcommand(help_topic)->help("glint").c_str(), stdout);
    return kExitOk;
  }

  // OCIO logs warnings about valid configs (e.g. inactive colour spaces) to stderr; glint
  // reports what matters itself.
  glint::color::silence_ocio_logging();
  install_interrupt_handler();
  try {
    if (*render || *batch || *sweep) {
      CLI::App* cmd = *render ? render : *batch ? batch : sweep;
      RenderFlags& f = *render ? r.flags : *batch ? b.flags : s.flags;
      finish_render_flags(cmd, f);
      // oneTBB caps workers at the core count and warns about larger requests; --threads N
      // asks for N, and the image is the same at any N, so allow it quietly.
      const glint::par::global_control workers(
          glint::par::global_control::max_allowed_parallelism,
          size_t(std::max(f.threads, glint::par::info::default_concurrency())));
      return *render ? run_render(r) : *batch ? run_batch(b) : run_sweep(s);
    }
    if (*deps) return run_deps(d);
    if (*format) return run_format(fa);
    if (*expand) return run_expand(ea);
    if (*serve) return run_serve(sv);
    c.verbosity = *cq ? Verbosity::quiet : Verbosity::normal;
    return run_check(c);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "glint: error: out of memory: the scene needs more memory than this machine "
                 "has\nhint: lower the image size, the samples per pixel or the tessellation\n");
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glint: error: %s\n", e.what());
    return kExitRuntime;
  }
}
