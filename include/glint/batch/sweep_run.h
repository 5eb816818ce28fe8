// Runs a parameter sweep of one scene as a value in and a value out, like run_job: the scene
// is read and parsed once, each frame is built from that document with its overrides, the
// first frame's visibility is kept, and every frame whose scene differs from it only in
// shading (render::can_reshade) is re-shaded from it instead of rasterized again; the others
// are rendered fully. Frames run `jobs` at a time; the images do not depend on it, nor on the
// path each frame took (reshade() equals render() bit for bit). Then the contact sheet and
// the manifests. Never throws and never prints; every failure is a diagnostic, one frame's
// failure does not stop the others.
//
// Files: every frame, the sheet and the manifests are written atomically (temporary file,
// then rename); missing folders of the frames are created. A frame whose file already
// records this frame's input hash (glint:input_hash, see input_hash.h) is up to date and not
// rendered again unless `force`: an interrupted sweep resumes where it stopped. Its pixels
// for the contact sheet are read back from the file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/batch/job.h"
#include "glint/batch/output_plan.h"
#include "glint/batch/sweep.h"
#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/io/image_writer.h"
#include "glint/scene/build.h"

namespace glint::batch {

// What the command line leaves out comes from the scene's `sweep { }` block, when it has one
// (format/SPEC.md §17, Overrides): `param_flags` replace the block's `param` entries and its
// `zip` (then `mode` alone decides); `mode` zip without param_flags turns the block's zip on;
// `pattern`, `sheet` and `manifests` each replace the block's `file`, `sheet` and every
// `manifest`. The block's paths are relative to the scene file's folder (or under
// `output_dir`); the command line's to the current folder.
struct SweepJob {
  std::string scene_path;
  std::optional<std::string> scene_text;  // parsed instead of reading scene_path (stdin)
  std::vector<std::string> param_flags;   // NAME=VALUES of each --param, in order
  SweepMode mode = SweepMode::grid;
  std::vector<scene::ParamOverride> overrides;  // --set, for every frame; not a swept name
  std::vector<std::string> include_dirs;        // -I, then $GLINT_PATH
  scene::LoadOptions limits;  // budgets and --allow-outside (not its overrides, include_dirs)
  std::string pattern;        // -o; empty: default_sweep_pattern
  std::string sheet;          // --sheet FILE; empty: none
  std::vector<std::string> manifests;  // --manifest FILE, each .csv or .json
  // Not empty (`glint batch`'s OUTDIR/REL/, `glint render -o DIR/`): the block's files go under
  // this folder at their paths relative to the scene file's folder, and the default pattern's
  // frames get the name the scene's image would get there.
  std::string output_dir;
  ColorSettings color;
  int bit_depth = 0;  // --bit-depth; 0: the output block's, else the format's default
  int png_compression = io::kFastPngCompression;  // zlib level of PNG frames (not the sheet)
  int threads = 0;                                // tile threads of each frame (0: all)
  int jobs = 1;         // frames rendered at once, 1 to kMaxConcurrentJobs
  bool reshade = true;  // false: render every frame fully (for comparisons and tests)
  bool force = false;   // render frames that are up to date too
  bool warnings_as_errors = false;
};

enum class FramePath {
  reshaded,    // shaded from the base frame's visibility
  rendered,    // rasterized and shaded
  up_to_date,  // skipped: the file already holds this frame
  failed,      // its scene did not build, or the render failed
};

struct SweepFrameResult {
  std::string file;
  FramePath path = FramePath::failed;
  OutputStatus status = OutputStatus::not_attempted;
  // rendered: why it could not be re-shaded ("the camera changed"), or "the base frame" for
  // the frame whose visibility the others reuse, or "re-shading is off".
  std::string why_rendered;
  std::string input_hash;
};

struct SweepTimings {  // milliseconds
  double parse = 0;    // reading and parsing the scene, once
  double build = 0;    // building every frame's scene, summed
  double render = 0;   // full renders, summed
  double reshade = 0;  // re-shading, summed
  double colour = 0;   // colour transforms of the frames, summed
  double write = 0;    // encoding and writing the frames' files, summed
  double sheet = 0;    // the contact sheet, made and written
  double total = 0;    // wall time of run_sweep
};

struct SweepResult {
  JobStatus status = JobStatus::ok;
  Diagnostics diagnostics;  // frame diagnostics in frame order
  SourceManager sources;    // the scene, includes, --param and pattern texts
  std::vector<SweepParam> params;
  SweepMode mode = SweepMode::grid;  // of the frames run (the block's zip or the flags')
  std::vector<SweepFrame> frames;
  std::vector<SweepFrameResult> frame_results;  // per frame; empty when planning failed
  std::vector<OutputResult> extras;             // the sheet, then the manifests
  SceneSummary scene;                           // of the first frame
  SweepTimings timings;
};

SweepResult run_sweep(const SweepJob& job);

}  // namespace glint::batch
