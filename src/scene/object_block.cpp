// The `object NAME { ... }` block: its geometry, transforms, material and render state.
#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

bool is_transform(std::string_view key) {
  return key == "translate" || key == "rotate" || key == "scale" || key == "matrix";
}

namespace {

// `matrix [16 numbers]`, column-major as glLoadMatrixf takes it; nullopt after an error.
std::optional<mat4> matrix(const ast::Value& v, BuildContext& cx) {
  if (v.kind != ast::ValueKind::vector || v.elements.size() != 16) {
    cx.diags.error(
        v.loc,
        fmt::format(
            "\"matrix\" expects 16 numbers, found {}",
            v.kind == ast::ValueKind::vector ? fmt::format("{}", v.elements.size()) : describe(v)),
        "write the 4x4 matrix column by column, as glLoadMatrixf takes it");
    return std::nullopt;
  }
  float m[16];
  for (size_t i = 0; i < 16; ++i) {
    auto n = cx.values.number(v.elements[i], "matrix");
    if (!n) return std::nullopt;
    m[i] = float(*n);
  }
  if (m[3] != 0.0f || m[7] != 0.0f || m[11] != 0.0f || m[15] != 1.0f) {
    cx.diags.error(v.loc, "\"matrix\" must be affine: its bottom row must be 0 0 0 1",
                   "the elements are column-major, so elements 4, 8, 12 and 16 form the "
                   "bottom row");
    return std::nullopt;
  }
  const mat4 mm = glm::make_mat4(m);
  if (glm::determinant(mat3(mm)) == 0.0f) {
    cx.diags.error(v.loc, "\"matrix\" is singular", "its upper 3x3 part has no inverse");
    return std::nullopt;
  }
  return mm;
}

}  // namespace

void transform(const ast::Entry& e, EntryReader& r, mat4& model, BuildContext& cx) {
  Values& val = cx.values;
  auto v = r.value(e, 0);
  if (!v) return;
  if (e.key == "translate") {
    if (auto t = val.vector3(*v, "translate", false)) model = glm::translate(model, *t);
  } else if (e.key == "rotate") {
    auto a = val.angle_deg(*v, "rotate");
    auto axis_v = r.value(e, 1);
    if (!axis_v) return;
    auto axis = val.nonzero_direction(*axis_v, "rotate");
    if (a && axis) {
      // Radians in float, as glRotatef (and glref) compute them.
      model = glm::rotate(model, glm::radians(float(*a)), glm::normalize(*axis));
    }
  } else if (e.key == "scale") {
    auto s = val.vector3(*v, "scale", true, "[SX SY SZ]");
    if (!s) return;
    if ((*s).x == 0.0f || (*s).y == 0.0f || (*s).z == 0.0f) {
      cx.diags.error(v->loc, "\"scale\" must not be zero in any axis",
                     "a zero scale flattens the object and has no normal matrix");
      return;
    }
    model = glm::scale(model, *s);
  } else if (e.key == "matrix") {
    if (auto m = matrix(*v, cx)) model = model * *m;
  }
}

void build_object(const ast::Entry& block, BuildContext& cx) {
  if (block.malformed || block.values.empty()) return;
  Values& val = cx.values;
  Object o;
  o.loc = block.loc;
  if (const std::optional<ast::Value> name_v = cx.header_value(block, 0)) {
    if (auto name = val.name_value(*name_v, "object")) {
      o.name = *name + cx.name_scope;
      cx.claim_name(cx.object_names, o.name, name_v->loc, "object");
    }
  }
  const size_t errors_before = cx.diags.error_count();
  const ast::Entry* geometry = nullptr;
  const ast::Entry* sphere_normals = nullptr;
  std::optional<PendingMaterial> pending;
  std::optional<MaterialDef> inline_material;
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    if (is_geometry(e.key)) {
      r.use(e);
      if (geometry) {
        cx.diags.error(e.loc,
                       fmt::format("object \"{}\" has two geometries: \"{}\" and \"{}\"", o.name,
                                   geometry->key, e.key),
                       "an object has exactly one geometry; use two objects");
        cx.diags.note(geometry->loc, "first geometry given here");
      } else {
        geometry = &e;
      }
      continue;
    }
    if (e.key == "sphere_normals") {
      r.use(e);
      sphere_normals = &e;
      continue;
    }
    if (e.key == "material") {
      if (e.block) {
        r.use(e);
        MaterialDef def = material_block(e, o.name, cx);
        o.front = def.front;
        o.back = def.back;
        inline_material = std::move(def);
      } else if (auto v = r.value(e)) {
        if (auto n = val.name_value(*v, "material")) {
          pending = PendingMaterial{cx.scene.objects.size(), *n, v->loc, cx.name_scope};
        }
      }
      continue;
    }
    if (e.key == "lights") {
      if (auto v = r.value(e)) read_light_links(*v, cx.scene.objects.size(), cx);
      continue;
    }
    if (is_transform(e.key)) {
      transform(e, r, o.model, cx);
      continue;
    }
    if (e.key == "lines") {
      r.use(e);
      cx.object_lines[cx.scene.objects.size()] = lines_block(e, cx);
      continue;
    }
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "shading") {
      set(val.choice(*v, kShadingWords), o.shading);
    } else if (e.key == "cull") {
      set(val.choice(*v, kCullWords), o.cull);
    } else if (e.key == "normals") {
      set(val.choice(*v, kNormalsWords), o.normals);
    }
  }
  if (!geometry) {
    cx.diags.error(block.loc, fmt::format("object \"{}\" has no geometry", o.name),
                   "add one of: icosphere, uv_sphere, cube, plane, cylinder, cone, torus, "
                   "heightfield, mesh");
  }
  // Flat shading lights each triangle with its face normal: vertex normals play no part.
  const bool flat = o.shading == ShadingModel::flat;
  geom::SphereNormals sn = geom::SphereNormals::averaged;
  if (sphere_normals) {
    if (!geometry || geometry->key != "icosphere") {
      cx.diags.error(sphere_normals->loc, "\"sphere_normals\" applies only to icosphere");
    } else if (auto v = r.value(*sphere_normals)) {
      set(val.choice(*v, kSphereNormalsWords), sn);
      if (flat) {
        r.no_effect(*sphere_normals,
                    "\"sphere_normals\" has no effect with flat shading: it shapes vertex "
                    "normals, and flat shading uses face normals",
                    "remove it, or choose a smooth shading model (gouraud, phong, ...)");
      }
    }
  }
  r.finish();
  if (inline_material) {
    report_model_keys(*inline_material, std::span(&o.shading, 1),
                      fmt::format("the object is shaded {}", word_of(kShadingWords, o.shading)),
                      cx);
  }
  if (geometry && cx.diags.error_count() == errors_before) {
    o.mesh = build_geometry(*geometry, sn, flat, cx);
  }
  if (pending) cx.pending.push_back(*pending);
  cx.scene.objects.push_back(std::move(o));
}

}  // namespace glint::scene
