#include "glint/batch/job.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <new>

#include "glint/batch/input_hash.h"
#include "glint/batch/sweep.h"
#include "glint/batch/sweep_run.h"
#include "glint/color/color_pipeline.h"
#include "glint/core/error.h"
#include "glint/core/version.h"
#include "glint/io/image_writer.h"
#include "glint/scene/load.h"
#include "glint/scene/sweep_block.h"

namespace glint::batch {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

size_t warning_count(const Diagnostics& d) {
  size_t n = 0;
  for (const Diagnostic& item : d.items()) n += item.severity == Severity::warning;
  return n;
}

// The job's steps; each failure is a diagnostic and a status, nothing is thrown from here
// except what run_job catches (bad_alloc, glint::Error from the renderer's limits).
class Runner {
 public:
  Runner(const Job& job, JobResult& result) : m_job(job), m_result(result) {}

  void run() {
    const auto t0 = Clock::now();
    std::optional<Scene> scene = load();
    m_result.timings.load = ms_between(t0, Clock::now());
    if (m_declares_sweep) {
      render_sweep();
      return;
    }
    if (!scene) return;
    m_result.scene = summarize(*scene);
    m_result.params = scene->params;
    m_result.inputs = scene_inputs(m_result.sources, *scene);
    if (m_job.mode == JobMode::deps) return;
    if (m_job.mode == JobMode::check) {
      check(*scene);
      return;
    }
    render_and_write(*scene);
  }

 private:
  Diagnostics& diags() { return m_result.diagnostics; }

  void fail(JobStatus status) {
    // A scene error outranks a runtime failure: it is what the user has to fix first.
    if (m_result.status != JobStatus::scene_error) m_result.status = status;
  }

  std::optional<Scene> load() {
    scene::LoadOptions options = m_job.limits;
    options.overrides = m_job.overrides;
    options.include_dirs = m_job.include_dirs;
    // check and deps report what a render would, without tessellating up to the budget.
    options.make_meshes = m_job.mode == JobMode::render;
    Diagnostics loaded;
    std::optional<Scene> scene;
    if (!m_job.scene_text && scene::is_gltf_path(m_job.scene_path)) {
      scene = scene::load_scene(m_job.scene_path, options, m_result.sources, loaded);
    } else {
      const std::optional<ast::Document> doc =
          m_job.scene_text
              ? scene::parse_scene_text(m_job.scene_path, *m_job.scene_text, options,
                                        m_result.sources, loaded)
              : scene::parse_scene(m_job.scene_path, options, m_result.sources, loaded);
      // A render of a scene with a sweep block is the sweep (render_sweep), which reads the
      // scene again: its diagnostics are the sweep's.
      if (doc && m_job.mode == JobMode::render && scene::declares_sweep(*doc)) {
        m_declares_sweep = true;
        return std::nullopt;
      }
      if (doc) scene = scene::build(*doc, options, m_result.sources, loaded);
    }
    diags().append(m_job.warnings_as_errors ? warnings_as_errors(loaded) : loaded);
    if (diags().has_errors()) {
      fail(JobStatus::scene_error);
      return std::nullopt;
    }
    return scene;
  }

  std::optional<color::ColorPipeline> open_pipeline() {
    std::optional<color::ColorPipeline> p =
        color::ColorPipeline::open(m_job.color.ocio_config, m_job.color.env_ocio, diags());
    if (!p) fail(JobStatus::runtime_failure);
    return p;
  }

  // The output block's names are scene errors wherever they would apply, reported at each
  // misspelled string.
  bool check_scene_names(const Scene& scene, const color::ColorPipeline& pipeline) {
    const OutputSettings& o = scene.output;
    if (o.colorspace.empty() && o.display.empty() && o.view.empty()) return true;
    const color::OutputTransform t{o.colorspace,     o.display,     o.view,
                                   o.colorspace_loc, o.display_loc, o.view_loc};
    if (pipeline.processor(t, diags())) return true;
    fail(JobStatus::scene_error);
    return false;
  }

  void check(const Scene& scene) {
    if (!check_sweep_block(scene, m_job.overrides, diags())) fail(JobStatus::scene_error);
    const std::optional<color::ColorPipeline> pipeline = open_pipeline();
    if (pipeline) check_scene_names(scene, *pipeline);
  }

  // `glint render` (and a batch) of a scene with a sweep block: every frame, the sheet and
  // the manifests, as `glint sweep` of it with the same flags writes them (format/SPEC.md
  // §17). One -o is the pattern (-o DIR/: the block's files under DIR); frames that are up to
  // date are skipped only where the job skips up-to-date outputs (a batch without --force).
  void render_sweep() {
    if (m_job.debug_layers || !m_job.debug_light.empty()) {
      diags().error(kNoLoc,
                    fmt::format("\"{}\" declares a sweep, and a sweep does not write "
                                "debug layers",
                                m_job.scene_path),
                    "render the frame you need with --set NAME=VALUE on a copy without the "
                    "sweep block");
      fail(JobStatus::scene_error);
      return;
    }
    if (m_job.outputs.size() > 1) {
      diags().error(kNoLoc, fmt::format("\"{}\" declares a sweep: give one -o (a pattern such as "
                                        "out/frame_{{#}}.png, or a folder), not {}",
                                        m_job.scene_path, m_job.outputs.size()));
      fail(JobStatus::scene_error);
      return;
    }
    SweepJob sweep;
    sweep.scene_path = m_job.scene_path;
    sweep.scene_text = m_job.scene_text;
    sweep.overrides = m_job.overrides;
    sweep.include_dirs = m_job.include_dirs;
    sweep.limits = m_job.limits;
    sweep.color = m_job.color;
    sweep.bit_depth = m_job.bit_depth;
    sweep.png_compression = m_job.png_compression;
    sweep.threads = m_job.threads;
    sweep.force = !m_job.skip_up_to_date;
    sweep.warnings_as_errors = m_job.warnings_as_errors;
    if (m_job.outputs.size() == 1) {
      const std::string& arg = m_job.outputs[0];
      std::error_code ec;
      if ((!arg.empty() && arg.back() == '/') || fs::is_directory(arg, ec)) {
        sweep.output_dir = arg;
      } else {
        const RequestedOutput o = fs::exists(arg, ec) ? RequestedOutput{arg} : split_bit_depth(arg);
        sweep.pattern = o.path;
        if (o.bit_depth != 0) sweep.bit_depth = o.bit_depth;
      }
    }
    SweepResult r = run_sweep(sweep);
    m_result.status = r.status;
    m_result.diagnostics = std::move(r.diagnostics);
    m_result.sources = std::move(r.sources);
    m_result.scene = r.scene;
    m_result.timings.render = r.timings.total;
    bool all_up_to_date = !r.frame_results.empty();
    for (const SweepFrameResult& f : r.frame_results) {
      m_result.outputs.push_back({f.file, f.status});
      m_result.rendered =
          m_result.rendered || f.path == FramePath::rendered || f.path == FramePath::reshaded;
      all_up_to_date = all_up_to_date && f.path == FramePath::up_to_date;
    }
    for (const OutputResult& o : r.extras) m_result.outputs.push_back(o);
    m_result.up_to_date = all_up_to_date;
    // The report's parameters of a sweep: each swept parameter's values.
    for (const SweepParam& p : r.params) {
      std::string values;
      for (const SweepValue& v : p.values) values += (values.empty() ? "" : ",") + v.text;
      m_result.params[p.name] = values;
    }
  }

  std::optional<render::RenderOptions> render_options(const Scene& scene) {
    render::RenderOptions options;
    options.threads = m_job.threads;
    options.debug_layers = m_job.debug_layers || !m_job.debug_light.empty();
    if (m_job.debug_light.empty()) return options;
    std::vector<std::string> names;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
      if (scene.lights[i].name == m_job.debug_light) options.debug_light = int(i);
      names.push_back(scene.lights[i].name);
    }
    if (options.debug_light >= 0) return options;
    const std::string close = closest_match(m_job.debug_light, names);
    diags().error(
        kNoLoc,
        fmt::format("--debug-light: the scene has no light named \"{}\"", m_job.debug_light),
        close.empty() ? std::string() : fmt::format("did you mean \"{}\"?", close));
    fail(JobStatus::scene_error);
    return std::nullopt;
  }

  void render_and_write(const Scene& scene) {
    const auto t_setup0 = Clock::now();
    const std::optional<render::RenderOptions> options = render_options(scene);
    if (!options) return;

    // Where the images go, decided (and validated) before any rendering work.
    std::vector<RequestedOutput> requested;
    for (const std::string& arg : m_job.outputs) {
      std::error_code ec;
      // "b.exr:32" carries its own bit depth; an existing file or folder of that name wins.
      RequestedOutput o = fs::exists(arg, ec) ? RequestedOutput{arg} : split_bit_depth(arg);
      o.is_directory = (!o.path.empty() && o.path.back() == '/') || fs::is_directory(o.path, ec);
      requested.push_back(o);
    }
    std::vector<OutputPlan> plans = plan_outputs(m_job.scene_path, scene.output, requested,
                                                 m_job.bit_depth, m_job.color, diags());
    if (diags().has_errors()) {
      fail(JobStatus::scene_error);
      return;
    }
    const std::optional<color::ColorPipeline> pipeline = open_pipeline();
    if (!pipeline) return;
    const bool cli_names = !m_job.color.display.empty() || !m_job.color.colorspace.empty();
    if (!cli_names && !check_scene_names(scene, *pipeline)) return;
    std::vector<std::optional<color::ColorPipeline::Processor>> processors(plans.size());
    for (size_t i = 0; i < plans.size(); ++i) {
      if (plans[i].linear) continue;
      processors[i] = pipeline->processor(plans[i].transform, diags());
      if (!processors[i]) fail(JobStatus::scene_error);
    }
    if (m_result.status == JobStatus::scene_error) return;
    warn_scene_linear_in_display_formats(plans, processors);

    m_result.input_hash =
        input_hash(m_result.sources, scene, settings_text(plans, processors, *pipeline));
    for (const OutputPlan& plan : plans) m_result.outputs.push_back({plan.path});
    if (m_job.skip_up_to_date && all_up_to_date()) {
      for (OutputResult& out : m_result.outputs) out.status = OutputStatus::up_to_date;
      m_result.up_to_date = true;
      m_result.timings.colour_setup = ms_between(t_setup0, Clock::now());
      return;
    }

    // A missing directory fails its output before the render, not after it has taken minutes;
    // the other outputs go on.
    size_t writable = 0;
    for (size_t i = 0; i < plans.size(); ++i) {
      const fs::path dir = fs::path(plans[i].path).parent_path();
      std::error_code ec;
      if (m_job.create_directories && !dir.empty()) fs::create_directories(dir, ec);
      if (!dir.empty() && !fs::is_directory(dir, ec)) {
        diags().error(
            plans[i].loc,
            fmt::format("cannot write \"{}\": no directory \"{}\"", plans[i].path, dir.string()),
            m_job.missing_directory_hint);
        m_result.outputs[i].status = OutputStatus::failed;
        fail(JobStatus::runtime_failure);
      } else {
        ++writable;
        // What a killed glint left there goes before this job adds its own temporary file.
        io::remove_stale_temp_files(dir.string());
      }
    }
    m_result.timings.colour_setup = ms_between(t_setup0, Clock::now());
    if (writable == 0) return;

    const auto t_render0 = Clock::now();
    render::RenderResult rendered = render::render(scene, *options);
    m_result.timings.render = ms_between(t_render0, Clock::now());
    m_result.rendered = true;
    m_result.stats = rendered.stats;
    // Writing needs only the image: give the visibility and setup buffers back first.
    rendered.visible.reset();

    const auto t_write0 = Clock::now();
    const bool alpha = scene.image.transparent;
    // Un-premultiplied once, for the outputs that colour-convert (OCIO transforms straight
    // colour) and the straight formats.
    std::optional<FloatImage> straight;
    for (size_t i = 0; i < plans.size(); ++i) {
      OutputResult& out = m_result.outputs[i];
      if (out.status == OutputStatus::failed) continue;
      const OutputPlan& plan = plans[i];
      io::WriteOptions w;
      w.type = plan.type;
      w.alpha = alpha;
      w.png_compression = m_job.png_compression;
      const std::string colorspace =
          plan.linear ? pipeline->linear_source() : processors[i]->encoded_colorspace();
      w.metadata = {{"glint:version", kVersion},
                    {"glint:scene", m_job.scene_path},
                    {"glint:params", params_text(scene)},
                    {"glint:input_hash", m_result.input_hash},
                    {"glint:ocio_config", pipeline->describe()},
                    {"glint:colorspace", colorspace},
                    {"oiio:ColorSpace", colorspace}};
      if (!plan.linear) w.metadata.push_back({"glint:output_transform", processors[i]->label()});
      append_work_metadata(w.metadata);
      bool ok = false;
      if (plan.linear) {
        ok = io::write_image(plan.path, rendered.image, w, diags(), plan.loc);
      } else {
        if (alpha && !straight) straight = unpremultiplied(rendered.image);
        FloatImage img = alpha ? *straight : rendered.image;
        processors[i]->apply(img);  // R, G, B only: alpha and debug layers stay as rendered
        // EXR is premultiplied by convention; JPEG has no alpha: the colour over black.
        if (alpha && plan.format != io::ImageFormat::png && plan.format != io::ImageFormat::tiff) {
          premultiply(img);
        }
        ok = io::write_image(plan.path, img, w, diags(), plan.loc);
      }
      out.status = ok ? OutputStatus::written : OutputStatus::failed;
      if (!ok) fail(JobStatus::runtime_failure);
    }
    m_result.timings.write = ms_between(t_write0, Clock::now());
  }

  // PNG, TIFF and JPEG are display-referred: 8 or 16 bits of a scene-linear colour space (an
  // explicit --colorspace ACEScg) band in the darks and clip at 1. Written as asked, labelled
  // so, and warned about.
  void warn_scene_linear_in_display_formats(
      const std::vector<OutputPlan>& plans,
      const std::vector<std::optional<color::ColorPipeline::Processor>>& processors) {
    for (size_t i = 0; i < plans.size(); ++i) {
      if (plans[i].linear || plans[i].format == io::ImageFormat::exr) continue;
      if (!processors[i]->scene_linear()) continue;
      diags().warning(plans[i].loc.valid() ? plans[i].loc : plans[i].transform.colorspace_loc,
                      fmt::format("\"{}\" gets scene-linear \"{}\" values, and {} is a "
                                  "display-referred format",
                                  plans[i].path, processors[i]->encoded_colorspace(),
                                  io::format_name(plans[i].format)),
                      "write .exr for scene-linear data, or give a display and view");
    }
  }

  // The frame's render time and work counts, in every image (metadata, not pixels).
  void append_work_metadata(std::vector<std::pair<std::string, std::string>>& m) const {
    const render::RenderStats& st = m_result.stats;
    m.push_back({"glint:render_ms", fmt::format("{:.1f}", m_result.timings.render)});
    m.push_back({"glint:triangles", std::to_string(st.triangles)});
    m.push_back({"glint:triangles_rasterized", std::to_string(st.triangles_rasterized)});
    m.push_back({"glint:samples_covered", std::to_string(st.covered_samples)});
    m.push_back({"glint:shaded", std::to_string(st.shaded)});
  }

  // What besides the scene changes an output's pixels, for the input hash.
  static std::string settings_text(
      const std::vector<OutputPlan>& plans,
      const std::vector<std::optional<color::ColorPipeline::Processor>>& processors) {
    std::string out;
    for (size_t i = 0; i < plans.size(); ++i) {
      out +=
          fmt::format("{} {} {}\n", io::format_name(plans[i].format), io::to_string(plans[i].type),
                      plans[i].linear ? std::string("linear") : processors[i]->label());
    }
    return out;
  }

  std::string settings_text(
      const std::vector<OutputPlan>& plans,
      const std::vector<std::optional<color::ColorPipeline::Processor>>& processors,
      const color::ColorPipeline& pipeline) const {
    return fmt::format("{}config {}\nlinear {}\ndebug {} {}\n", settings_text(plans, processors),
                       pipeline.describe(), pipeline.linear_source(), m_job.debug_layers,
                       m_job.debug_light);
  }

  // Every output exists and records this job's input hash. An unreadable file is not.
  bool all_up_to_date() const {
    for (const OutputResult& out : m_result.outputs) {
      std::error_code ec;
      if (!fs::is_regular_file(out.path, ec)) return false;
      try {
        const io::ImageFileInfo info = io::read_image_info(out.path);
        bool same = false;
        for (const auto& [key, value] : info.metadata) {
          same = same || (key == "glint:input_hash" && value == m_result.input_hash);
        }
        if (!same) return false;
      } catch (const Error&) {
        return false;
      }
    }
    return !m_result.outputs.empty();
  }

  const Job& m_job;
  JobResult& m_result;
  bool m_declares_sweep = false;  // a render of a scene with a sweep block: render_sweep
};

}  // namespace

FloatImage unpremultiplied(const FloatImage& img) {
  FloatImage out = img;
  const auto a = std::find(img.channel_names.begin(), img.channel_names.end(), "A");
  if (a == img.channel_names.end()) return out;
  const size_t ia = size_t(a - img.channel_names.begin());
  const size_t stride = size_t(img.channels());
  for (size_t p = 0; p + stride <= out.pixels.size(); p += stride) {
    const float alpha = out.pixels[p + ia];
    for (size_t k = 0; k < 3; ++k)
      out.pixels[p + k] = alpha > 0.0f ? out.pixels[p + k] / alpha : 0.0f;
  }
  return out;
}

void premultiply(FloatImage& img) {
  const auto a = std::find(img.channel_names.begin(), img.channel_names.end(), "A");
  if (a == img.channel_names.end()) return;
  const size_t ia = size_t(a - img.channel_names.begin());
  const size_t stride = size_t(img.channels());
  for (size_t p = 0; p + stride <= img.pixels.size(); p += stride) {
    for (size_t k = 0; k < 3; ++k) img.pixels[p + k] *= img.pixels[p + ia];
  }
}

Diagnostics warnings_as_errors(const Diagnostics& diags) {
  if (warning_count(diags) == 0) return diags;
  Diagnostics out;
  for (const Diagnostic& d : diags.items()) {
    switch (d.severity) {
      case Severity::error:
        out.error(d.loc, d.message, d.hint);
        break;
      case Severity::warning:
        out.error(d.loc, d.message + " [--werror]", d.hint);
        break;
      case Severity::note:
        out.note(d.loc, d.message);
        break;
    }
  }
  return out;
}

std::string params_text(const Scene& s) {
  std::string out;
  for (const auto& [name, value] : s.params) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{}={}", name, value);
  }
  return out;
}

SceneSummary summarize(const Scene& s) {
  SceneSummary sum;
  sum.width = s.image.width;
  sum.height = s.image.height;
  sum.samples = s.image.samples;
  sum.objects = s.objects.size();
  sum.lights = s.lights.size();
  sum.triangles = size_t(s.triangle_count);  // counted before tessellation: check and deps too
  return sum;
}

JobResult run_job(const Job& job) {
  JobResult result;
  try {
    Runner(job, result).run();
  } catch (const std::bad_alloc&) {
    result.diagnostics.error(kNoLoc,
                             "out of memory: the scene needs more memory than this machine has",
                             "lower the image size, the samples per pixel or the tessellation");
    result.status = JobStatus::runtime_failure;
  } catch (const std::exception& e) {  // glint::Error: limits only the renderer knows
    result.diagnostics.error(kNoLoc, e.what());
    result.status = JobStatus::runtime_failure;
  }
  // An output whose write was never reached (the job failed on the way) stays not_attempted.
  return result;
}

}  // namespace glint::batch
