// The `lines { ... }` block, at top level (the scene default), in an object (its own keys
// over the default) and in a gltf entry and its overrides (gltf_block.cpp), and the per-mesh
// adjacency the edge lines classify.
#include <fmt/format.h>

#include "glint/core/line_width.h"
#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

LineKeys lines_block(const ast::Entry& block, BuildContext& cx) {
  LineKeys k;
  Values& val = cx.values;
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "silhouette") {
      k.silhouette = val.boolean(*v, "silhouette");
    } else if (e.key == "boundary") {
      k.boundary = val.boolean(*v, "boundary");
    } else if (e.key == "outline") {
      k.outline = val.boolean(*v, "outline");
    } else if (e.key == "crease") {
      if (v->kind == ast::ValueKind::identifier && v->text == "off") {
        k.crease_deg = std::optional<float>();
      } else if (v->kind == ast::ValueKind::identifier) {
        val.type_error(*v, "crease", "an angle or off", "e.g. crease 30deg, or crease off");
      } else if (auto a = val.angle_deg(*v, "crease")) {
        if (*a < 0.0 || *a > 180.0) {
          cx.diags.error(
              v->loc, fmt::format("\"crease\" must be in [0deg, 180deg], not {}deg", fmt_num(*a)),
              "the angle between the two faces' normals above which an edge is a "
              "crease");
        } else {
          k.crease_deg = std::optional<float>(float(*a));
        }
      }
    } else if (e.key == "width") {
      if (auto w = val.number_in(*v, "width", 0.0, double(kMaxLineWidth))) {
        if (*w == 0.0) {
          cx.diags.error(v->loc, "\"width\" must be above 0",
                         "turn the lines off with silhouette off, crease off, boundary off");
        } else {
          k.width = float(*w);
        }
      }
    } else if (e.key == "color") {
      k.color = val.rgb(*v, "color");
    }
  }
  r.finish();
  return k;
}

void overlay_lines(LineKeys& under, const LineKeys& over) {
  auto take = [](const auto& from, auto& to) {
    if (from) to = from;
  };
  take(over.silhouette, under.silhouette);
  take(over.boundary, under.boundary);
  take(over.outline, under.outline);
  take(over.crease_deg, under.crease_deg);
  take(over.width, under.width);
  take(over.color, under.color);
}

void resolve_lines(BuildContext& cx) {
  for (size_t i = 0; i < cx.scene.objects.size(); ++i) {
    auto own = cx.object_lines.find(i);
    if (!cx.default_lines && own == cx.object_lines.end()) continue;
    LineSettings s;
    for (const LineKeys* k : {cx.default_lines ? &*cx.default_lines : nullptr,
                              own != cx.object_lines.end() ? &own->second : nullptr}) {
      if (!k) continue;
      set(k->silhouette, s.silhouette);
      set(k->boundary, s.boundary);
      set(k->outline, s.outline);
      set(k->crease_deg, s.crease_deg);
      set(k->width, s.width);
      set(k->color, s.color);
    }
    Object& o = cx.scene.objects[i];
    o.lines = s;
    // Unmade meshes (glint check) are not rendered: no adjacency to build.
    if (!s.any_edges() || !o.mesh || !cx.options.make_meshes) continue;
    // Welded, so the hard edges of a cube (split vertices) have their two faces.
    std::shared_ptr<const geom::Adjacency>& adj = cx.adjacencies[o.mesh.get()];
    if (!adj) adj = std::make_shared<const geom::Adjacency>(geom::build_adjacency(*o.mesh, true));
    o.adjacency = adj;
  }
}

}  // namespace glint::scene
