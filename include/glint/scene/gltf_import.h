// Maps a loaded glTF model (io/gltf.h records) to glint's scene values: one Object per drawn
// mesh primitive, sharing one geom::Mesh per distinct primitive; Materials from the PBR
// factors; Lights from KHR_lights_punctual; Cameras from the file's cameras. Each mapping
// rule is documented here and in format/SPEC.md, "glTF import". Does not read files (io/
// does) or parse scene text; the scene-file entry that places a glTF file calls this.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/io/gltf.h"
#include "glint/scene/scene.h"

namespace glint::scene {

// GL's limits, which the imported values are clamped to (GL_SHININESS, GL_SPOT_EXPONENT).
inline constexpr float kGltfMaxShininess = 128.0f;
// Shininess floor: GL's exponent 0 makes the highlight a constant k_s wherever n.l > 0, which
// turns rough metals into flat discs; (n.h)^1 keeps a falloff.
inline constexpr float kGltfMinShininess = 1.0f;
inline constexpr float kGltfMaxSpotExponent = 128.0f;
// glTF's dielectric reflectance at normal incidence (glTF 2.0 Appendix B, F0 = 0.04).
inline constexpr float kGltfDielectricSpecular = 0.04f;

struct GltfImportOptions {
  // Object names are "<prefix>/<node segment>/<primitive>" ("truck/Wheels.001/0"); empty:
  // "<node segment>/<primitive>".
  std::string name_prefix;
  mat4 placement{1.0f};  // the entry's transform, applied after the node hierarchy
  // Primitives without NORMAL: nullopt gives flat normals (glTF 2.0 §3.7.2.1); a value
  // averages face normals (angle-weighted) with this crease angle, in degrees.
  std::optional<float> smooth_crease_deg;
  ShadingModel shading = ShadingModel::gouraud;
  // Light colour = glTF color × intensity × this (see light mapping below).
  float light_intensity_scale = 1.0f;
};

struct GltfCameraImport {
  std::string name;
  Camera camera;
};

struct GltfImport {
  std::vector<Object> objects;       // in the model's instance order
  std::vector<int> object_material;  // per object: its glTF material index, -1 for none
  std::vector<Material> materials;   // one per glTF material, index-aligned (for overrides)
  std::vector<Light> lights;
  std::vector<GltfCameraImport> cameras;
  // Distinct meshes created: one per distinct primitive, plus one mirrored copy for each
  // primitive that some instance draws with a negative determinant.
  size_t mesh_count = 0;
};

// The material of a primitive that names none (glTF's default is a white rough metal, which a
// Phong model renders black): glint's own default Material, named "default".
Material gltf_default_material();

// PBR metallic-roughness -> GL material (the rule, per channel):
//   diffuse   k_d = baseColor.rgb × (1 - metallic)        (metals have no diffuse term)
//   ambient   k_a = k_d                                    (ambient light is reflected diffusely)
//   specular  k_s = mix(0.04, baseColor.rgb, metallic)     (F0: 0.04 dielectric, base colour metal)
//   shininess s   = clamp(2 / roughness^4 - 2, 1, 128), 128 at roughness 0
//                   (Blinn-Phong exponent of the GGX/Trowbridge-Reitz lobe with α = roughness²;
//                   at least 1, see kGltfMinShininess)
//   emission      = emissiveFactor (× KHR_materials_emissive_strength); 0 when an
//                   emissiveTexture is given (the factor only scales the unread texture)
// baseColor alpha, textures and material extensions are ignored.
Material gltf_material(const io::GltfMaterial& m, FileLoc loc);

// Spot exponent matching glTF's smooth cone at half power: glTF's falloff is 0.5 at
// cos θh = cos o + (cos i - cos o) / √2; GL's cos^e is 0.5 there when e = ln 0.5 / ln cos θh.
// Clamped to kGltfMaxSpotExponent. Radians in.
float gltf_spot_exponent(float inner_cone, float outer_cone);

// KHR_lights_punctual -> GL light:
//   diffuse = specular = color × intensity × scale, ambient 0;
//   point and spot: attenuation [0 0 1] (glTF's inverse square, singular at d = 0);
//   spot: cutoff = outerConeAngle in degrees, exponent = gltf_spot_exponent;
//   directional: direction = the node's -Z in world space (where the light travels).
//   point and spot: range (when the file gives one) = Light::range, unscaled by the node's
//   or the entry's transform, as KHR_lights_punctual says; directional lights have none.
Light gltf_light(const io::GltfLight& l, const mat4& placement, float intensity_scale, FileLoc loc);

// Builds everything. Objects: model = placement × node world; a negative determinant
// (a mirroring node) draws a mirrored copy of the mesh (x negated, winding reversed) with
// model × diag(-1, 1, 1), so that front faces face outward and the mesh's face normals
// still follow its winding. NORMAL is normalised; missing normals as in the options.
// doubleSided: cull none and the same material on the back; otherwise back faces are culled
// (glTF 2.0 §3.9.6). COLOR_0 becomes the mesh's vertex colours (RGB; alpha ignored), which
// replace the material's ambient and diffuse at each vertex (geom::Mesh::colors).
GltfImport import_gltf(const io::GltfModel& model, const GltfImportOptions& options, FileLoc loc,
                       Diagnostics& diags);

// The pattern rule of a gltf entry's `override "GLOB"` and `override_material "GLOB"`: the
// whole of `name` must match; `*` matches any run of characters (`/` included), `?` any one;
// everything else matches itself, case-sensitively.
bool gltf_name_matches(std::string_view glob, std::string_view name);

// Axis-aligned world bounds of objects' vertices (model applied); min > max when empty.
struct WorldBounds {
  vec3 min{std::numeric_limits<float>::infinity()};
  vec3 max{-std::numeric_limits<float>::infinity()};
  bool empty() const { return !(min.x <= max.x); }
};
WorldBounds world_bounds(const std::vector<Object>& objects);

}  // namespace glint::scene
