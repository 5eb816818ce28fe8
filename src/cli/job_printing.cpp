#include "cli/job_printing.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>

#include "cli/commands.h"

namespace glint::cli {

bool parse_sets(const std::vector<std::string>& sets, std::vector<scene::ParamOverride>& out) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr,
                   "glint: error: --set expects NAME=VALUE, got \"%s\"\n"
                   "hint: for example --set shininess=64\n",
                   s.c_str());
      return false;
    }
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return true;
}

bool job_from_flags(const RenderFlags& f, batch::Job& job) {
  if (!parse_sets(f.sets, job.overrides)) return false;
  job.color = {f.ocio, env_ocio(), f.display, f.view, f.colorspace};
  job.bit_depth = f.bit_depth;
  if (f.png_compression >= 0) job.png_compression = f.png_compression;
  job.debug_layers = f.debug_layers;
  job.debug_light = f.debug_light;
  job.threads = f.threads;
  job.warnings_as_errors = f.werror;
  job.include_dirs = include_path(f.include_dirs);
  job.limits = f.limits;
  return true;
}

std::string first_error(const batch::JobResult& result) {
  for (const Diagnostic& d : result.diagnostics.items()) {
    if (d.severity != Severity::error) continue;
    std::string text = format_diagnostic(d, result.sources);
    text = text.substr(0, text.find('\n'));
    return d.loc.file == FileLoc::kNoFile ? "glint: " + text : text;
  }
  return {};
}

void print_written(const batch::JobResult& result) {
  for (const batch::OutputResult& o : result.outputs) {
    if (o.status == batch::OutputStatus::written) std::printf("wrote %s\n", o.path.c_str());
  }
}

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

std::string env_ocio() {
  const char* env = std::getenv("OCIO");
  return env ? env : "";
}

std::vector<std::string> include_path(const std::vector<std::string>& flags) {
  std::vector<std::string> dirs = flags;
  const char* env = std::getenv("GLINT_PATH");
  for (std::string_view rest = env ? env : ""; !rest.empty();) {
    const size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) dirs.emplace_back(dir);
    rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
  }
  return dirs;
}

namespace {

// With `scene` not empty, a diagnostic about a --set value names the scene it was checked in.
void print_all(const Diagnostics& all, const SourceManager& sources, const std::string& scene) {
  std::string text;
  for (const Diagnostic& item : all.items()) {
    Diagnostic d = item;
    if (d.loc.file == FileLoc::kNoFile) text += "glint: ";
    // The loader names each --set value's little source file "<--set>" (scene/params.cpp).
    if (!scene.empty() && d.loc.file != FileLoc::kNoFile && sources.name(d.loc.file) == "<--set>") {
      d.message += " (scene \"" + scene + "\")";
    }
    text += format_diagnostic(d, sources);
  }
  size_t kept = 0;
  for (const Diagnostic& d : all.items()) kept += d.severity == Severity::error;
  if (all.error_count() > kept) {
    text += std::to_string(all.error_count()) + " errors generated.\n";
  }
  std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace

void print_diagnostics(const batch::JobResult& result, const std::string& scene) {
  print_all(result.diagnostics, result.sources, scene);
}

void print_diagnostics(const Diagnostics& all, const SourceManager& sources) {
  print_all(all, sources, {});
}

int exit_code(batch::JobStatus status) {
  switch (status) {
    case batch::JobStatus::ok:
      return kExitOk;
    case batch::JobStatus::runtime_failure:
      return kExitRuntime;
    case batch::JobStatus::scene_error:
      break;
  }
  return kExitScene;
}

int combined_exit_code(const std::vector<batch::JobStatus>& statuses) {
  int code = kExitOk;
  for (batch::JobStatus s : statuses) {
    const int c = exit_code(s);
    if (c == kExitScene || (c == kExitRuntime && code == kExitOk)) code = c;
  }
  return code;
}

}  // namespace glint::cli
