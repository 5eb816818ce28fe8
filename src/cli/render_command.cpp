#include <sys/resource.h>

#include <cstdio>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/job.h"

namespace glint::cli {

namespace {

void print_verbose(const std::string& scene_path, const batch::JobResult& r) {
  const batch::SceneSummary& s = r.scene;
  std::printf("scene %s: %dx%d, %d spp, %zu objects, %zu triangles, %zu lights\n",
              scene_path.c_str(), s.width, s.height, s.samples, s.objects, s.triangles, s.lights);
  std::printf("time: load %.1f ms, colour setup %.1f ms, render %.1f ms, write %.1f ms\n",
              r.timings.load, r.timings.colour_setup, r.timings.render, r.timings.write);
  const render::RenderStats& st = r.stats;
  std::printf("work: %zu triangles rasterized, %zu samples covered, %zu shaded\n",
              st.triangles_rasterized, st.covered_samples, st.shaded);
  std::printf(
      "render stages: vertex %.1f ms, setup+binning %.1f ms, lighting %.1f ms, "
      "tiles %.1f ms\n",
      st.vertex_ms, st.setup_ms, st.lighting_ms, st.tiles_ms);
  const auto mib = [](size_t b) { return double(b) / (1024.0 * 1024.0); };
  std::printf(
      "frame buffers: geometry %.1f MiB, setup %.1f MiB, visibility %.1f MiB, "
      "shading %.1f MiB, image %.1f MiB\n",
      mib(st.geometry_bytes), mib(st.setup_bytes), mib(st.visibility_bytes), mib(st.shading_bytes),
      mib(st.image_bytes));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak memory: %.1f MiB (whole process, image writing included)\n",
              double(usage.ru_maxrss) / 1024.0);
}

}  // namespace

int run_render(const RenderArgs& args) {
  batch::Job job;
  if (!parse_sets(args.sets, job.overrides)) return kExitScene;
  job.scene_path = args.scene;
  job.outputs = args.outputs;
  job.color = {args.ocio, env_ocio(), args.display, args.view, args.colorspace};
  job.bit_depth = args.bit_depth;
  job.debug_layers = args.debug_layers;
  job.debug_light = args.debug_light;
  job.threads = args.threads;
  job.warnings_as_errors = args.werror;

  const batch::JobResult result = batch::run_job(job);
  print_diagnostics(result);
  if (args.verbosity != Verbosity::quiet) {
    for (const batch::OutputResult& o : result.outputs) {
      if (o.status == batch::OutputStatus::written) std::printf("wrote %s\n", o.path.c_str());
    }
  }
  if (args.verbosity == Verbosity::verbose && result.rendered) print_verbose(args.scene, result);
  return exit_code(result.status);
}

}  // namespace glint::cli
