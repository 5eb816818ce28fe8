#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/job.h"

namespace glint::cli {

int run_render(const RenderArgs& args) {
  batch::Job job;
  if (!job_from_flags(args.flags, job)) return kExitScene;
  job.outputs = args.outputs;
  if (args.scenes.size() > 1) {
    for (const std::string& o : args.outputs) {
      std::error_code ec;
      if ((o.empty() || o.back() != '/') && !std::filesystem::is_directory(o, ec)) {
        std::fprintf(stderr,
                     "glint: error: -o %s names one file, and %zu scenes are rendered\n"
                     "hint: give a directory (ending in '/') or render one scene at a time\n",
                     o.c_str(), args.scenes.size());
        return kExitScene;
      }
    }
  }

  std::vector<batch::JobStatus> statuses;
  for (const std::string& scene : args.scenes) {
    job.scene_path = scene;
    const batch::JobResult result = batch::run_job(job);
    print_diagnostics(result);
    if (args.flags.verbosity != Verbosity::quiet) print_written(result);
    if (args.flags.verbosity == Verbosity::verbose && result.rendered) {
      print_verbose(scene, result);
    }
    std::fflush(stdout);
    statuses.push_back(result.status);
  }
  return combined_exit_code(statuses);
}

}  // namespace glint::cli
