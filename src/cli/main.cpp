// glint's command line: parses flags with CLI11 and dispatches to the subcommands.
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <new>

#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "glint/color/color_pipeline.h"
#include "glint/core/version.h"

int main(int argc, char** argv) {
  using namespace glint::cli;
  CLI::App app{"glint: a scene-description batch renderer for shading studies"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("glint ") + glint::kVersion);

  RenderArgs r;
  CLI::App* render = app.add_subcommand("render", "Render a scene to PNG, EXR, TIFF or JPEG");
  render->add_option("scene", r.scene, "Scene file (.glint)")->required();
  render
      ->add_option("-o,--output", r.outputs,
                   "Output image; may repeat (one render, several files). A directory gets "
                   "SCENE.png. Default: the scene's output block, else SCENE.png")
      ->type_name("OUT");
  render->add_option("--set", r.sets, "Override a scene parameter: NAME=VALUE (may repeat)")
      ->type_name("NAME=VALUE");
  render->add_option("--threads", r.threads, "Render threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  render->add_option("--ocio", r.ocio, "OpenColorIO config file (default: $OCIO, else built-in)")
      ->type_name("CONFIG");
  auto* display = render->add_option("--display", r.display, "OCIO display for PNG/TIFF/JPEG");
  auto* view = render->add_option("--view", r.view, "OCIO view of the display");
  auto* cs = render->add_option("--colorspace", r.colorspace,
                                "OCIO colour space to write instead of a display/view");
  display->needs(view);
  view->needs(display);
  cs->excludes(display)->excludes(view);
  render->add_option("--bit-depth", r.bit_depth, "8 or 16 (PNG, TIFF); 16 or 32 (EXR)")
      ->check(CLI::IsMember({8, 16, 32}));
  render->add_flag("--debug-layers", r.debug_layers,
                   "EXR: add ambient, diffuse, specular and emission layers");
  render
      ->add_option("--debug-light", r.debug_light,
                   "EXR: also n.l, spot factor and attenuation of this light (implies "
                   "--debug-layers)")
      ->type_name("NAME");
  render->add_flag("--werror", r.werror, "Treat warnings as errors (exit 2)");
  auto* rq = render->add_flag("-q,--quiet")->description("Print only errors");
  auto* rv = render->add_flag("-v,--verbose")->description("Print timings and statistics");
  rq->excludes(rv);

  CheckArgs c;
  CLI::App* check = app.add_subcommand("check", "Parse and validate scenes without rendering");
  check->add_option("scenes", c.scenes, "Scene files")->required();
  check->add_option("--set", c.sets, "Override a scene parameter: NAME=VALUE (may repeat)")
      ->type_name("NAME=VALUE");
  check
      ->add_option("--ocio", c.ocio,
                   "OpenColorIO config to check output names against (default: $OCIO, else "
                   "built-in)")
      ->type_name("CONFIG");
  check->add_flag("--werror", c.werror, "Treat warnings as errors (exit 2)");
  auto* cq = check->add_flag("-q,--quiet")->description("Print only errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitScene;
  }

  // OCIO logs warnings about valid configs (e.g. inactive colour spaces) to stderr; glint
  // reports what matters itself.
  glint::color::silence_ocio_logging();
  try {
    if (*render) {
      r.verbosity = *rq ? Verbosity::quiet : *rv ? Verbosity::verbose : Verbosity::normal;
      if (!r.debug_light.empty()) r.debug_layers = true;
      // oneTBB caps workers at the core count and warns about larger requests; --threads N
      // asks for N, and the image is the same at any N, so allow it quietly.
      const tbb::global_control workers(
          tbb::global_control::max_allowed_parallelism,
          size_t(std::max(r.threads, tbb::info::default_concurrency())));
      return run_render(r);
    }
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
