// Runs a batch's jobs concurrently and describes the outcome as a JSON report. Prints
// nothing: the caller's callbacks see each job start and finish.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "glint/batch/job.h"
#include "glint/io/image_writer.h"

namespace glint::batch {

// Most jobs at once (-j): each holds one slot of io's temporary-file table while it writes.
inline constexpr int kMaxConcurrentJobs = io::kMaxTempFiles;

// Called on the job's own thread, one call at a time across all jobs (run_jobs serialises
// them), so the callbacks need no locking of their own.
using JobStarted = std::function<void(size_t index)>;
using JobFinished = std::function<void(size_t index, JobResult& result, double seconds)>;

// Runs every job of `jobs`, at most `concurrency` at once (1 to kMaxConcurrentJobs), each
// on a thread of its own; returns when all have finished. Jobs start in index order. The
// images are those of the jobs run one by one: each job renders with its own threads.
void run_jobs(const std::vector<Job>& jobs, int concurrency, const JobStarted& started,
              const JobFinished& finished);

// One job in the report.
struct ReportEntry {
  std::string scene;
  std::string status;  // "rendered", "up to date", "failed"
  std::vector<std::string> outputs;
  std::map<std::string, std::string> parameters;
  double seconds = 0;
  size_t triangles = 0;
  std::string error;  // the first error, as printed; empty unless failed
};

// {"glint_version": ..., "jobs": [{"scene", "status", "outputs", "parameters", "seconds",
//  "triangles", "error"?}...], "rendered": n, "up_to_date": n, "failed": n}
std::string report_json(const std::vector<ReportEntry>& entries);

}  // namespace glint::batch
