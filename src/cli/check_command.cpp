#include <cstdio>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/job.h"

namespace glint::cli {

int run_check(const CheckArgs& args) {
  batch::Job job;
  job.mode = batch::JobMode::check;
  if (!parse_sets(args.sets, job.overrides)) return kExitScene;
  job.color.ocio_config = args.ocio;
  job.color.env_ocio = env_ocio();
  job.warnings_as_errors = args.werror;
  job.include_dirs = include_path(args.include_dirs);
  job.limits = args.limits;
  std::vector<batch::JobStatus> statuses;
  for (const std::string& path : args.scenes) {
    job.scene_path = path;
    const batch::JobResult result = batch::run_job(job);
    print_diagnostics(result, args.scenes.size() > 1 ? path : std::string());
    if (result.status == batch::JobStatus::ok && args.verbosity != Verbosity::quiet) {
      std::printf("%s: ok\n", path.c_str());
    }
    statuses.push_back(result.status);
  }
  return combined_exit_code(statuses);
}

}  // namespace glint::cli
