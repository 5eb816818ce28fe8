// A glTF file rendered on its own (`glint render model.glb`): the scene a gltf entry would
// give, plus the camera and lights a scene file would have supplied. The rules are in
// load.h and format/SPEC.md ("A glTF file on its own").
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "glint/io/gltf.h"
#include "glint/scene/gltf_import.h"
#include "glint/scene/load.h"

namespace glint::scene {

namespace {

// The default view: fov 45° (the scene format's default), looking down at the bounds' centre
// from 30° above the horizon on the +z side (glTF's front is +z, its up +y).
constexpr float kViewFovDeg = 45.0f;
constexpr float kViewElevationDeg = 30.0f;
// Clip planes around the bounding sphere (radius r at distance d > r): near at half the gap
// to the sphere, far at twice the distance to its back, so nothing of the model is clipped.
constexpr float kNearGapFraction = 0.5f;
constexpr float kFarOverBack = 2.0f;
// Radius used for a model without extent (a single point), so the camera stays defined.
constexpr float kMinRadius = 1e-3f;

// The key/fill/back setup for a model without lights: directional, so that the model's size
// does not matter, fixed to the default view. Their sum with the 0.2 ambient stays under 1
// on every face of a white diffuse box, so untextured-white models (textures are ignored)
// keep their shading instead of clipping.
struct DefaultLight {
  const char* name;
  vec3 from;  // towards the light, world space
  float diffuse;
  float specular;
};
constexpr DefaultLight kDefaultLights[] = {
    {"key", {1.0f, 1.0f, 1.0f}, 0.6f, 0.6f},      // upper right, in front
    {"fill", {-1.0f, 0.25f, 0.5f}, 0.25f, 0.0f},  // left, low: lifts the key's shadow side
    {"back", {0.0f, 1.0f, -1.0f}, 0.25f, 0.25f},  // behind and above: lights the top and rim
};

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Camera framing_camera(const WorldBounds& b) {
  Camera c;
  if (b.empty()) return c;
  const vec3 centre = (b.min + b.max) * 0.5f;
  const float r = std::max(glm::length(b.max - b.min) * 0.5f, kMinRadius);
  const float d = r / std::sin(glm::radians(kViewFovDeg) * 0.5f);
  const float e = glm::radians(kViewElevationDeg);
  c.projection = Projection::perspective;
  c.fov_y_deg = kViewFovDeg;
  c.look_at = centre;
  c.position = centre + d * vec3(0.0f, std::sin(e), std::cos(e));
  c.up = vec3(0.0f, 1.0f, 0.0f);
  c.near_plane = (d - r) * kNearGapFraction;
  c.far_plane = (d + r) * kFarOverBack;
  return c;
}

// The scale that makes the brightest light give 1 at distance r (a directional one: 1).
float light_scale(const std::vector<io::GltfLight>& lights, float r) {
  float brightest = 0.0f;
  for (const io::GltfLight& l : lights) {
    const float peak = l.intensity * std::max({l.color.x, l.color.y, l.color.z});
    const float at_r = l.type == io::GltfLightType::directional ? peak : peak / (r * r);
    brightest = std::max(brightest, at_r);
  }
  return brightest > 0.0f ? 1.0f / brightest : 1.0f;
}

}  // namespace

bool is_gltf_path(const std::string& path) {
  const std::string l = lower(path);
  return ends_with(l, ".gltf") || ends_with(l, ".glb") || io::is_glb_file(path);
}

std::optional<Scene> load_gltf_scene(const std::string& path, const LoadOptions& options,
                                     Diagnostics& diags) {
  for (const ParamOverride& o : options.overrides) {
    diags.error(kNoLoc, fmt::format("--set {}: \"{}\" is a glTF file, which has no parameters",
                                    o.name, path));
  }
  if (!options.overrides.empty()) return std::nullopt;
  std::optional<io::GltfModel> model = io::load_gltf(path, {}, kNoLoc, diags);
  if (!model) return std::nullopt;
  GltfImportOptions import;
  import.shading = ShadingModel::phong;
  GltfImport imported = import_gltf(*model, import, kNoLoc, diags);
  if (diags.has_errors()) return std::nullopt;

  Scene s;
  s.source_path = path;
  const WorldBounds bounds = world_bounds(imported.objects);
  s.camera = framing_camera(bounds);
  uint64_t triangles = 0;
  for (const Object& o : imported.objects) triangles += o.mesh->triangle_count();
  if (triangles > kMaxFrameTriangles) {
    diags.error(kNoLoc, fmt::format("{}: {} triangles; a frame may have at most {}", path,
                                    triangles, kMaxFrameTriangles));
    return std::nullopt;
  }
  s.triangle_count = triangles;
  s.objects = std::move(imported.objects);
  if (imported.lights.empty()) {
    for (const DefaultLight& d : kDefaultLights) {
      Light l;
      l.name = d.name;
      l.type = LightType::directional;
      l.direction = -glm::normalize(d.from);
      l.ambient = vec3(0.0f);
      l.diffuse = vec3(d.diffuse);
      l.specular = vec3(d.specular);
      s.lights.push_back(l);
    }
  } else {
    const float r =
        bounds.empty() ? 1.0f : std::max(glm::length(bounds.max - bounds.min) * 0.5f, kMinRadius);
    const float k = light_scale(model->lights, r);
    for (Light& l : imported.lights) {
      l.diffuse *= k;
      l.specular *= k;
      s.lights.push_back(std::move(l));
    }
  }
  return s;
}

}  // namespace glint::scene
