// The `heightfield { ... }` geometry: an expression in x and z on an N x N grid, or an image
// of heights (read through io/, channel 0 only) with one vertex per pixel.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "glint/io/image_reader.h"
#include "glint/scene/expression.h"
#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

std::shared_ptr<const geom::Mesh> expression_heightfield(const ast::Entry& g, const ast::Value& v,
                                                         int n, BuildContext& cx) {
  std::vector<ExpressionError> errors;
  std::optional<Expression> expr = Expression::parse(v.text, errors);
  for (const ExpressionError& e : errors) {
    cx.diags.error(string_loc(v, e.offset, e.length), e.message, e.hint);
  }
  if (!expr) return nullptr;
  const std::string key = fmt::format("heightfield {} {}", n, v.text);
  if (!cx.claim_triangles(g, 2 * uint64_t(n) * uint64_t(n))) return nullptr;
  if (auto it = cx.meshes.find(key); it != cx.meshes.end()) return it->second;
  // The evaluation budget, checked before the first vertex: every vertex runs every node.
  const uint64_t vertices = uint64_t(n + 1) * uint64_t(n + 1);
  const uint64_t work = uint64_t(expr->node_count()) * vertices;
  if (work > cx.options.max_expression_work -
                 std::min(cx.expression_work, cx.options.max_expression_work)) {
    cx.diags.error(
        v.loc,
        fmt::format("height expression of {} nodes at {} vertices is {} "
                    "evaluations{}; the limit is {}",
                    expr->node_count(), vertices, work,
                    cx.expression_work > 0 ? fmt::format(" ({} with the heightfields before it)",
                                                         cx.expression_work + work)
                                           : "",
                    cx.options.max_expression_work),
        "use a smaller subdiv or a shorter expression, or raise the limit with "
        "--max-expression-work N");
    return nullptr;
  }
  cx.expression_work += work;
  std::optional<std::pair<float, float>> bad_at;  // the first vertex without a finite height
  double bad_value = 0.0;
  const auto height = [&](float x, float z) {
    const double y = expr->evaluate(x, z);
    if (std::isfinite(float(y))) return float(y);
    if (!bad_at) bad_at.emplace(x, z), bad_value = y;
    return 0.0f;
  };
  // Unmade, the heights are still evaluated at the same vertices, for the same errors.
  geom::Mesh mesh;
  if (cx.options.make_meshes) {
    mesh = geom::heightfield(n, height);
  } else {
    geom::heightfield_grid(n, [&](float x, float z) { height(x, z); });
  }
  if (bad_at) {
    cx.diags.error(v.loc,
                   fmt::format("height expression is {} at x = {}, z = {}",
                               std::isnan(bad_value)      ? "not a number"
                               : std::isfinite(bad_value) ? fmt::format("too large for a float "
                                                                        "({})",
                                                                        bad_value)
                               : bad_value > 0            ? "infinite (+inf)"
                                                          : "infinite (-inf)",
                               bad_at->first, bad_at->second),
                   "every grid vertex needs a finite height (watch log, sqrt, asin, acos of "
                   "values out of their domain, and division by zero)");
    return nullptr;
  }
  if (!cx.options.make_meshes) return cx.unmade();
  auto mesh_ptr = std::make_shared<const geom::Mesh>(std::move(mesh));
  cx.meshes.emplace(key, mesh_ptr);
  return mesh_ptr;
}

std::shared_ptr<const geom::Mesh> image_heightfield(const ast::Entry& g, const ast::Value& v,
                                                    double scale, BuildContext& cx) {
  namespace fs = std::filesystem;
  const fs::path written(v.text);
  const fs::path full = written.is_absolute()
                            ? written
                            : fs::path(cx.sources.name(v.loc.file)).parent_path() / written;
  const io::ImageSource src{full.lexically_normal().generic_string(), v.loc, "heightfield image",
                            "image paths are relative to the scene file"};
  const std::string& path = src.path;
  const std::string key = fmt::format("heightfield image {} {}", path, scale);
  if (auto it = cx.meshes.find(key); it != cx.meshes.end()) {
    return cx.claim_triangles(g, it->second->triangle_count()) ? it->second : nullptr;
  }
  const std::optional<io::ImageFileInfo> info = io::read_image_info(src, cx.diags);
  if (!info) return nullptr;
  if (info->width < 2 || info->height < 2 || info->width > kMaxHeightfieldImageSize ||
      info->height > kMaxHeightfieldImageSize) {
    cx.diags.error(v.loc,
                   fmt::format("heightfield image \"{}\" is {}x{} pixels; it must be between "
                               "2x2 and {}x{}",
                               path, info->width, info->height, kMaxHeightfieldImageSize,
                               kMaxHeightfieldImageSize),
                   "one pixel is one grid vertex");
    return nullptr;
  }
  // Counted from the header, before a pixel is read.
  if (!cx.claim_triangles(g, 2 * uint64_t(info->width - 1) * uint64_t(info->height - 1))) {
    return nullptr;
  }
  // Channel 0 only: R of an RGB(A) file, the grey value of a greyscale one.
  const std::optional<FloatImage> img = io::read_image(src, 1, cx.diags);
  if (!img) return nullptr;
  if (img->channels() < 1 || img->width < 2 || img->height < 2) {
    cx.diags.error(v.loc, fmt::format("heightfield image \"{}\" has no pixels", path));
    return nullptr;
  }
  std::vector<float> heights(size_t(img->width) * size_t(img->height));
  for (int row = 0; row < img->height; ++row) {
    for (int col = 0; col < img->width; ++col) {
      const float h = float(double(img->pixel(col, row)[0]) * scale);
      if (!std::isfinite(h)) {
        cx.diags.error(v.loc, fmt::format("heightfield image \"{}\" has a non-finite height at "
                                          "pixel ({}, {})",
                                          path, col, row));
        return nullptr;
      }
      heights[size_t(row) * size_t(img->width) + size_t(col)] = h;
    }
  }
  if (!cx.options.make_meshes) return cx.unmade();
  auto mesh =
      std::make_shared<const geom::Mesh>(geom::heightfield(heights, img->width, img->height));
  cx.meshes.emplace(key, mesh);
  return mesh;
}

}  // namespace

std::shared_ptr<const geom::Mesh> build_heightfield(const ast::Entry& g, BuildContext& cx) {
  Values& val = cx.values;
  const ast::Entry* height_e = nullptr;
  const ast::Entry* image_e = nullptr;
  const ast::Entry* subdiv_e = nullptr;
  const ast::Entry* scale_e = nullptr;
  std::optional<ast::Value> height_v, image_v;
  std::optional<int> subdiv;
  double scale = 1.0;
  bool ok = true;
  EntryReader r(g, cx);
  for (const ast::Entry& e : r.entries()) {
    auto v = r.value(e);
    if (!v) {
      ok = false;
      continue;
    }
    if (e.key == "subdiv") {
      subdiv_e = &e;
      subdiv = val.integer(*v, "subdiv", 1, geom::kMaxGridSubdiv);
      ok = ok && subdiv.has_value();
    } else if (e.key == "scale") {
      scale_e = &e;
      auto n = val.number(*v, "scale");
      ok = ok && n.has_value();
      if (n) scale = *n;
    } else if (e.key == "height" || e.key == "image") {
      const bool is_height = e.key == "height";
      (is_height ? height_e : image_e) = &e;
      auto s = val.string_value(*v, e.key);
      if (s && s->empty()) {
        cx.diags.error(v->loc, fmt::format("\"{}\" must not be empty", e.key),
                       is_height ? "write a formula in x and z, e.g. \"0.2*sin(3*x)\""
                                 : "give the path of an image file");
        s.reset();
      }
      ok = ok && s.has_value();
      (is_height ? height_v : image_v) = v;
    }
  }
  r.finish();
  if (height_e && image_e) {
    const ast::Entry* second =
        height_e->loc.line > image_e->loc.line || (height_e->loc.line == image_e->loc.line &&
                                                   height_e->loc.column > image_e->loc.column)
            ? height_e
            : image_e;
    const ast::Entry* first = second == height_e ? image_e : height_e;
    cx.diags.error(second->loc, "heightfield has both \"height\" and \"image\"",
                   "give one: an expression in x and z, or an image of heights");
    cx.diags.note(first->loc, fmt::format("\"{}\" given here", first->key));
    return nullptr;
  }
  if (!height_e && !image_e) {
    if (ok) {
      cx.diags.error(g.loc, "heightfield has no height or image",
                     "add height \"EXPRESSION in x and z\" with subdiv N, or image \"PATH\"");
    }
    return nullptr;
  }
  if (image_e) {
    if (subdiv_e) {
      cx.diags.error(subdiv_e->loc, "\"subdiv\" does not apply to image heightfields",
                     "the grid is the image's: one vertex per pixel");
      ok = false;
    }
    if (!ok) return nullptr;
    return image_heightfield(g, *image_v, scale, cx);
  }
  if (scale_e) {
    cx.diags.error(scale_e->loc, "\"scale\" applies only to image heightfields",
                   "multiply the expression instead: height \"0.5*(...)\"");
    ok = false;
  }
  if (!subdiv_e) {
    if (ok) {
      cx.diags.error(g.loc, "heightfield has no subdiv", "add subdiv N (the grid is N x N)");
    }
    return nullptr;
  }
  if (!ok) return nullptr;
  return expression_heightfield(g, *height_v, *subdiv, cx);
}

}  // namespace glint::scene
