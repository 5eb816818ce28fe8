// A job: one scene rendered (or checked) to its outputs, as a value in and a value out.
// run_job loads, plans, colour-manages, renders and writes; it never throws and never prints:
// every failure is a diagnostic in the result, and every output is attempted and reported.
// Every write also removes the temporary files a killed glint left in the output's folder.
// The home of batch, sweep and shard work. Does not parse argv or pick exit codes (src/cli/).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "glint/batch/output_plan.h"
#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/io/image_writer.h"
#include "glint/render/render.h"
#include "glint/scene/build.h"

namespace glint::batch {

enum class JobMode {
  render,  // load, plan, render, write
  check,   // load and check the output block's colour names against the config
  deps,    // load only: JobResult::inputs, the files the scene reads
};

struct Job {
  JobMode mode = JobMode::render;
  std::string scene_path;                       // the scene file; with scene_text, its display name
  std::optional<std::string> scene_text;        // parsed instead of reading scene_path
  std::vector<scene::ParamOverride> overrides;  // --set NAME=VALUE
  std::vector<std::string> outputs;  // -o as given; empty: the output block, else SCENE.png
  ColorSettings color;
  int bit_depth = 0;  // --bit-depth; 0: the output block's, else the format's default
  int png_compression = io::kDefaultPngCompression;  // zlib level of PNG outputs
  bool debug_layers = false;
  std::string debug_light;  // a light's name: its n.l, spot and attenuation layers too
  // Tile-pass threads (0: all). The process-wide limit is still set by main; this goes to
  // RenderOptions until the thread arena becomes an explicit input of render.
  int threads = 0;
  bool warnings_as_errors = false;  // --werror
  // Folders searched for includes after the including file's (-I, then $GLINT_PATH).
  std::vector<std::string> include_dirs;
  // The loader's budgets and --allow-outside (its overrides and include_dirs come from the
  // fields above).
  scene::LoadOptions limits;
  // Batch: skip the render when every output exists and records this job's input hash
  // (glint:input_hash); false (--force, glint render) renders anyway.
  bool skip_up_to_date = false;
  // Batch, `glint render --mkdir`: create the outputs' missing directories instead of failing
  // them.
  bool create_directories = false;
  // The hint of the error for a missing output directory (the CLI names its flag); empty: none.
  std::string missing_directory_hint;
};

enum class JobStatus {
  ok,
  scene_error,      // the scene or the request is wrong (exit 2)
  runtime_failure,  // the machine failed it: I/O, memory, OCIO config (exit 1)
};

enum class OutputStatus { written, up_to_date, failed, not_attempted };

struct OutputResult {
  std::string path;
  OutputStatus status = OutputStatus::not_attempted;
};

// What --verbose prints about the scene.
struct SceneSummary {
  int width = 0, height = 0, samples = 0;
  size_t objects = 0, triangles = 0, lights = 0;
};

struct JobTimings {  // milliseconds
  double load = 0, colour_setup = 0, render = 0, write = 0;
};

struct JobResult {
  JobStatus status = JobStatus::ok;
  Diagnostics diagnostics;
  SourceManager sources;              // the text the diagnostics' locations point into
  std::vector<OutputResult> outputs;  // every planned output, in -o order
  bool rendered = false;
  bool up_to_date = false;          // skipped: every output already had this input hash
  std::string input_hash;           // see input_hash.h; empty when the job failed before it
  std::vector<std::string> inputs;  // files the scene read (see scene_inputs)
  std::map<std::string, std::string> params;  // the resolved parameters
  SceneSummary scene;
  render::RenderStats stats;
  JobTimings timings;
};

JobResult run_job(const Job& job);

// The scene's size and work counts, for results and reports.
SceneSummary summarize(const Scene& s);
// The resolved parameters as "a=1, b=[1 0 0]", for image metadata.
std::string params_text(const Scene& s);

// Alpha (format/SPEC.md §3, `background none`): the renderer's colour is premultiplied by A.
// unpremultiplied: R, G, B divided by A (0 where A is 0), the straight colour PNG and TIFF
// store and OCIO transforms; premultiply: the inverse. Images without an A channel pass
// unchanged; only R, G, B (channels 0-2) change.
FloatImage unpremultiplied(const FloatImage& img);
void premultiply(FloatImage& img);

// `diags` with every warning turned into an error (message suffixed " [--werror]"), for
// warnings_as_errors; other items unchanged and in order.
Diagnostics warnings_as_errors(const Diagnostics& diags);

}  // namespace glint::batch
