#include "glint/batch/batch_run.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "glint/batch/json_text.h"
#include "glint/core/version.h"

namespace glint::batch {

void run_jobs(const std::vector<Job>& jobs, int concurrency, const JobStarted& started,
              const JobFinished& finished) {
  std::atomic<size_t> next{0};
  std::mutex callbacks;
  const auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      {
        const std::lock_guard<std::mutex> lock(callbacks);
        if (started) started(i);
      }
      const auto t0 = std::chrono::steady_clock::now();
      JobResult result = run_job(jobs[i]);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::lock_guard<std::mutex> lock(callbacks);
      if (finished) finished(i, result, s);
    }
  };
  const size_t n = std::min(jobs.size(), size_t(std::clamp(concurrency, 1, kMaxConcurrentJobs)));
  if (n <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> threads;
  for (size_t t = 0; t < n; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
}

std::string report_json(const std::vector<ReportEntry>& entries) {
  nlohmann::ordered_json jobs = nlohmann::ordered_json::array();
  size_t rendered = 0, up_to_date = 0, failed = 0;
  for (const ReportEntry& e : entries) {
    nlohmann::ordered_json j;
    j["scene"] = e.scene;
    j["status"] = e.status;
    j["outputs"] = e.outputs;
    j["parameters"] = nlohmann::ordered_json::object();
    for (const auto& [name, value] : e.parameters) j["parameters"][name] = value;
    j["seconds"] = e.seconds;
    j["triangles"] = e.triangles;
    if (!e.error.empty()) j["error"] = e.error;
    jobs.push_back(std::move(j));
    rendered += e.status == "rendered";
    up_to_date += e.status == "up to date";
    failed += e.status == "failed";
  }
  nlohmann::ordered_json doc;
  doc["glint_version"] = kVersion;
  doc["jobs"] = std::move(jobs);
  doc["rendered"] = rendered;
  doc["up_to_date"] = up_to_date;
  doc["failed"] = failed;
  return json_text(doc, 2) + "\n";
}

}  // namespace glint::batch
