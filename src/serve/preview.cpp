// The preview's state: makes each frame with the steps of `glint render` (load with the
// overrides, plan the PNG output, the OCIO processor, render or re-shade, write), keeps the
// last good PNG, its scene and visibility (for re-shading and picks), and polls the scene's
// files.
#include <stdlib.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

#include <nlohmann/json.hpp>

#include "glint/batch/input_hash.h"
#include "glint/batch/json_text.h"
#include "glint/batch/output_plan.h"
#include "glint/color/color_pipeline.h"
#include "glint/core/diagnostic.h"
#include "glint/core/version.h"
#include "glint/io/image_writer.h"
#include "glint/scene/load.h"
#include "glint/serve/param_choices.h"
#include "glint/serve/pixel_objects.h"
#include "glint/serve/reshader.h"
#include "glint/serve/server.h"

namespace glint::serve {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Diagnostics exactly as the CLI prints a job's (job_printing.cpp).
std::string printed_diagnostics(const Diagnostics& diags, const SourceManager& sources) {
  std::string text;
  for (const Diagnostic& d : diags.items()) {
    if (d.loc.file == FileLoc::kNoFile) text += "glint: ";
    text += format_diagnostic(d, sources);
  }
  size_t kept = 0;
  for (const Diagnostic& d : diags.items()) kept += d.severity == Severity::error;
  if (diags.error_count() > kept) {
    text += std::to_string(diags.error_count()) + " errors generated.\n";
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

// One attempt at a frame.
struct Attempt {
  Diagnostics diags;
  SourceManager sources;
  std::optional<Scene> scene;
  std::vector<std::string> inputs;  // what the load read (empty when it failed)
  bool scene_error = false;         // the scene or a value is wrong (not the machine)
  std::string png;                  // empty unless the frame was made
  ShadePath path = ShadePath::rendered;
  std::string why;
  FrameTimes times;
};

}  // namespace

struct Preview::Impl {
  PreviewOptions options;
  std::string temp_dir;

  std::mutex render_mutex;  // one frame (or pick) at a time; guards what follows up to state
  Reshader reshader;
  std::optional<color::ColorPipeline> pipeline;  // opened on the first frame, then kept
  std::optional<Scene> scene;                    // the last good frame's
  bool choices_stale = true;                     // the files changed since the menus were read
  // The pick's layers and pixel objects of the frame `layers_serial` for `layers_light`.
  uint64_t layers_serial = 0;
  std::string layers_light;
  FloatImage layers;
  PixelObjects objects;

  mutable std::mutex state_mutex;
  mutable std::condition_variable frame_changed;
  Frame frame;
  std::vector<scene::ParamOverride> overrides;
  std::string display, view;
  MTimes watched;

  // The colour settings of `glint render` with the page's display/view.
  batch::ColorSettings color() const {
    batch::ColorSettings c = options.color;
    if (!display.empty()) {
      c.display = display;
      c.view = view;
      c.colorspace.clear();
    }
    return c;
  }

  render::RenderOptions render_options() const {
    render::RenderOptions o;
    o.threads = options.threads;
    return o;
  }

  // Loads with `sets`, plans the PNG and its processor, shades and writes: what run_job does
  // for `glint render SCENE --set ... -o frame.png`, but shading through the reshader.
  Attempt attempt(const std::vector<scene::ParamOverride>& sets,
                  const batch::ColorSettings& colour) {
    Attempt a;
    auto t = Clock::now();
    scene::LoadOptions load;
    load.overrides = sets;
    a.scene = scene::load_scene(options.scene_path, load, a.sources, a.diags);
    a.times.load = ms_since(t);
    if (!a.scene) {
      a.scene_error = true;
      return a;
    }
    a.inputs = batch::scene_inputs(a.sources, *a.scene);

    t = Clock::now();
    const std::string path = temp_dir + "/frame.png";
    const std::vector<batch::OutputPlan> plans = batch::plan_outputs(
        options.scene_path, a.scene->output, {{path, false}}, 0, colour, a.diags);
    if (plans.empty() || a.diags.has_errors()) {
      a.scene_error = true;
      return a;
    }
    if (!pipeline)
      pipeline = color::ColorPipeline::open(colour.ocio_config, colour.env_ocio, a.diags);
    if (!pipeline) return a;
    const std::optional<color::ColorPipeline::Processor> processor =
        pipeline->processor(plans[0].transform, a.diags);
    if (!processor) {
      a.scene_error = true;
      return a;
    }
    a.times.colour = ms_since(t);

    t = Clock::now();
    Shot shot;
    try {
      shot = reshader.shade(*a.scene, render_options());
    } catch (const std::bad_alloc&) {
      a.diags.error(kNoLoc, "out of memory: the scene needs more memory than this machine has",
                    "lower the image size, the samples per pixel or the tessellation");
      return a;
    } catch (const std::exception& e) {  // glint::Error: limits only the renderer knows
      a.diags.error(kNoLoc, e.what());
      return a;
    }
    a.times.shade = ms_since(t);
    a.path = shot.path;
    a.why = std::move(shot.why);

    t = Clock::now();
    processor->apply(shot.image);  // R, G, B only, as `glint render` does
    a.times.colour += ms_since(t);

    t = Clock::now();
    io::WriteOptions w;
    w.type = plans[0].type;
    // The page's PNG is read once, by the browser: the fast zlib level, as sweep frames use.
    w.png_compression = io::kFastPngCompression;
    w.metadata = {{"glint:version", kVersion},
                  {"glint:scene", options.scene_path},
                  {"glint:params", batch::params_text(*a.scene)},
                  {"glint:ocio_config", pipeline->describe()},
                  {"glint:output_transform", processor->label()}};
    if (io::write_image(path, shot.image, w, a.diags, plans[0].loc)) a.png = read_bytes(path);
    a.times.write = ms_since(t);
    return a;
  }

  // A new frame from the current overrides; the load's diagnostics otherwise.
  void render_locked() {
    batch::ColorSettings colour;
    std::vector<scene::ParamOverride> sets;
    {
      std::lock_guard lock(state_mutex);
      sets = overrides;
      colour = color();
      // Taken before the load: a save during the render is seen by the next poll.
      std::vector<std::string> files = frame.inputs;
      if (files.empty()) files.push_back(options.scene_path);
      watched = mtimes_of(files);
    }
    publish(attempt(sets, colour));
  }

  // Makes `a` the current frame (its image, when it has one, the current image).
  void publish(Attempt a) {
    const double ms = a.times.load + a.times.shade + a.times.colour + a.times.write;
    const bool ok = !a.png.empty();
    std::map<std::string, std::vector<std::string>> choices;
    const bool read_choices = ok && choices_stale;
    if (read_choices) {
      choices = param_choices(options.scene_path);
      choices_stale = false;
    }
    if (ok) scene = std::move(a.scene);

    std::lock_guard lock(state_mutex);
    ++frame.serial;
    frame.diagnostics = printed_diagnostics(a.diags, a.sources);
    frame.ok = ok;
    frame.milliseconds = ms;
    frame.times = a.times;
    if (ok) {
      frame.png = std::move(a.png);
      frame.image_serial = frame.serial;
      frame.mode = a.path == ShadePath::reshaded ? "reshade" : "render";
      frame.why = std::move(a.why);
      frame.params = scene->params;
      if (read_choices) frame.choices = std::move(choices);
    }
    // Watch every file this attempt read, and the last good load's too (an error may stop
    // the load before an include it will read once fixed).
    std::vector<std::string> inputs = std::move(a.inputs);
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

  // The debug layers and pixel objects of the current scene for `light`, re-shaded from the
  // kept visibility; the CLI's error text for an unknown light.
  std::string shade_layers(const std::string& light) {
    render::RenderOptions o = render_options();
    o.debug_layers = true;
    if (!light.empty()) {
      std::vector<std::string> names;
      for (size_t i = 0; i < scene->lights.size(); ++i) {
        if (scene->lights[i].name == light) o.debug_light = int(i);
        names.push_back(scene->lights[i].name);
      }
      if (o.debug_light < 0) {  // the words of batch::run_job's --debug-light check
        Diagnostics diags;
        const std::string close = closest_match(light, names);
        diags.error(kNoLoc,
                    fmt::format("--debug-light: the scene has no light named \"{}\"", light),
                    close.empty() ? std::string() : fmt::format("did you mean \"{}\"?", close));
        return printed_diagnostics(diags, SourceManager());
      }
    }
    o.post_passes.push_back(std::make_shared<PixelObjectsPass>(objects));
    layers = render::reshade(*reshader.visible(), *scene, o);
    return {};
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
  Impl& m = *impl_;
  std::lock_guard lock(m.render_mutex);
  std::vector<scene::ParamOverride> sets;
  batch::ColorSettings colour;
  {
    std::lock_guard state(m.state_mutex);
    sets = m.overrides;
    colour = m.color();
  }
  bool replaced = false;
  for (scene::ParamOverride& o : sets) {
    if (o.name == name) o.value_text = value, replaced = true;
  }
  if (!replaced) sets.push_back({name, value});
  // The load `glint render --set` does validates the value: a scene error is answered with
  // its diagnostics and leaves the overrides and the frame as they were.
  Attempt a = m.attempt(sets, colour);
  if (a.scene_error) return printed_diagnostics(a.diags, a.sources);
  {
    std::lock_guard state(m.state_mutex);
    m.overrides = std::move(sets);
  }
  m.publish(std::move(a));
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
  {
    std::lock_guard state(impl_->state_mutex);
    std::vector<std::string> files;
    for (const auto& [f, t] : impl_->watched) files.push_back(f);
    if (mtimes_of(files) == impl_->watched) return false;
  }
  std::lock_guard lock(impl_->render_mutex);
  impl_->choices_stale = true;
  impl_->render_locked();
  return true;
}

std::string Preview::pick(int x, int y, const std::string& light, std::string& error) {
  Impl& m = *impl_;
  std::lock_guard lock(m.render_mutex);
  uint64_t serial = 0;
  {
    std::lock_guard state(m.state_mutex);
    serial = m.frame.image_serial;
  }
  if (serial == 0 || !m.scene || !m.reshader.visible()) {
    error = "no image to pick from\n";
    return {};
  }
  if (serial != m.layers_serial || light != m.layers_light) {
    m.layers_serial = 0;
    try {
      error = m.shade_layers(light);
    } catch (const std::exception& e) {  // glint::Error, std::bad_alloc
      error = std::string("glint: error: ") + e.what() + "\n";
    }
    if (!error.empty()) return {};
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
  j["image"] = serial;
  j["light"] = light;
  const std::optional<PixelSurface> surface = surface_at(m.objects, *m.scene, x, y);
  j["object"] = surface ? nlohmann::ordered_json(surface->object) : nullptr;
  j["material"] = surface ? nlohmann::ordered_json(surface->material) : nullptr;
  j["face"] = surface ? nlohmann::ordered_json(surface->back_facing ? "back" : "front") : nullptr;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  const float* px = m.layers.pixel(x, y);
  for (int c = 0; c < m.layers.channels(); ++c) values[m.layers.channel_names[c]] = px[c];
  j["values"] = values;
  return batch::json_text(j);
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
  return batch::json_text(j);
}

}  // namespace glint::serve
