#include "glint/batch/sweep_run.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <new>
#include <set>
#include <thread>

#include "glint/batch/batch_run.h"
#include "glint/batch/input_hash.h"
#include "glint/batch/job.h"
#include "glint/color/color_pipeline.h"
#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/core/version.h"
#include "glint/io/contact_sheet.h"
#include "glint/io/image_writer.h"
#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"
#include "glint/render/render.h"
#include "glint/scene/sweep_block.h"

namespace glint::batch {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

bool same_transform(const color::OutputTransform& a, const color::OutputTransform& b) {
  return a.colorspace == b.colorspace && a.display == b.display && a.view == b.view;
}

// What a frame's file depends on besides its scene, for the input hash.
std::string settings_text(const OutputPlan& plan, const std::string& transform,
                          const color::ColorPipeline& pipeline) {
  return fmt::format("sweep frame\n{} {} {}\nconfig {}\nlinear {}\n", io::format_name(plan.format),
                     io::to_string(plan.type), plan.linear ? std::string("linear") : transform,
                     pipeline.describe(), pipeline.linear_source());
}

bool records_hash(const std::string& path, const std::string& hash) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    for (const auto& [key, value] : io::read_image_info(path).metadata) {
      if (key == "glint:input_hash") return value == hash;
    }
  } catch (const Error&) {
  }
  return false;
}

class SweepRunner {
 public:
  // One arena for every frame: frames rendered at once share its threads instead of each
  // starting `threads` of its own.
  SweepRunner(const SweepJob& job, SweepResult& result)
      : m_job(job),
        m_result(result),
        m_arena(job.threads > 0 ? job.threads : par::info::default_concurrency()) {}

  void run() {
    const auto t0 = Clock::now();
    if (!plan()) return;
    render_frames();
    write_sheet();
    write_manifests();
    m_result.timings.total = ms_since(t0);
  }

 private:
  Diagnostics& diags() { return m_result.diagnostics; }
  void fail(JobStatus status) {
    if (m_result.status != JobStatus::scene_error) m_result.status = status;
  }

  // Everything decided before the first render: parameters, frames, the document, the first
  // frame's scene, file names, output plans, colour processors. False after an error.
  bool plan() {
    for (const std::string& flag : m_job.param_flags) {
      if (auto p = parse_param_flag(flag, m_result.sources, diags())) {
        m_result.params.push_back(std::move(*p));
      }
    }
    for (const std::string& m : m_job.manifests) {
      const std::string ext = io::lowercase_extension(m);
      if (ext != ".csv" && ext != ".json") {
        diags().error(kNoLoc, fmt::format("--manifest \"{}\": a manifest is .csv or .json", m));
      }
    }
    if (diags().has_errors()) return scene_error();

    const auto t_parse = Clock::now();
    std::string error;
    std::optional<uint32_t> file =
        m_job.scene_text
            ? std::optional<uint32_t>(m_result.sources.add(m_job.scene_path, *m_job.scene_text))
            : m_result.sources.load(m_job.scene_path, kNoLoc, parse::kMaxSourceBytes, error);
    if (!file) {
      diags().error(kNoLoc,
                    fmt::format("cannot read scene file \"{}\": {}", m_job.scene_path, error));
      return scene_error();
    }
    m_doc = parse::parse_document(*file, m_result.sources, diags(),
                                  parse::ParseOptions{m_job.include_dirs});
    m_result.timings.parse = ms_since(t_parse);
    if (diags().has_errors()) return scene_error();
    if (!check_declared()) return scene_error();
    if (!from_block()) return scene_error();
    m_result.frames = sweep_frames(m_result.params, m_result.mode, diags());
    for (const SweepParam& p : m_result.params) {
      for (const scene::ParamOverride& o : m_job.overrides) {
        if (o.name == p.name) {
          diags().error(p.loc, fmt::format("parameter \"{}\" is swept and set with --set", p.name),
                        "drop the --set, or sweep the one value");
        }
      }
    }
    if (diags().has_errors()) return scene_error();

    // The first frame's scene: its output block decides the default pattern, and its
    // visibility is the base every other frame tries to re-shade from.
    const auto t_build = Clock::now();
    m_base_scene = build_frame(m_result.frames[0], diags());
    m_result.timings.build += ms_since(t_build);
    if (!m_base_scene) return scene_error();
    m_result.scene = summarize(*m_base_scene);

    if (!m_job.pattern.empty() || !m_block || !m_block->file) {
      const std::string pattern = !m_job.pattern.empty() ? m_job.pattern : default_pattern();
      const uint32_t pattern_file =
          m_result.sources.add(m_job.pattern.empty() ? "<pattern>" : "<-o>", pattern);
      m_paths = sweep_output_paths(pattern, FileLoc{pattern_file, 1, 1, 1}, m_job.scene_path,
                                   m_result.params, m_result.frames, diags());
    } else {
      const SweepText& written = *m_block->file;
      m_paths = sweep_output_paths(
          written.text,
          [&written](size_t offset, size_t length) { return written.at(offset, length); },
          m_job.scene_path, m_result.params, m_result.frames, diags());
      for (std::string& p : m_paths) p = block_path(p);
    }
    if (diags().has_errors()) return scene_error();

    // The first frame's plan checks the pattern's extension and the colour names once.
    std::vector<OutputPlan> plans =
        plan_outputs(m_job.scene_path, m_base_scene->output, {{m_paths[0], false}}, m_job.bit_depth,
                     m_job.color, diags());
    if (!m_sheet.empty()) {
      std::vector<OutputPlan> sheet = plan_outputs(m_job.scene_path, m_base_scene->output,
                                                   {{m_sheet, false}}, 8, m_job.color, diags());
      if (!sheet.empty() && sheet[0].linear) {
        diags().error(m_sheet_loc, fmt::format("{} \"{}\": a contact sheet is an 8-bit image "
                                               "(.png, .tif or .jpg)",
                                               m_sheet_loc.valid() ? "sheet" : "--sheet", m_sheet));
      } else if (!sheet.empty()) {
        m_sheet_plan = sheet[0];
      }
    }
    if (diags().has_errors()) return scene_error();
    m_pipeline = color::ColorPipeline::open(m_job.color.ocio_config, m_job.color.env_ocio, diags());
    if (!m_pipeline) {
      fail(JobStatus::runtime_failure);
      return false;
    }
    m_base_plan = plans[0];
    if (!m_base_plan.linear) {
      m_base_processor = m_pipeline->processor(m_base_plan.transform, diags());
      if (!m_base_processor) return scene_error();
    }
    if (m_sheet_plan) {
      m_sheet_processor = m_pipeline->processor(m_sheet_plan->transform, diags());
      if (!m_sheet_processor) return scene_error();
    }

    // Folders first, so that a missing one fails before any rendering.
    std::set<std::string> dirs;
    for (const std::string& p : m_paths) dirs.insert(fs::path(p).parent_path().string());
    if (m_sheet_plan) dirs.insert(fs::path(m_sheet).parent_path().string());
    for (const std::string& m : m_manifests) dirs.insert(fs::path(m).parent_path().string());
    for (const std::string& d : dirs) {
      if (d.empty()) continue;
      std::error_code ec;
      fs::create_directories(d, ec);
      if (!fs::is_directory(d, ec)) {
        diags().error(kNoLoc, fmt::format("cannot create the folder \"{}\"", d));
        fail(JobStatus::runtime_failure);
        return false;
      }
      io::remove_stale_temp_files(d);
    }
    return true;
  }

  // Every swept name is a `param` of the scene (includes are expanded in the document), said
  // at the --param rather than at the override the builder would see.
  bool check_declared() {
    if (m_job.param_flags.empty()) return true;
    std::vector<std::string> declared;
    for (const ast::Entry& e : m_doc.root.entries) {
      if (e.key == "param" && !e.values.empty()) declared.push_back(e.values[0].text);
    }
    bool ok = true;
    for (const SweepParam& p : m_result.params) {
      if (std::find(declared.begin(), declared.end(), p.name) != declared.end()) continue;
      const std::string best = closest_match(p.name, declared);
      diags().error(p.loc, fmt::format("--param names no parameter \"{}\"", p.name),
                    !best.empty() ? fmt::format("did you mean \"{}\"?", best)
                    : declared.empty()
                        ? std::string("the scene defines no parameters")
                        : fmt::format("the scene's parameters are: {}", fmt::join(declared, ", ")));
      ok = false;
    }
    return ok;
  }

  // The scene's sweep block, and what of it the job's flags leave in place (sweep_run.h).
  bool from_block() {
    m_block = scene::read_sweep_block(m_doc, m_job.limits, m_result.sources, diags());
    if (diags().has_errors()) return false;
    m_result.mode = m_job.mode;
    if (m_job.param_flags.empty() && m_block) {
      std::optional<std::vector<SweepParam>> params = sweep_block_params(*m_block, diags());
      if (!params) return false;
      m_result.params = std::move(*params);
      if (m_block->zip) m_result.mode = SweepMode::zip;
    }
    m_sheet = m_job.sheet;
    if (m_sheet.empty() && m_block && m_block->sheet) {
      m_sheet = block_path(m_block->sheet->text);
      m_sheet_loc = m_block->sheet->loc;
    }
    m_manifests = m_job.manifests;
    if (m_manifests.empty() && m_block) {
      for (const SweepText& m : m_block->manifests) m_manifests.push_back(block_path(m.text));
    }
    return true;
  }

  // A path of the block: relative to the scene file's folder, or under output_dir.
  std::string block_path(const std::string& path) const {
    const fs::path base = m_job.output_dir.empty() ? fs::path(m_job.scene_path).parent_path()
                                                   : fs::path(m_job.output_dir);
    return (base / path).string();
  }

  // Without -o or the block's `file`: the output block's file (or SCENE.png) with _{#}; under
  // output_dir, the name the scene's image would get there (output_plan.h) with _{#}.
  std::string default_pattern() const {
    if (m_job.output_dir.empty()) {
      return default_sweep_pattern(m_job.scene_path, m_base_scene->output.path);
    }
    const std::string name = m_base_scene->output.path.empty()
                                 ? fs::path(m_job.scene_path).stem().string() + ".png"
                                 : fs::path(m_base_scene->output.path).filename().string();
    return default_sweep_pattern((fs::path(m_job.output_dir) / "x").string(), name);
  }

  bool scene_error() {
    fail(JobStatus::scene_error);
    return false;
  }

  // The frame's scene from the parsed document (the SourceManager is shared: one build at a
  // time).
  std::optional<Scene> build_frame(const SweepFrame& frame, Diagnostics& out) {
    scene::LoadOptions options = m_job.limits;
    options.overrides = m_job.overrides;
    options.include_dirs = m_job.include_dirs;
    for (scene::ParamOverride& o : frame_overrides(m_result.params, frame)) {
      options.overrides.push_back(std::move(o));
    }
    Diagnostics built;
    std::optional<Scene> s;
    {
      const std::lock_guard<std::mutex> lock(m_sources_mutex);
      s = scene::build(m_doc, options, m_result.sources, built);
    }
    out.append(m_job.warnings_as_errors ? warnings_as_errors(built) : built);
    if (out.has_errors()) return std::nullopt;
    return s;
  }

  render::RenderOptions render_options() {
    render::RenderOptions o;
    o.threads = m_job.threads;
    o.arena = &m_arena;
    return o;
  }

  // The base frame's render, made once by whichever frame needs it first.
  const render::RenderResult& base() {
    std::call_once(m_base_once, [&] {
      const auto t = Clock::now();
      render::RenderOptions o = render_options();
      o.keep_weights = m_job.reshade;  // the other frames re-shade from it
      m_base = render::render(*m_base_scene, o);
      add_time(m_result.timings.render, ms_since(t));
    });
    return m_base;
  }

  void add_time(double& field, double ms) {
    const std::lock_guard<std::mutex> lock(m_time_mutex);
    field += ms;
  }

  struct FrameWork {
    Diagnostics diags;
    JobStatus status = JobStatus::ok;  // of a failed frame: what failed it
  };

  void render_frames() {
    const size_t n = m_result.frames.size();
    m_result.frame_results.resize(n);
    m_work.resize(n);
    if (m_sheet_plan) m_cells.resize(n);
    std::atomic<size_t> next{0};
    // Each worker re-shades into its own image, frame after frame: at most `jobs` frames are
    // in memory at once, and no frame pays for a fresh frame-sized allocation.
    const auto worker = [&] {
      FloatImage image;
      std::shared_ptr<render::ReshadeBuffers> buffers;  // and its re-shade buffers
      for (size_t i = next++; i < n; i = next++) {
        try {
          run_frame(i, image, buffers);
        } catch (const std::bad_alloc&) {
          m_work[i].diags.error(kNoLoc, fmt::format("frame {}: out of memory", i),
                                "lower -j, the image size or the samples per pixel");
          m_result.frame_results[i].path = FramePath::failed;
          m_work[i].status = JobStatus::runtime_failure;
        } catch (const std::exception& e) {  // glint::Error: limits only the renderer knows
          m_work[i].diags.error(kNoLoc, fmt::format("frame {}: {}", i, e.what()));
          m_result.frame_results[i].path = FramePath::failed;
          m_work[i].status = JobStatus::runtime_failure;
        }
      }
    };
    const size_t threads = std::min(n, size_t(std::clamp(m_job.jobs, 1, kMaxConcurrentJobs)));
    if (threads <= 1) {
      worker();
    } else {
      std::vector<std::thread> pool;
      for (size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
      for (std::thread& t : pool) t.join();
    }
    m_base = {};  // the visibility is no longer needed
    for (size_t i = 0; i < n; ++i) {
      diags().append(m_work[i].diags);
      if (m_result.frame_results[i].path == FramePath::failed) fail(m_work[i].status);
    }
  }

  void run_frame(size_t i, FloatImage& image, std::shared_ptr<render::ReshadeBuffers>& buffers) {
    SweepFrameResult& r = m_result.frame_results[i];
    FrameWork& work = m_work[i];
    r.file = m_paths[i];
    const SweepFrame& frame = m_result.frames[i];
    std::optional<Scene> own;
    if (i > 0) {
      const auto t = Clock::now();
      own = build_frame(frame, work.diags);
      add_time(m_result.timings.build, ms_since(t));
      if (!own) {
        work.status = JobStatus::scene_error;
        return;
      }
    }
    const Scene& scene = i == 0 ? *m_base_scene : *own;

    std::vector<OutputPlan> plans = plan_outputs(m_job.scene_path, scene.output, {{r.file, false}},
                                                 m_job.bit_depth, m_job.color, work.diags);
    work.status = JobStatus::scene_error;  // until the frame is planned
    if (plans.empty() || work.diags.has_errors()) return;
    const OutputPlan& plan = plans[0];
    std::optional<color::ColorPipeline::Processor> processor;
    if (!plan.linear) {
      if (!m_base_plan.linear && same_transform(plan.transform, m_base_plan.transform)) {
        processor = m_base_processor;
      } else {
        const std::lock_guard<std::mutex> lock(m_sources_mutex);
        processor = m_pipeline->processor(plan.transform, work.diags);
      }
      if (!processor) return;
    }
    work.status = JobStatus::runtime_failure;  // from here on, only the machine can fail it
    {
      const std::lock_guard<std::mutex> lock(m_sources_mutex);
      r.input_hash =
          input_hash(m_result.sources, scene,
                     settings_text(plan, processor ? processor->label() : "", *m_pipeline));
    }

    if (!m_job.force && records_hash(r.file, r.input_hash)) {
      r.path = FramePath::up_to_date;
      r.status = OutputStatus::up_to_date;
      if (m_sheet_plan) {
        FloatImage img = io::read_image(r.file);
        if (plan.linear) m_sheet_processor->apply(img);
        add_cell(i, img);
      }
      return;
    }

    const render::RenderResult& b = base();
    std::string why;
    if (i == 0) {
      r.path = FramePath::rendered;
      r.why_rendered = "the base frame";
      image = b.image;
    } else if (m_job.reshade && b.visible && render::can_reshade(*b.visible, scene, &why)) {
      const auto t = Clock::now();
      render::reshade(*b.visible, scene, render_options(), image, buffers);
      add_time(m_result.timings.reshade, ms_since(t));
      r.path = FramePath::reshaded;
    } else {
      const auto t = Clock::now();
      image = render::render(scene, render_options()).image;
      add_time(m_result.timings.render, ms_since(t));
      r.path = FramePath::rendered;
      r.why_rendered = m_job.reshade ? why : "re-shading is off";
    }

    const auto t_write = Clock::now();
    io::WriteOptions w;
    w.type = plan.type;
    w.png_compression = m_job.png_compression;
    w.metadata = {{"glint:version", kVersion},
                  {"glint:scene", m_job.scene_path},
                  {"glint:params", params_text(scene)},
                  {"glint:input_hash", r.input_hash},
                  {"glint:ocio_config", m_pipeline->describe()},
                  {"glint:sweep_frame", std::to_string(i)}};
    // Labelled and with alpha as glint render writes them (batch/job.cpp).
    const bool alpha = scene.image.transparent;
    w.alpha = alpha;
    const std::string colorspace =
        plan.linear ? m_pipeline->linear_source() : processor->encoded_colorspace();
    w.metadata.push_back({"glint:colorspace", colorspace});
    w.metadata.push_back({"oiio:ColorSpace", colorspace});
    bool ok = false;
    if (plan.linear) {
      ok = io::write_image(r.file, image, w, work.diags, plan.loc);
      add_time(m_result.timings.write, ms_since(t_write));
      if (m_sheet_plan) m_sheet_processor->apply(image);
    } else {
      if (alpha) image = unpremultiplied(image);
      processor->apply(image);  // R, G, B only
      // EXR is premultiplied by convention; JPEG has no alpha: the colour over black.
      if (alpha && plan.format != io::ImageFormat::png && plan.format != io::ImageFormat::tiff) {
        premultiply(image);
      }
      add_time(m_result.timings.colour, ms_since(t_write));
      const auto t_file = Clock::now();
      w.metadata.push_back({"glint:output_transform", processor->label()});
      ok = io::write_image(r.file, image, w, work.diags, plan.loc);
      add_time(m_result.timings.write, ms_since(t_file));
    }
    if (m_sheet_plan) add_cell(i, image);
    r.status = ok ? OutputStatus::written : OutputStatus::failed;
    if (!ok) r.path = FramePath::failed;
  }

  void add_cell(size_t i, const FloatImage& display) {
    m_cells[i].image = io::make_thumbnail(display, io::ContactSheetOptions{}.max_thumbnail_width,
                                          io::ContactSheetOptions{}.max_thumbnail_height);
  }

  void write_sheet() {
    if (!m_sheet_plan) return;
    const auto t = Clock::now();
    m_result.extras.push_back({m_sheet});
    SweepSheetLabels labels = sweep_sheet_labels(m_result.params, m_result.mode, m_result.frames);
    // A failed frame keeps its place as an empty cell of the others' size.
    int w = 1, h = 1;
    for (const io::ContactSheetCell& c : m_cells) {
      w = std::max(w, c.image.width);
      h = std::max(h, c.image.height);
    }
    io::ContactSheetOptions options;
    options.columns = labels.columns;
    options.column_headings = labels.column_headings;
    options.row_headings = labels.row_headings;
    for (size_t i = 0; i < m_cells.size(); ++i) {
      m_cells[i].label = labels.cells[i];
      if (m_cells[i].image.width == 0) {
        FloatImage& img = m_cells[i].image;
        img.width = w;
        img.height = h;
        img.channel_names = {"R", "G", "B"};
        img.pixels.resize(size_t(w) * size_t(h) * 3);
        for (size_t k = 0; k < img.pixels.size(); ++k) img.pixels[k] = options.background[k % 3];
        m_cells[i].label.push_back("(failed)");
      }
    }
    std::optional<FloatImage> sheet = io::make_contact_sheet(m_cells, options, diags());
    bool ok = false;
    if (sheet) {
      io::WriteOptions wo;
      wo.type = io::PixelType::uint8;
      wo.metadata = {{"glint:version", kVersion}, {"glint:scene", m_job.scene_path}};
      ok = io::write_image(m_sheet, *sheet, wo, diags());
    }
    m_result.extras.back().status = ok ? OutputStatus::written : OutputStatus::failed;
    if (!ok) fail(JobStatus::runtime_failure);
    m_result.timings.sheet = ms_since(t);
  }

  void write_manifests() {
    for (const std::string& m : m_manifests) {
      const std::string text = io::lowercase_extension(m) == ".json"
                                   ? manifest_json(m_job.scene_path, m_result.mode, m_result.params,
                                                   m_result.frames, m_paths)
                                   : manifest_csv(m_result.params, m_result.frames, m_paths);
      const bool ok = io::write_file_atomic(m, text, diags());
      m_result.extras.push_back({m, ok ? OutputStatus::written : OutputStatus::failed});
      if (!ok) fail(JobStatus::runtime_failure);
    }
  }

  const SweepJob& m_job;
  SweepResult& m_result;
  par::task_arena m_arena;
  ast::Document m_doc;
  std::optional<SweepBlock> m_block;  // the scene's sweep block
  std::string m_sheet;                // --sheet, else the block's; empty: none
  FileLoc m_sheet_loc = kNoLoc;       // the block's sheet string, when it came from there
  std::vector<std::string> m_manifests;
  std::optional<Scene> m_base_scene;
  std::vector<std::string> m_paths;
  OutputPlan m_base_plan;
  std::optional<OutputPlan> m_sheet_plan;
  std::optional<color::ColorPipeline> m_pipeline;
  std::optional<color::ColorPipeline::Processor> m_base_processor, m_sheet_processor;
  std::mutex m_sources_mutex;  // builds add override texts to the SourceManager
  std::mutex m_time_mutex;
  std::once_flag m_base_once;
  render::RenderResult m_base;
  std::vector<FrameWork> m_work;
  std::vector<io::ContactSheetCell> m_cells;
};

}  // namespace

SweepResult run_sweep(const SweepJob& job) {
  SweepResult result;
  try {
    SweepRunner(job, result).run();
  } catch (const std::bad_alloc&) {
    result.diagnostics.error(kNoLoc,
                             "out of memory: the sweep needs more memory than this machine has",
                             "lower -j, the image size or the samples per pixel");
    result.status = JobStatus::runtime_failure;
  } catch (const std::exception& e) {
    result.diagnostics.error(kNoLoc, e.what());
    result.status = JobStatus::runtime_failure;
  }
  return result;
}

}  // namespace glint::batch
