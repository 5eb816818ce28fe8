#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "cli/commands.h"
#include "cli/scene_loading.h"
#include "glint/color/color_pipeline.h"
#include "glint/core/error.h"
#include "glint/core/version.h"
#include "glint/io/image_writer.h"
#include "glint/render/render.h"

namespace glint::cli {
namespace fs = std::filesystem;

namespace {

struct OutputPlan {
  std::string path;
  io::PixelType type;
  bool linear;  // EXR: written scene-linear (no display transform)
  std::optional<color::ColorPipeline::Processor> processor;
};

std::string lower_extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  for (char& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}

std::string params_text(const Scene& s) {
  std::string out;
  for (const auto& [name, value] : s.params) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{}={}", name, value);
  }
  return out;
}

int usage_error(const std::string& message, const std::string& hint = {}) {
  std::fprintf(stderr, "glint: error: %s\n", message.c_str());
  if (!hint.empty()) std::fprintf(stderr, "hint: %s\n", hint.c_str());
  return kExitScene;
}

}  // namespace

int run_render(const RenderArgs& args) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::vector<scene::ParamOverride> overrides;
  if (!parse_sets(args.sets, overrides)) return kExitScene;
  SourceManager sources;
  std::optional<Scene> scene = load_and_report(args.scene, overrides, sources);
  if (!scene) return kExitScene;
  const auto t_load = clock::now();

  render::RenderOptions options;
  options.threads = args.threads;
  options.debug_layers = args.debug_layers;
  if (!args.debug_light.empty()) {
    std::vector<std::string> names;
    for (size_t i = 0; i < scene->lights.size(); ++i) {
      if (scene->lights[i].name == args.debug_light) options.debug_light = int(i);
      names.push_back(scene->lights[i].name);
    }
    if (options.debug_light < 0) {
      const std::string close = closest_match(args.debug_light, names);
      return usage_error(
          fmt::format("--debug-light: the scene has no light named \"{}\"", args.debug_light),
          close.empty() ? std::string() : fmt::format("did you mean \"{}\"?", close));
    }
  }

  // Where the images go, decided (and validated) before any rendering work.
  const fs::path scene_dir = fs::path(args.scene).parent_path();
  const std::string stem = fs::path(args.scene).stem().string();
  std::string default_name = stem + ".png";
  if (!scene->output.path.empty()) default_name = fs::path(scene->output.path).filename().string();
  std::vector<std::string> paths;
  if (args.outputs.empty()) {
    paths.push_back(scene->output.path.empty() ? default_name
                                               : (scene_dir / scene->output.path).string());
  }
  for (const std::string& o : args.outputs) {
    const bool dir = (!o.empty() && (o.back() == '/')) || fs::is_directory(o);
    paths.push_back(dir ? (fs::path(o) / default_name).string() : o);
  }
  const int bits = args.bit_depth != 0 ? args.bit_depth : scene->output.bit_depth;

  color::ColorPipeline pipeline = [&] {
    const char* env = std::getenv("OCIO");
    return color::ColorPipeline::open(args.ocio, env ? env : "");
  }();
  // Names from the scene's output block are scene errors, reported at the block.
  if (args.display.empty() && args.colorspace.empty() &&
      !check_output_names(*scene, pipeline, sources))
    return kExitScene;
  const bool cli_display = !args.display.empty();
  const bool cli_colorspace = !args.colorspace.empty();
  color::OutputTransform display_transform;  // PNG/TIFF/JPEG
  if (cli_display || cli_colorspace) {
    display_transform = {args.colorspace, args.display, args.view};
  } else {
    display_transform = {scene->output.colorspace, scene->output.display, scene->output.view};
  }

  std::vector<OutputPlan> plans;
  for (const std::string& p : paths) {
    if (!io::is_supported_extension(p))
      return usage_error(fmt::format("cannot write \"{}\": unknown image format", p),
                         "use .png, .exr, .tif, .tiff, .jpg or .jpeg");
    // The directory must exist before the render starts, not after it has taken minutes.
    const fs::path dir = fs::path(p).parent_path();
    if (!dir.empty() && !fs::is_directory(dir)) {
      std::fprintf(stderr, "glint: error: cannot write \"%s\": no directory \"%s\"\n", p.c_str(),
                   dir.string().c_str());
      return kExitRuntime;
    }
    OutputPlan plan;
    plan.path = p;
    const auto type = io::pixel_type_for_bits(p, bits);
    if (!type)
      return usage_error(fmt::format("cannot write {}-bit \"{}\"", bits, p),
                         "PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)");
    plan.type = *type;
    const bool exr = lower_extension(p) == ".exr";
    // EXR stays scene-linear unless a colour space (or, on the command line, a display and
    // view) is asked for explicitly.
    color::OutputTransform t = display_transform;
    if (exr && !cli_display)
      t = {cli_colorspace ? args.colorspace : scene->output.colorspace, "", ""};
    plan.linear = exr && t.colorspace.empty() && t.display.empty();
    if (!plan.linear) {
      try {
        plan.processor.emplace(pipeline.processor(t));
      } catch (const Error& e) {
        return usage_error(e.what());
      }
    }
    plans.push_back(std::move(plan));
  }

  const auto t_setup = clock::now();
  render::RenderResult result = render::render(*scene, options);
  const auto t_render = clock::now();
  // Writing needs only the image: give the visibility and setup buffers back first.
  result.visible.reset();

  for (const OutputPlan& plan : plans) {
    io::WriteOptions w;
    w.type = plan.type;
    w.metadata = {{"glint:version", kVersion},
                  {"glint:scene", args.scene},
                  {"glint:params", params_text(*scene)},
                  {"glint:ocio_config", pipeline.describe()}};
    if (plan.linear) {
      w.metadata.push_back({"glint:colorspace", pipeline.linear_source()});
      io::write_image(plan.path, result.image, w);
    } else {
      FloatImage img = result.image;
      plan.processor->apply(img);  // R, G, B only: alpha and debug layers stay as rendered
      w.metadata.push_back({"glint:output_transform", plan.processor->label()});
      io::write_image(plan.path, img, w);
    }
    if (args.verbosity != Verbosity::quiet) std::printf("wrote %s\n", plan.path.c_str());
  }
  const auto t_write = clock::now();
  if (args.verbosity == Verbosity::verbose) {
    auto ms = [](auto a, auto b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    size_t tris = 0;
    for (const Object& o : scene->objects) tris += o.mesh->triangle_count();
    std::printf("scene %s: %dx%d, %d spp, %zu objects, %zu triangles, %zu lights\n",
                args.scene.c_str(), scene->image.width, scene->image.height, scene->image.samples,
                scene->objects.size(), tris, scene->lights.size());
    std::printf("time: load %.1f ms, colour setup %.1f ms, render %.1f ms, write %.1f ms\n",
                ms(t0, t_load), ms(t_load, t_setup), ms(t_setup, t_render), ms(t_render, t_write));
    std::printf("work: %zu triangles rasterized, %zu samples covered, %zu shaded\n",
                result.stats.triangles_rasterized, result.stats.covered_samples,
                result.stats.shaded);
    std::printf(
        "render stages: vertex %.1f ms, setup+binning %.1f ms, lighting %.1f ms, "
        "tiles %.1f ms\n",
        result.stats.vertex_ms, result.stats.setup_ms, result.stats.lighting_ms,
        result.stats.tiles_ms);
    const auto mib = [](size_t b) { return double(b) / (1024.0 * 1024.0); };
    const render::RenderStats& st = result.stats;
    std::printf(
        "frame buffers: geometry %.1f MiB, setup %.1f MiB, visibility %.1f MiB, "
        "shading %.1f MiB, image %.1f MiB\n",
        mib(st.geometry_bytes), mib(st.setup_bytes), mib(st.visibility_bytes),
        mib(st.shading_bytes), mib(st.image_bytes));
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("peak memory: %.1f MiB (whole process, image writing included)\n",
                double(usage.ru_maxrss) / 1024.0);
  }
  return kExitOk;
}

}  // namespace glint::cli
