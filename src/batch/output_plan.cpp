#include "glint/batch/output_plan.h"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

namespace glint::batch {

namespace fs = std::filesystem;

std::vector<OutputPlan> plan_outputs(const std::string& scene_path, const OutputSettings& scene,
                                     const std::vector<RequestedOutput>& requested, int bit_depth,
                                     const ColorSettings& color, Diagnostics& diags) {
  // The names: -o as given, a directory gets the default name, no -o the output block.
  const std::string default_name = scene.path.empty()
                                       ? fs::path(scene_path).stem().string() + ".png"
                                       : fs::path(scene.path).filename().string();
  struct Named {
    std::string path;
    bool from_scene;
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
    names.push_back({o.is_directory ? (fs::path(o.path) / default_name).string() : o.path, false});
  }

  const bool cli_display = !color.display.empty();
  const bool cli_colorspace = !color.colorspace.empty();
  const int bits = bit_depth != 0 ? bit_depth : scene.bit_depth;
  const FileLoc bits_loc = bit_depth != 0 ? kNoLoc : scene.bit_depth_loc;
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
    const std::optional<io::PixelType> type = io::pixel_type_for_bits(n.path, bits);
    if (!type) {
      diags.error(bits_loc, fmt::format("cannot write {}-bit \"{}\"", bits, n.path),
                  "PNG and TIFF take 8 or 16 bits, JPEG 8, EXR 16 (half) or 32 (float)");
      continue;
    }
    plan.type = *type;
    plan.transform = display_transform;
    if (plan.format == io::ImageFormat::exr && !cli_display) {
      // EXR stays scene-linear unless a colour space (or, on the command line, a display
      // and view) is asked for explicitly.
      plan.transform = cli_colorspace
                           ? color::OutputTransform{color.colorspace, "", ""}
                           : color::OutputTransform{scene.colorspace, "", "", scene.colorspace_loc};
    }
    plan.linear = plan.format == io::ImageFormat::exr && plan.transform.colorspace.empty() &&
                  plan.transform.display.empty();
    if (plan.linear) plan.transform = {};
    plans.push_back(std::move(plan));
  }
  return plans;
}

}  // namespace glint::batch
