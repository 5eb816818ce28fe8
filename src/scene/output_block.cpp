// The `output { ... }` block: file, colour settings and bit depth, each field with the
// location of its value (for the colour-name and write errors reported after the build).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "glint/io/image_writer.h"
#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

// False, with an error at `at`, when the output block's file is outside the scene's folder.
bool inside_scene_folder(const std::string& file, const ast::Value& at, BuildContext& cx) {
  const std::optional<std::string> outside = outside_scene_folder(file, cx.scene.source_path);
  if (!outside) return true;
  cx.diags.error(at.loc,
                 fmt::format("output file \"{}\" is outside the scene's folder (it resolves to "
                             "\"{}\")",
                             file, *outside),
                 "a scene writes only under its own folder; give --allow-outside to let it "
                 "write there, or use -o");
  return false;
}

}  // namespace

std::optional<std::string> outside_scene_folder(const std::string& file,
                                                const std::string& scene_path) {
  namespace fs = std::filesystem;
  // absolute() first: weakly_canonical leaves a relative path whose first part does not
  // exist relative.
  const auto resolve = [](const fs::path& p, std::error_code& ec) {
    const fs::path abs = fs::absolute(p, ec);
    return ec ? p : fs::weakly_canonical(abs, ec);
  };
  std::error_code ec;
  const fs::path dir = fs::path(scene_path).parent_path();
  const fs::path folder = resolve(dir.empty() ? fs::path(".") : dir, ec);
  const fs::path target = ec ? fs::path(file) : resolve(dir / fs::path(file), ec);
  const fs::path rel = ec ? fs::path("..") : target.lexically_relative(folder);
  const bool inside = !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
  if (inside) return std::nullopt;
  return (ec ? fs::path(file) : target).generic_string();
}

void build_output(const ast::Entry& block, BuildContext& cx) {
  OutputSettings& out = cx.scene.output;
  out.loc = block.loc;
  const ast::Entry* colorspace = nullptr;
  const ast::Entry* display = nullptr;
  const ast::Entry* view = nullptr;
  const ast::Entry* file = nullptr;
  std::optional<ast::Value> depth_v;
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "bit_depth") {
      depth_v = v;
      continue;
    }
    auto s = cx.values.string_value(*v, e.key);
    if (!s) continue;
    if (s->empty()) {
      cx.diags.error(v->loc, fmt::format("\"{}\" must not be empty", e.key));
      continue;
    }
    // An error, but the path is kept: the format checks below still apply to it.
    if (e.key == "file" && !cx.options.allow_outside) inside_scene_folder(*s, *v, cx);
    if (e.key == "file") file = &e, out.path = *s, out.file_loc = v->loc;
    if (e.key == "colorspace") colorspace = &e, out.colorspace = *s, out.colorspace_loc = v->loc;
    if (e.key == "display") display = &e, out.display = *s, out.display_loc = v->loc;
    if (e.key == "view") view = &e, out.view = *s, out.view_loc = v->loc;
  }
  r.finish();
  if (colorspace && (display || view)) {
    cx.diags.error((display ? display : view)->loc,
                   "\"colorspace\" and \"display\"/\"view\" are alternatives",
                   "give either colorspace, or display and view");
  } else if (display && !view) {
    cx.diags.error(display->loc, "\"display\" needs a \"view\"", "add view \"NAME\"");
  } else if (view && !display) {
    cx.diags.error(view->loc, "\"view\" needs a \"display\"", "add display \"NAME\"");
  }
  const std::string path = out.path.empty() ? "x.png" : out.path;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  const std::vector<int> depths = io::supported_bit_depths(path);
  if (depths.empty()) {
    cx.diags.error(file ? file->values[0].loc : block.loc,
                   fmt::format("unsupported output format \"{}\"", ext),
                   "glint writes .png, .tif, .exr and .jpg files");
    return;
  }
  if (depth_v) {
    auto d = cx.values.integer(*depth_v, "bit_depth", 1, 64);
    if (!d) return;
    if (std::find(depths.begin(), depths.end(), *d) == depths.end()) {
      std::string allowed;
      for (int x : depths) allowed += (allowed.empty() ? "" : " or ") + std::to_string(x);
      cx.diags.error(depth_v->loc,
                     fmt::format("\"bit_depth\" {} is not available for {} files", *d, ext),
                     fmt::format("{} files take bit_depth {}", ext, allowed));
      return;
    }
    out.bit_depth = *d;
    out.bit_depth_loc = depth_v->loc;
  }
}

}  // namespace glint::scene
