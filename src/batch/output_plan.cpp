#include "glint/batch/output_plan.h"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

namespace glint::batch {

namespace fs = std::filesystem;

RequestedOutput split_bit_depth(const std::string& arg) {
  RequestedOutput r;
  r.path = arg;
  const size_t colon = arg.rfind(':');
  if (colon == std::string::npos || colon == 0) return r;
  const std::string bits = arg.substr(colon + 1);
  if (bits.empty() || bits.size() > 2 ||
      bits.find_first_not_of("0123456789") != std::string::npos) {
    return r;
  }
  r.path = arg.substr(0, colon);
  r.bit_depth = std::stoi(bits);
  return r;
}

std::vector<OutputPlan> plan_outputs(const std::string& scene_path, const OutputSettings& scene,
                                     const std::vector<RequestedOutput>& requested, int bit_depth,
                                     const ColorSettings& color, Diagnostics& diags) {
  // The names: -o as given, a directory gets the default name, no -o the output block.
  // A scene from standard input ("<stdin>", batch/job.h) is named "stdin".
  const std::string stem =
      scene_path == kStdinSceneName ? std::string("stdin") : fs::path(scene_path).stem().string();
  const std::string default_name =
      scene.path.empty() ? stem + ".png" : fs::path(scene.path).filename().string();
  struct Named {
    std::string path;
    bool from_scene;
    int bit_depth = 0;  // the -o's own (FILE:BITS)
  };
  std::vector<Named> names;
  if (requested.empty()) {
    if (scene.path.empty()) {
      names.push_back({default_name, false});
    } else {
      names.push_back({(fs::path(scene_path).parent_path() / scene.path).string(), true});
    }
  }
  for (const RequestedOutput& o : requested) {
    names.push_back(
        {o.is_directory ? (fs::path(o.path) / default_name).string() : o.path, false, o.bit_depth});
  }

  const bool cli_display = !color.display.empty();
  const bool cli_colorspace = !color.colorspace.empty();
  color::OutputTransform display_transform;  // PNG, TIFF, JPEG
  if (cli_display || cli_colorspace) {
    display_transform = {color.colorspace, color.display, color.view};
  } else {
    display_transform = {scene.colorspace,     scene.display,     scene.view,
                         scene.colorspace_loc, scene.display_loc, scene.view_loc};
  }

  std::vector<OutputPlan> plans;
  for (const Named& n : names) {
    const FileLoc loc = n.from_scene ? scene.file_loc : kNoLoc;
    OutputPlan plan;
    plan.path = n.path;
    plan.loc = loc;
    plan.format = io::image_format(n.path);
    if (plan.format == io::ImageFormat::unknown) {
      diags.error(loc, fmt::format("cannot write \"{}\": unknown image format", n.path),
                  "use .png, .exr, .tif, .tiff, .jpg or .jpeg");
      continue;
    }
    // The -o's own depth, else --bit-depth, else the block's.
    const int bits = n.bit_depth != 0 ? n.bit_depth : bit_depth != 0 ? bit_depth : scene.bit_depth;
    const FileLoc bits_loc = n.bit_depth != 0 || bit_depth != 0 ? kNoLoc : scene.bit_depth_loc;
    const std::optional<io::PixelType> type = io::pixel_type_for_bits(n.path, bits);
    if (!type) {
      diags.error(bits_loc, fmt::format("cannot write {}-bit \"{}\"", bits, n.path),
                  "PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)");
      continue;
    }
    plan.type = *type;
    plan.transform = display_transform;
    if (plan.format == io::ImageFormat::exr) {
      // EXR stays scene-linear unless a colour space is asked for explicitly; a display and
      // view apply to the display-referred formats only, from the block or the command line
      // alike (the command line's names replace the block's, its colour space included).
      plan.transform = {display_transform.colorspace, "", "", display_transform.colorspace_loc};
    }
    plan.linear = plan.format == io::ImageFormat::exr && plan.transform.colorspace.empty() &&
                  plan.transform.display.empty();
    if (plan.linear) plan.transform = {};
    plans.push_back(std::move(plan));
  }
  return plans;
}

}  // namespace glint::batch
