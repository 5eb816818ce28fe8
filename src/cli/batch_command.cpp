// `glint batch`: plan (folders, include rule, shard), run the jobs -j at a time, show
// progress, summarise, write the report.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/batch/batch_plan.h"
#include "glint/batch/batch_run.h"
#include "glint/core/parallel.h"
#include "glint/io/image_writer.h"

namespace glint::cli {

namespace {

// Width of the progress bar's filled part, in characters.
constexpr int kBarWidth = 24;

const char* status_word(const batch::JobResult& r) {
  if (r.status != batch::JobStatus::ok) return "failed";
  return r.up_to_date ? "up to date" : "rendered";
}

// Progress on stderr: a bar redrawn in place on a terminal, `[i/N] scene: status` lines
// otherwise. Called from run_jobs' serialised callbacks.
class Progress {
 public:
  Progress(size_t total, bool enabled)
      : m_total(total),
        m_enabled(enabled),
        m_tty(enabled && ::isatty(2)),
        m_start(std::chrono::steady_clock::now()) {}

  void started(const std::string& scene) {
    m_current = scene;
    draw();
  }

  // Before anything else is printed: the bar's line is cleared first.
  void clear() const {
    if (m_tty) std::fputs("\r\033[K", stderr);
  }

  void finished(const std::string& scene, const char* status) {
    ++m_done;
    if (m_enabled && !m_tty) {
      std::fprintf(stderr, "[%zu/%zu] %s: %s\n", m_done, m_total, scene.c_str(), status);
    }
    draw();
  }

  void end() const {
    if (m_tty) clear();
  }

 private:
  void draw() const {
    if (!m_tty) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const int filled = m_total ? int(kBarWidth * m_done / m_total) : kBarWidth;
    std::string bar(size_t(filled), '#');
    bar.resize(kBarWidth, '.');
    std::string eta = "--:--";
    if (m_done > 0) {
      const int s = int(elapsed / double(m_done) * double(m_total - m_done) + 0.5);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%d:%02d", s / 60, s % 60);
      eta = buf;
    }
    std::fprintf(stderr, "\r\033[K[%s] %zu/%zu  ETA %s  %s", bar.c_str(), m_done, m_total,
                 eta.c_str(), m_current.c_str());
    std::fflush(stderr);
  }

  size_t m_total, m_done = 0;
  bool m_enabled, m_tty;
  std::chrono::steady_clock::time_point m_start;
  std::string m_current;
};

// --shard, else the Slurm array task, else everything. False (printed why) when malformed.
bool choose_shard(const std::string& flag, batch::Shard& shard) {
  std::string error;
  if (!flag.empty()) {
    if (const auto s = batch::parse_shard(flag, error)) {
      shard = *s;
      return true;
    }
  } else {
    const auto s = batch::shard_from_slurm(
        std::getenv("SLURM_ARRAY_TASK_ID"), std::getenv("SLURM_ARRAY_TASK_COUNT"),
        std::getenv("SLURM_ARRAY_TASK_MIN"), std::getenv("SLURM_ARRAY_TASK_STEP"), error);
    if (s) shard = *s;
    if (error.empty()) return true;
  }
  std::fprintf(stderr, "glint: error: %s\n", error.c_str());
  return false;
}

}  // namespace

int run_batch(const BatchArgs& args) {
  batch::Job base;
  if (!job_from_flags(args.flags, base)) return kExitScene;
  batch::Shard shard;
  if (!choose_shard(args.shard, shard)) return kExitScene;

  Diagnostics planning;
  const batch::BatchPlan plan = batch::plan_batch(args.paths, args.out_dir, planning);
  if (planning.has_errors()) {
    std::fputs(format_diagnostics(planning, SourceManager()).c_str(), stderr);
    return kExitScene;
  }

  const int total_threads =
      args.flags.threads ? args.flags.threads : par::info::default_concurrency();
  base.threads = batch::threads_per_job(total_threads, args.jobs);
  base.skip_up_to_date = !args.force;
  base.create_directories = true;
  std::vector<batch::Job> jobs;
  for (size_t i = 0; i < plan.scenes.size(); ++i) {
    if (!batch::in_shard(i, shard)) continue;
    batch::Job job = base;
    job.scene_path = plan.scenes[i].scene_path;
    job.outputs = {plan.scenes[i].output_dir};
    jobs.push_back(std::move(job));
  }

  const bool quiet = args.flags.verbosity == Verbosity::quiet;
  Progress progress(jobs.size(), !quiet);
  std::vector<batch::ReportEntry> report(jobs.size());
  size_t rendered = 0, up_to_date = 0;
  std::vector<std::pair<std::string, std::string>> failures;  // scene, first error
  batch::run_jobs(
      jobs, args.jobs, [&](size_t i) { progress.started(jobs[i].scene_path); },
      [&](size_t i, batch::JobResult& r, double seconds) {
        progress.clear();
        print_diagnostics(r);
        if (!quiet) print_written(r);
        if (args.flags.verbosity == Verbosity::verbose && r.rendered) {
          print_verbose(jobs[i].scene_path, r);
        }
        std::fflush(stdout);
        const char* status = status_word(r);
        progress.finished(jobs[i].scene_path, status);
        batch::ReportEntry& e = report[i];
        e.scene = jobs[i].scene_path;
        e.status = status;
        for (const batch::OutputResult& o : r.outputs) e.outputs.push_back(o.path);
        e.parameters = r.params;
        e.seconds = seconds;
        e.triangles = r.scene.triangles;
        if (r.status != batch::JobStatus::ok) {
          e.error = first_error(r);
          failures.emplace_back(jobs[i].scene_path, e.error);
        } else {
          (r.up_to_date ? up_to_date : rendered) += 1;
        }
      });
  progress.end();

  if (!quiet || !failures.empty()) {
    std::string shard_text;
    if (shard.count > 1) {
      shard_text = ", shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                   " of " + std::to_string(plan.scenes.size()) + " scenes";
    }
    std::printf("batch: %zu rendered, %zu up to date, %zu failed%s\n", rendered, up_to_date,
                failures.size(), shard_text.c_str());
    for (const auto& [scene, error] : failures) {
      std::printf("failed: %s: %s\n", scene.c_str(), error.c_str());
    }
  }
  std::fflush(stdout);
  if (!args.report.empty()) {
    Diagnostics d;
    if (!io::write_file_atomic(args.report, batch::report_json(report), d)) {
      std::fputs(format_diagnostics(d, SourceManager()).c_str(), stderr);
      return kExitRuntime;
    }
  }
  return failures.empty() ? kExitOk : kExitRuntime;
}

}  // namespace glint::cli
