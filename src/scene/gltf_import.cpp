// glTF records -> scene values. The rules are stated in gltf_import.h and format/SPEC.md
// ("glTF import"); this file only applies them. Meshes are shared: one geom::Mesh per
// distinct glTF primitive (and one mirrored copy when a mirroring node draws it), however
// many nodes draw it.
#include "glint/scene/gltf_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "glint/geom/normals.h"

namespace glint::scene {
namespace {

// An infinite glTF far plane becomes the distance to the farthest corner of the imported
// bounds times this, so the whole model stays in front of it.
constexpr float kFarMargin = 1.01f;
// ... and never less than this multiple of near (a camera inside a tiny model).
constexpr float kMinFarOverNear = 1000.0f;
// Far plane of a perspective camera with an infinite zfar and nothing imported to frame.
constexpr float kDefaultFar = 100.0f;

constexpr float kDegPerRad = float(180.0 / std::numbers::pi);

float degrees(float rad) {
  return rad * kDegPerRad;
}

// The mesh of one glTF geometry, in its own space. Normals from the file are normalised; a
// zero or missing one is replaced by the averaged face normals around its vertex.
geom::Mesh make_mesh(const io::GltfGeometry& g, const std::optional<float>& smooth_crease) {
  geom::Mesh mesh;
  mesh.positions = g.positions;
  mesh.colors.reserve(g.colors.size());
  for (const vec4& c : g.colors) mesh.colors.push_back(vec3(c));  // alpha ignored
  mesh.indices = g.indices;
  if (g.normals.empty()) {
    if (smooth_crease) {
      geom::compute_vertex_normals(mesh, geom::NormalWeighting::angle, *smooth_crease);
    } else {
      // Flat: a crease angle of 0 gives every corner its own face's normal (coplanar faces
      // around a vertex keep sharing it), which is glTF's flat shading.
      geom::compute_vertex_normals(mesh, geom::NormalWeighting::uniform, 0.0f);
    }
    return mesh;
  }
  mesh.normals.resize(g.normals.size());
  bool all_unit = true;
  for (size_t i = 0; i < g.normals.size(); ++i) {
    const float len = glm::length(g.normals[i]);
    if (len > 0.0f) {
      mesh.normals[i] = g.normals[i] / len;
    } else {
      all_unit = false;
    }
  }
  if (!all_unit) {
    geom::Mesh averaged = mesh;
    geom::compute_vertex_normals(averaged);
    for (size_t i = 0; i < g.normals.size(); ++i)
      if (!(glm::length(g.normals[i]) > 0.0f)) mesh.normals[i] = averaged.normals[i];
  }
  geom::compute_face_normals(mesh);
  return mesh;
}

// The same surface mirrored in x with its winding reversed: drawn with model × diag(-1,1,1)
// it covers the same points as the original under model, and its face normals (from its own
// winding) agree with its vertex normals.
geom::Mesh mirrored(const geom::Mesh& m) {
  geom::Mesh out = m;
  for (vec3& p : out.positions) p.x = -p.x;
  for (vec3& n : out.normals) n.x = -n.x;
  for (size_t t = 0; t + 2 < out.indices.size(); t += 3)
    std::swap(out.indices[t + 1], out.indices[t + 2]);
  geom::compute_face_normals(out);
  return out;
}

const mat4 kMirrorX = glm::scale(mat4(1.0f), vec3(-1.0f, 1.0f, 1.0f));

}  // namespace

Material gltf_default_material() {
  Material m;
  m.name = "default";
  return m;
}

Material gltf_material(const io::GltfMaterial& src, FileLoc loc) {
  Material m;
  m.name = src.name;
  const vec3 base = vec3(src.base_color);
  m.diffuse = base * (1.0f - src.metallic);
  m.ambient = m.diffuse;
  m.specular = glm::mix(vec3(kGltfDielectricSpecular), base, src.metallic);
  const float r2 = src.roughness * src.roughness;
  const float s = r2 > 0.0f ? 2.0f / (r2 * r2) - 2.0f : kGltfMaxShininess;
  m.shininess = vec3(std::clamp(s, kGltfMinShininess, kGltfMaxShininess));
  // An emissive texture usually masks most of the surface, and its factor is typically
  // [1 1 1]: the factor alone would make the whole object glow white.
  m.emission = src.emissive_textured ? vec3(0.0f) : src.emissive;
  m.loc = loc;
  return m;
}

float gltf_spot_exponent(float inner_cone, float outer_cone) {
  const double co = std::cos(double(outer_cone));
  const double ci = std::cos(double(inner_cone));
  const double cos_half = co + (ci - co) / std::numbers::sqrt2;
  // cos_half < 1 whenever inner < outer; at 1 (a zero-width cone) the exponent is unbounded.
  if (!(cos_half < 1.0)) return kGltfMaxSpotExponent;
  const double e = std::log(0.5) / std::log(cos_half);
  return float(std::clamp(e, 0.0, double(kGltfMaxSpotExponent)));
}

Light gltf_light(const io::GltfLight& src, const mat4& placement, float intensity_scale,
                 FileLoc loc) {
  Light l;
  l.name = src.name;
  l.loc = loc;
  const vec3 c = src.color * (src.intensity * intensity_scale);
  l.ambient = vec3(0.0f);
  l.diffuse = c;
  l.specular = c;
  l.position = vec3(placement * vec4(src.position, 1.0f));
  vec3 d = vec3(placement * vec4(src.direction, 0.0f));
  const float len = glm::length(d);
  l.direction = len > 0.0f ? d / len : src.direction;
  switch (src.type) {
    case io::GltfLightType::directional:
      l.type = LightType::directional;
      break;
    case io::GltfLightType::point:
    case io::GltfLightType::spot:
      l.type = src.type == io::GltfLightType::point ? LightType::point : LightType::spot;
      l.constant_attenuation = 0.0f;
      l.linear_attenuation = 0.0f;
      l.quadratic_attenuation = 1.0f;
      // KHR_lights_punctual: range is unaffected by the node's (and the entry's) scale.
      if (src.range > 0.0f) l.range = src.range;
      if (src.type == io::GltfLightType::spot) {
        l.cutoff_deg = degrees(src.outer_cone);
        l.exponent = gltf_spot_exponent(src.inner_cone, src.outer_cone);
      }
      break;
  }
  return l;
}

WorldBounds world_bounds(const std::vector<Object>& objects) {
  WorldBounds b;
  for (const Object& o : objects) {
    for (const vec3& p : o.mesh->positions) {
      const vec3 w = vec3(o.model * vec4(p, 1.0f));
      b.min = glm::min(b.min, w);
      b.max = glm::max(b.max, w);
    }
  }
  return b;
}

GltfImport import_gltf(const io::GltfModel& model, const GltfImportOptions& options, FileLoc loc,
                       Diagnostics& /*diags: the mapping has no warning of its own today*/) {
  GltfImport out;
  for (const io::GltfMaterial& m : model.materials) out.materials.push_back(gltf_material(m, loc));
  const Material fallback = [&] {
    Material m = gltf_default_material();
    m.loc = loc;
    return m;
  }();

  std::vector<std::shared_ptr<const geom::Mesh>> meshes(model.geometries.size());
  std::vector<std::shared_ptr<const geom::Mesh>> mirrors(model.geometries.size());
  for (const io::GltfInstance& inst : model.instances) {
    const io::GltfGeometry& g = model.geometries[inst.geometry];
    if (!meshes[inst.geometry]) {
      meshes[inst.geometry] =
          std::make_shared<const geom::Mesh>(make_mesh(g, options.smooth_crease_deg));
      ++out.mesh_count;
    }
    Object o;
    o.name = options.name_prefix.empty() ? inst.name : options.name_prefix + "/" + inst.name;
    o.model = options.placement * inst.world;
    o.mesh = meshes[inst.geometry];
    if (glm::determinant(mat3(o.model)) < 0.0f) {
      if (!mirrors[inst.geometry]) {
        mirrors[inst.geometry] = std::make_shared<const geom::Mesh>(mirrored(*o.mesh));
        ++out.mesh_count;
      }
      o.mesh = mirrors[inst.geometry];
      o.model = o.model * kMirrorX;
    }
    const bool double_sided =
        inst.material >= 0 && model.materials[size_t(inst.material)].double_sided;
    o.front = inst.material >= 0 ? out.materials[size_t(inst.material)] : fallback;
    if (double_sided) o.back = o.front;
    o.cull = double_sided ? CullMode::none : CullMode::back;
    o.shading = options.shading;
    o.normals = NormalsPolicy::normalize;
    o.loc = loc;
    out.objects.push_back(std::move(o));
    out.object_material.push_back(inst.material);
  }

  for (const io::GltfLight& l : model.lights) {
    out.lights.push_back(gltf_light(l, options.placement, options.light_intensity_scale, loc));
  }

  const WorldBounds bounds = world_bounds(out.objects);
  for (const io::GltfCamera& src : model.cameras) {
    const mat4 w = options.placement * src.world;
    Camera c;
    c.position = vec3(w * vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const vec3 forward = glm::normalize(vec3(w * vec4(0.0f, 0.0f, -1.0f, 0.0f)));
    c.look_at = c.position + forward;
    c.up = glm::normalize(vec3(w * vec4(0.0f, 1.0f, 0.0f, 0.0f)));
    c.near_plane = src.znear;
    if (src.perspective) {
      c.projection = Projection::perspective;
      c.fov_y_deg = degrees(src.yfov);
    } else {
      c.projection = Projection::orthographic;
      c.ortho_height = 2.0f * std::abs(src.ymag);
    }
    if (src.zfar > 0.0f) {
      c.far_plane = src.zfar;
    } else if (bounds.empty()) {
      c.far_plane = std::max(kDefaultFar, c.near_plane * kMinFarOverNear);
    } else {
      float far = 0.0f;
      for (int k = 0; k < 8; ++k) {
        const vec3 corner((k & 1) ? bounds.max.x : bounds.min.x,
                          (k & 2) ? bounds.max.y : bounds.min.y,
                          (k & 4) ? bounds.max.z : bounds.min.z);
        far = std::max(far, glm::length(corner - c.position));
      }
      c.far_plane = std::max(far * kFarMargin, c.near_plane * kMinFarOverNear);
    }
    out.cameras.push_back({src.name, c});
  }
  return out;
}

}  // namespace glint::scene
