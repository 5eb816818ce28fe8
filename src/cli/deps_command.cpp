#include <cstdio>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/job.h"

namespace glint::cli {

int run_deps(const DepsArgs& args) {
  batch::Job job;
  job.mode = batch::JobMode::deps;
  if (!parse_sets(args.sets, job.overrides)) return kExitScene;
  job.scene_path = args.scene;
  const batch::JobResult result = batch::run_job(job);
  print_diagnostics(result);
  if (result.status != batch::JobStatus::ok) return exit_code(result.status);
  for (const std::string& f : result.inputs) std::printf("%s\n", f.c_str());
  return kExitOk;
}

}  // namespace glint::cli
