// The preview's state: renders through batch::run_job into a private temp folder, keeps the
// last good PNG, and polls the scene's files.
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "glint/color/color_pipeline.h"
#include "glint/core/diagnostic.h"
#include "glint/io/image_reader.h"
#include "glint/serve/server.h"

namespace glint::serve {

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// The diagnostics of a job exactly as the CLI prints them (job_printing.cpp).
std::string printed_diagnostics(const batch::JobResult& result) {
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
  return text;
}

using MTimes = std::map<std::string, fs::file_time_type>;

MTimes mtimes_of(const std::vector<std::string>& files) {
  MTimes m;
  for (const std::string& f : files) {
    std::error_code ec;
    m[f] = fs::last_write_time(f, ec);  // a missing file reads as the minimum time
  }
  return m;
}

}  // namespace

struct Preview::Impl {
  PreviewOptions options;
  std::string temp_dir;

  std::mutex render_mutex;  // one render at a time
  mutable std::mutex state_mutex;
  mutable std::condition_variable frame_changed;
  Frame frame;
  std::vector<scene::ParamOverride> overrides;
  std::string display, view;
  MTimes watched;
  // The debug layers of the frame `layers_serial` for the light `layers_light`.
  uint64_t layers_serial = 0;
  std::string layers_light;
  FloatImage layers;

  batch::Job job_for(const std::vector<scene::ParamOverride>& sets) const {
    batch::Job job;
    job.scene_path = options.scene_path;
    job.overrides = sets;
    job.color = options.color;
    if (!display.empty()) {
      job.color.display = display;
      job.color.view = view;
      job.color.colorspace.clear();
    }
    job.threads = options.threads;
    job.outputs = {temp_dir + "/frame.png"};
    return job;
  }

  void render_locked() {
    std::vector<scene::ParamOverride> sets;
    batch::Job job;
    {
      std::lock_guard lock(state_mutex);
      job = job_for(overrides);
      // Taken before the load: a save during the render is seen by the next poll.
      std::vector<std::string> files = frame.inputs;
      if (files.empty()) files.push_back(options.scene_path);
      watched = mtimes_of(files);
    }
    const auto start = std::chrono::steady_clock::now();
    const batch::JobResult result = batch::run_job(job);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::string png;
    if (result.rendered && result.status == batch::JobStatus::ok) {
      png = read_bytes(temp_dir + "/frame.png");
    }
    std::lock_guard lock(state_mutex);
    ++frame.serial;
    frame.diagnostics = printed_diagnostics(result);
    frame.ok = !png.empty();
    frame.mode = "render";
    frame.milliseconds = ms;
    if (frame.ok) {
      frame.png = std::move(png);
      frame.image_serial = frame.serial;
      frame.params = result.params;
    }
    // Watch every file this attempt read, and the last good load's too (an error may stop
    // the load before an include it will read once fixed).
    std::vector<std::string> inputs = result.inputs;
    for (const std::string& f : frame.inputs) {
      if (std::find(inputs.begin(), inputs.end(), f) == inputs.end()) inputs.push_back(f);
    }
    if (std::find(inputs.begin(), inputs.end(), options.scene_path) == inputs.end()) {
      inputs.insert(inputs.begin(), options.scene_path);
    }
    for (const std::string& f : inputs) {
      if (!watched.count(f)) watched[f] = mtimes_of({f})[f];
    }
    frame.inputs = std::move(inputs);
    frame_changed.notify_all();
  }
};

Preview::Preview(PreviewOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  std::string pattern = (fs::temp_directory_path() / "glint-serve-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temp dir");
  impl_->temp_dir = pattern;
}

Preview::~Preview() {
  std::error_code ec;
  fs::remove_all(impl_->temp_dir, ec);
}

void Preview::render() {
  std::lock_guard lock(impl_->render_mutex);
  impl_->render_locked();
}

std::string Preview::set_param(const std::string& name, const std::string& value) {
  if (value.size() > kMaxParamValueLength) {
    return "glint: error: --set " + name + ": the value is longer than " +
           std::to_string(kMaxParamValueLength) + " characters\n";
  }
  std::lock_guard lock(impl_->render_mutex);
  std::vector<scene::ParamOverride> sets;
  {
    std::lock_guard state(impl_->state_mutex);
    sets = impl_->overrides;
  }
  bool replaced = false;
  for (scene::ParamOverride& o : sets) {
    if (o.name == name) o.value_text = value, replaced = true;
  }
  if (!replaced) sets.push_back({name, value});
  // The same load `glint check --set` does: the value is a ParamOverride of the loader.
  batch::Job check = impl_->job_for(sets);
  check.mode = batch::JobMode::check;
  const batch::JobResult result = batch::run_job(check);
  if (result.status != batch::JobStatus::ok) return printed_diagnostics(result);
  {
    std::lock_guard state(impl_->state_mutex);
    impl_->overrides = std::move(sets);
  }
  impl_->render_locked();
  return {};
}

std::string Preview::set_view(const std::string& display, const std::string& view) {
  std::lock_guard lock(impl_->render_mutex);
  Diagnostics diags;
  const std::optional<color::ColorPipeline> pipeline = color::ColorPipeline::open(
      impl_->options.color.ocio_config, impl_->options.color.env_ocio, diags);
  if (!pipeline) return "glint: error: cannot open the OCIO config\n";
  color::OutputTransform output;
  output.display = display;
  output.view = view;
  if (!pipeline->processor(output, diags)) {
    SourceManager none;
    return format_diagnostics(diags, none);
  }
  {
    std::lock_guard state(impl_->state_mutex);
    impl_->display = display;
    impl_->view = view;
  }
  impl_->render_locked();
  return {};
}

bool Preview::poll_files() {
  MTimes now;
  {
    std::lock_guard state(impl_->state_mutex);
    std::vector<std::string> files;
    for (const auto& [f, t] : impl_->watched) files.push_back(f);
    now = mtimes_of(files);
    if (now == impl_->watched) return false;
  }
  render();
  return true;
}

std::string Preview::pick(int x, int y, const std::string& light, std::string& error) {
  std::lock_guard lock(impl_->render_mutex);
  Impl& m = *impl_;
  batch::Job job;
  uint64_t serial = 0;
  {
    std::lock_guard state(m.state_mutex);
    serial = m.frame.image_serial;
    if (serial == 0 || !m.frame.ok) {
      error = "no image to pick from\n";
      return {};
    }
    job = m.job_for(m.overrides);
  }
  if (serial != m.layers_serial || light != m.layers_light) {
    const std::string exr = m.temp_dir + "/layers.exr";
    job.outputs = {exr};
    job.debug_layers = true;
    job.debug_light = light;
    const batch::JobResult result = batch::run_job(job);
    if (result.status != batch::JobStatus::ok) {
      error = printed_diagnostics(result);
      return {};
    }
    m.layers = io::read_image(exr);
    m.layers_serial = serial;
    m.layers_light = light;
  }
  if (x < 0 || y < 0 || x >= m.layers.width || y >= m.layers.height) {
    error = "pixel " + std::to_string(x) + " " + std::to_string(y) + " is outside the " +
            std::to_string(m.layers.width) + "x" + std::to_string(m.layers.height) + " image\n";
    return {};
  }
  nlohmann::ordered_json j;
  j["x"] = x;
  j["y"] = y;
  j["light"] = light;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  const float* px = m.layers.pixel(x, y);
  for (int c = 0; c < m.layers.channels(); ++c) values[m.layers.channel_names[c]] = px[c];
  j["values"] = values;
  return j.dump();
}

Frame Preview::frame() const {
  std::lock_guard state(impl_->state_mutex);
  return impl_->frame;
}

uint64_t Preview::wait_frame(uint64_t serial, std::chrono::milliseconds timeout) const {
  std::unique_lock state(impl_->state_mutex);
  impl_->frame_changed.wait_for(state, timeout, [&] { return impl_->frame.serial > serial; });
  return impl_->frame.serial;
}

std::string Preview::set_arguments() const {
  std::lock_guard state(impl_->state_mutex);
  std::string out;
  for (const scene::ParamOverride& o : impl_->overrides) {
    if (!out.empty()) out += ' ';
    const bool quote = o.value_text.find_first_of(" []\"'") != std::string::npos;
    out +=
        "--set " + (quote ? "'" + o.name + "=" + o.value_text + "'" : o.name + "=" + o.value_text);
  }
  return out;
}

std::string Preview::views_json() const {
  Diagnostics diags;
  const std::optional<color::ColorPipeline> pipeline = color::ColorPipeline::open(
      impl_->options.color.ocio_config, impl_->options.color.env_ocio, diags);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  nlohmann::ordered_json displays = nlohmann::ordered_json::object();
  std::string display, view;
  {
    std::lock_guard state(impl_->state_mutex);
    display = impl_->display;
    view = impl_->view;
  }
  if (pipeline) {
    for (const std::string& d : pipeline->displays()) displays[d] = pipeline->views(d);
    if (display.empty()) {
      display = impl_->options.color.display.empty() ? pipeline->default_display()
                                                     : impl_->options.color.display;
      view = impl_->options.color.view.empty() ? pipeline->default_view(display)
                                               : impl_->options.color.view;
    }
  }
  j["displays"] = displays;
  j["current"] = {display, view};
  return j.dump();
}

}  // namespace glint::serve
