// The geometry of an object: the procedural shapes (through geom/, each tessellation stored
// once) and the inline `mesh { ... }` block. Heightfields are in heightfield.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "glint/geom/primitives.h"
#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

bool BuildContext::claim_triangles(const ast::Entry& g, uint64_t triangles) {
  if (reported_frame_budget) return false;
  frame_triangles += triangles;
  if (frame_triangles <= options.max_frame_triangles) return true;
  reported_frame_budget = true;
  diags.error(g.loc,
              fmt::format("with this object the scene has {} triangles; a frame may have at "
                          "most {}",
                          frame_triangles, options.max_frame_triangles),
              "use fewer or coarser objects, or raise the limit with --max-triangles N");
  return false;
}

namespace {

// False (with an error at `at`) when a procedural mesh of `triangles` is over the budget.
bool mesh_budget(const ast::Value& at, std::string_view key, uint64_t triangles,
                 Diagnostics& diags) {
  if (triangles <= kMaxMeshTriangles) return true;
  diags.error(at.loc,
              fmt::format("\"{}\" would make {} triangles; one mesh may have at most {}", key,
                          triangles, kMaxMeshTriangles),
              "use a coarser tessellation");
  return false;
}

// `indices [I J K ...]`; nullopt after an error.
std::optional<std::vector<uint32_t>> indices(const ast::Value& v, BuildContext& cx) {
  if (v.kind != ast::ValueKind::vector) {
    cx.values.type_error(v, "indices", "a vector of integers");
    return std::nullopt;
  }
  std::vector<uint32_t> idx;
  for (const ast::Value& el : v.elements) {
    auto i = cx.values.integer(el, "indices", 0, int(kMaxInlineMeshVertices) - 1);
    if (!i) return std::nullopt;
    idx.push_back(uint32_t(*i));
  }
  if (idx.empty() || idx.size() % 3 != 0) {
    cx.diags.error(v.loc,
                   fmt::format("\"indices\" must hold 3 per triangle, found {}", idx.size()));
    return std::nullopt;
  }
  return idx;
}

// Checks a mesh whose keys each read without error: indices in range, one normal per
// position and none zero (normalised here), no smoothing keys beside given normals.
bool consistent(const ast::Entry& g, const std::vector<vec3>& positions,
                const std::vector<uint32_t>& idx, std::optional<std::vector<vec3>>& normals,
                const ast::Entry* normals_e, const ast::Entry* smoothing_e, BuildContext& cx) {
  for (uint32_t i : idx) {
    if (i >= positions.size()) {
      cx.diags.error(g.loc,
                     fmt::format("mesh index {} is out of range: the mesh has {} "
                                 "positions",
                                 i, positions.size()),
                     "indices start at 0");
      return false;
    }
  }
  if (!normals) return true;
  if (normals->size() != positions.size()) {
    cx.diags.error(
        normals_e->loc,
        fmt::format("mesh has {} normals for {} positions", normals->size(), positions.size()),
        "give one normal per position, or leave normals out to compute them");
    return false;
  }
  if (smoothing_e) {
    cx.diags.error(smoothing_e->loc,
                   fmt::format("\"{}\" has no effect when normals are given", smoothing_e->key),
                   "remove it, or remove normals to have them computed");
    return false;
  }
  for (vec3& n : *normals) {
    if (glm::length(n) == 0.0f) {
      cx.diags.error(normals_e->loc, "mesh normals must not be zero vectors");
      return false;
    }
    n = glm::normalize(n);
  }
  return true;
}

std::shared_ptr<const geom::Mesh> build_mesh(const ast::Entry& g, bool flat, BuildContext& cx) {
  Values& val = cx.values;
  std::optional<std::vector<vec3>> positions, normals;
  std::optional<std::vector<uint32_t>> idx;
  geom::NormalWeighting weighting = geom::NormalWeighting::uniform;
  double crease = 180.0;
  const ast::Entry* normals_e = nullptr;
  const ast::Entry* smoothing_e = nullptr;
  bool ok = true;
  EntryReader r(g, cx);
  for (const ast::Entry& e : r.entries()) {
    auto v = r.value(e);
    if (!v) {
      ok = false;
      continue;
    }
    if (e.key == "positions") {
      positions = val.vec3_list(*v, "positions", kMaxInlineMeshVertices);
      ok = ok && positions.has_value();
    } else if (e.key == "normals") {
      normals_e = &e;
      normals = val.vec3_list(*v, "normals", kMaxInlineMeshVertices);
      ok = ok && normals.has_value();
    } else if (e.key == "indices") {
      idx = indices(*v, cx);
      ok = ok && idx.has_value();
    } else if (e.key == "weighting") {
      smoothing_e = &e;
      auto w = val.choice(*v, kWeightingWords);
      set(w, weighting);
      ok = ok && w.has_value();
    } else if (e.key == "crease") {
      smoothing_e = &e;
      auto a = val.angle_deg(*v, "crease");
      if (a && (*a < 0.0 || *a > 180.0)) {
        cx.diags.error(v->loc,
                       fmt::format("\"crease\" must be in [0deg, 180deg], found {}", v->text));
        a.reset();
      }
      if (a) crease = *a;
      ok = ok && a.has_value();
    }
  }
  r.finish();
  if (!positions && ok) {
    cx.diags.error(g.loc, "mesh has no positions", "add positions [[X Y Z] ...]");
    ok = false;
  }
  if (!idx && ok) {
    cx.diags.error(g.loc, "mesh has no indices", "add indices [I J K ...], 3 per triangle");
    ok = false;
  }
  if (!ok || !consistent(g, *positions, *idx, normals, normals_e, smoothing_e, cx)) return nullptr;
  if (!cx.claim_triangles(g, idx->size() / 3)) return nullptr;
  if (flat) {
    // Flat shading lights each triangle with its face normal.
    for (const ast::Entry* e : {normals_e, smoothing_e}) {
      if (!e) continue;
      r.no_effect(*e,
                  fmt::format("\"{}\" has no effect with flat shading: flat shading uses face "
                              "normals, not vertex normals",
                              e->key),
                  "remove it, or choose a smooth shading model (gouraud, phong, ...)");
    }
  }
  if (!cx.options.make_meshes) return cx.unmade();
  return std::make_shared<const geom::Mesh>(geom::triangle_mesh(
      std::move(*positions), std::move(*idx), normals ? std::move(*normals) : std::vector<vec3>{},
      weighting, float(crease)));
}

}  // namespace

bool is_geometry(std::string_view key) {
  static constexpr std::string_view kKeys[] = {"icosphere", "uv_sphere",   "cube",
                                               "plane",     "cylinder",    "cone",
                                               "torus",     "heightfield", "mesh"};
  return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
}

std::shared_ptr<const geom::Mesh> build_geometry(const ast::Entry& g, geom::SphereNormals sn,
                                                 bool flat, BuildContext& cx) {
  using namespace geom;
  if (g.key == "heightfield") return build_heightfield(g, cx);
  if (g.key == "mesh") return build_mesh(g, flat, cx);
  Values& val = cx.values;
  const std::optional<ast::Value> header = cx.header_value(g, 0);
  if (!header) return nullptr;
  const ast::Value& v = *header;
  if (g.key == "icosphere") {
    auto n = val.integer(v, "icosphere", 0, kMaxIcosphereSubdiv);
    if (!n || !cx.claim_triangles(g, uint64_t(20) << (2 * *n))) return nullptr;
    return cx.cached(fmt::format("icosphere {} {}", *n, int(sn)),
                     [&] { return icosphere(*n, sn); });
  }
  if (g.key == "plane" || g.key == "cube") {
    auto n = val.integer(v, g.key, 1, kMaxGridSubdiv);
    if (!n) return nullptr;
    const bool is_plane = g.key == "plane";
    const uint64_t triangles = uint64_t(is_plane ? 2 : 12) * uint64_t(*n) * uint64_t(*n);
    if (!mesh_budget(v, g.key, triangles, cx.diags) || !cx.claim_triangles(g, triangles))
      return nullptr;
    return cx.cached(fmt::format("{} {}", g.key, *n),
                     [&] { return is_plane ? plane(*n) : cube(*n); });
  }
  if (g.key == "cylinder" || g.key == "cone") {
    auto n = val.integer(v, g.key, 3, kMaxRadialSegments);
    const bool is_cylinder = g.key == "cylinder";
    // A cylinder: a band of 2 per segment and two caps; a cone: its side and one cap.
    if (!n || !cx.claim_triangles(g, uint64_t(is_cylinder ? 4 : 2) * uint64_t(*n))) return nullptr;
    return cx.cached(fmt::format("{} {}", g.key, *n),
                     [&] { return is_cylinder ? cylinder(*n) : cone(*n); });
  }
  if (g.key == "uv_sphere") {
    if (v.kind != ast::ValueKind::vector || v.elements.size() != 2) {
      val.type_error(v, "uv_sphere", "[SEGMENTS RINGS]");
      return nullptr;
    }
    auto s = val.integer(v.elements[0], "uv_sphere", 3, kMaxRadialSegments);
    auto rings = val.integer(v.elements[1], "uv_sphere", 2, kMaxRadialSegments);
    if (!s || !rings || !mesh_budget(v, "uv_sphere", 2 * uint64_t(*s) * uint64_t(*rings), cx.diags))
      return nullptr;
    // Two fans of `s` at the poles and rings - 2 bands of 2 per segment between them.
    if (!cx.claim_triangles(g, 2 * uint64_t(*s) * uint64_t(*rings - 1))) return nullptr;
    return cx.cached(fmt::format("uv_sphere {} {}", *s, *rings),
                     [&] { return uv_sphere(*s, *rings); });
  }
  if (g.key == "torus") {
    if (v.kind != ast::ValueKind::vector || v.elements.size() != 4) {
      val.type_error(v, "torus", "[MAJOR_SEGMENTS MINOR_SEGMENTS MAJOR_RADIUS MINOR_RADIUS]");
      return nullptr;
    }
    auto ms = val.integer(v.elements[0], "torus", 3, kMaxRadialSegments);
    auto ns = val.integer(v.elements[1], "torus", 3, kMaxRadialSegments);
    auto mr = val.positive(v.elements[2], "torus");
    auto nr = val.positive(v.elements[3], "torus");
    if (!ms || !ns || !mr || !nr ||
        !mesh_budget(v, "torus", 2 * uint64_t(*ms) * uint64_t(*ns), cx.diags) ||
        !cx.claim_triangles(g, 2 * uint64_t(*ms) * uint64_t(*ns)))
      return nullptr;
    return cx.cached(fmt::format("torus {} {} {} {}", *ms, *ns, *mr, *nr),
                     [&] { return torus(*ms, *ns, float(*mr), float(*nr)); });
  }
  return nullptr;
}

}  // namespace glint::scene
