#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/job.h"

namespace glint::cli {

namespace {

// The scene text of `glint render -`, at most `max_bytes` of it; nullopt (printed why) when
// stdin holds more or cannot be read.
std::optional<std::string> read_stdin(size_t max_bytes) {
  std::string text;
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) {
    text.append(buf, n);
    if (text.size() > max_bytes) {
      std::fprintf(stderr,
                   "glint: error: the scene on standard input is larger than %zu bytes\n"
                   "hint: raise the limit with --max-source-bytes\n",
                   max_bytes);
      return std::nullopt;
    }
  }
  if (std::ferror(stdin)) {
    std::fprintf(stderr, "glint: error: cannot read the scene from standard input\n");
    return std::nullopt;
  }
  return text;
}

}  // namespace

int run_render(const RenderArgs& args) {
  batch::Job job;
  if (!job_from_flags(args.flags, job)) return kExitScene;
  job.outputs = args.outputs;
  job.create_directories = args.mkdir;
  job.missing_directory_hint = "create it, or pass --mkdir to create missing output folders";
  size_t from_stdin = 0;
  for (const std::string& scene : args.scenes) from_stdin += scene == "-";
  if (from_stdin > 1) {
    std::fprintf(stderr, "glint: error: the scene \"-\" (standard input) is given %zu times\n",
                 from_stdin);
    return kExitScene;
  }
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
    job.scene_text.reset();
    if (scene == "-") {
      // Includes resolve against the current directory: the name has no directory part.
      job.scene_path = batch::kStdinSceneName;
      job.scene_text = read_stdin(args.flags.limits.max_source_bytes);
      if (!job.scene_text) {
        statuses.push_back(batch::JobStatus::scene_error);
        continue;
      }
    }
    const batch::JobResult result = batch::run_job(job);
    print_diagnostics(result, args.scenes.size() > 1 ? job.scene_path : std::string());
    if (args.flags.verbosity != Verbosity::quiet) print_written(result);
    if (args.flags.verbosity == Verbosity::verbose && result.rendered) {
      print_verbose(job.scene_path, result);
    }
    std::fflush(stdout);
    statuses.push_back(result.status);
  }
  return combined_exit_code(statuses);
}

}  // namespace glint::cli
