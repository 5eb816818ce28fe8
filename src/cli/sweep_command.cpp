// `glint sweep SCENE [--param NAME=VALUES ...] [--zip] [-o PATTERN] [--sheet FILE]
// [--manifest FILE]...` (what the flags leave out from the scene's sweep block): argv ->
// batch::SweepJob -> run_sweep -> printed diagnostics, "wrote" lines and (--verbose) which frames
// were re-shaded and why the others were not.
#include <malloc.h>

#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/sweep_run.h"

namespace glint::cli {

namespace {

// A sweep frees and allocates the same frame-sized blocks frame after frame (each frame's
// scene, lighting arrays, packed pixels). glibc would hand blocks above its mmap threshold
// back to the kernel and trim freed heap tops, so every frame paid fresh page faults and
// zeroing (a fifth of a re-shaded 1080p frame's CPU time). These keep freed memory for reuse:
// blocks up to glibc's largest mmap threshold come from the heap, and heaps are trimmed only
// past 1 GiB free.
constexpr int kSweepMmapThreshold = 32 << 20;
constexpr int kSweepTrimThreshold = 1 << 30;

void print_sweep_diagnostics(const batch::SweepResult& result) {
  std::string text;
  for (const Diagnostic& d : result.diagnostics.items()) {
    if (d.loc.file == FileLoc::kNoFile) text += "glint: ";
    text += format_diagnostic(d, result.sources);
  }
  size_t kept = 0;
  for (const Diagnostic& d : result.diagnostics.items()) kept += d.severity == Severity::error;
  if (result.diagnostics.error_count() > kept) {
    text += std::to_string(result.diagnostics.error_count()) + " errors generated.\n";
  }
  std::fwrite(text.data(), 1, text.size(), stderr);
}

// "frame 3" or "frames 1-3, 5, 9-63"
std::string index_ranges(const std::vector<size_t>& indices) {
  std::string out;
  const bool one = indices.size() == 1;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += j == i ? std::to_string(indices[i])
                  : std::to_string(indices[i]) + "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return (one ? "frame " : "frames ") + out;
}

void print_verbose(const batch::SweepJob& job, const batch::SweepResult& r) {
  const batch::SceneSummary& s = r.scene;
  std::printf("scene %s: %dx%d, %d spp, %zu objects, %zu triangles, %zu lights\n",
              job.scene_path.c_str(), s.width, s.height, s.samples, s.objects, s.triangles,
              s.lights);
  std::string shape;
  for (const batch::SweepParam& p : r.params) {
    if (!shape.empty()) shape += r.mode == batch::SweepMode::zip ? " with " : " x ";
    shape += p.name + " (" + std::to_string(p.values.size()) + ")";
  }
  std::printf("sweep: %zu frames, %s of %s\n", r.frames.size(),
              r.mode == batch::SweepMode::zip ? "zip" : "grid", shape.c_str());
  std::vector<size_t> reshaded, up_to_date, failed;
  for (size_t i = 0; i < r.frame_results.size(); ++i) {
    const batch::SweepFrameResult& f = r.frame_results[i];
    switch (f.path) {
      case batch::FramePath::reshaded:
        reshaded.push_back(i);
        break;
      case batch::FramePath::rendered:
        std::printf("frame %zu: rendered fully: %s\n", i, f.why_rendered.c_str());
        break;
      case batch::FramePath::up_to_date:
        up_to_date.push_back(i);
        break;
      case batch::FramePath::failed:
        failed.push_back(i);
        break;
    }
  }
  if (!reshaded.empty()) {
    std::printf("%s: re-shaded from frame 0's visibility (only shading parameters differ)\n",
                index_ranges(reshaded).c_str());
  }
  if (!up_to_date.empty()) {
    std::printf("%s: up to date, not rendered (--force renders them)\n",
                index_ranges(up_to_date).c_str());
  }
  if (!failed.empty()) std::printf("%s: failed\n", index_ranges(failed).c_str());
  const batch::SweepTimings& t = r.timings;
  std::printf(
      "time: parse %.1f ms, build %.1f ms, render %.1f ms, re-shade %.1f ms, colour %.1f ms, "
      "write %.1f ms, sheet %.1f ms, total %.1f ms (all but parse, sheet and total summed over "
      "frames)\n",
      t.parse, t.build, t.render, t.reshade, t.colour, t.write, t.sheet, t.total);
}

}  // namespace

int run_sweep(const SweepArgs& args) {
  mallopt(M_MMAP_THRESHOLD, kSweepMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kSweepTrimThreshold);
  const RenderFlags& f = args.flags;
  if (f.debug_layers || !f.debug_light.empty()) {
    std::fprintf(stderr,
                 "glint: error: glint sweep does not write debug layers\n"
                 "hint: render the frame you need with glint render --set NAME=VALUE "
                 "--debug-layers\n");
    return kExitScene;
  }
  batch::SweepJob job;
  job.scene_path = args.scene;
  job.param_flags = args.params;
  job.mode = args.zip ? batch::SweepMode::zip : batch::SweepMode::grid;
  if (!parse_sets(f.sets, job.overrides)) return kExitScene;
  job.include_dirs = include_path(f.include_dirs);
  job.limits = f.limits;
  job.pattern = args.pattern;
  job.sheet = args.sheet;
  job.manifests = args.manifests;
  job.color = {f.ocio, env_ocio(), f.display, f.view, f.colorspace};
  job.bit_depth = f.bit_depth;
  if (f.png_compression >= 0) job.png_compression = f.png_compression;
  job.threads = f.threads;
  job.jobs = args.jobs;
  job.reshade = !args.no_reshade;
  job.force = args.force;
  job.warnings_as_errors = f.werror;

  const batch::SweepResult result = batch::run_sweep(job);
  print_sweep_diagnostics(result);
  if (f.verbosity != Verbosity::quiet) {
    for (const batch::SweepFrameResult& r : result.frame_results) {
      if (r.status == batch::OutputStatus::written) std::printf("wrote %s\n", r.file.c_str());
    }
    for (const batch::OutputResult& o : result.extras) {
      if (o.status == batch::OutputStatus::written) std::printf("wrote %s\n", o.path.c_str());
    }
  }
  if (f.verbosity == Verbosity::verbose && !result.frame_results.empty()) {
    print_verbose(job, result);
  }
  return exit_code(result.status);
}

}  // namespace glint::cli
