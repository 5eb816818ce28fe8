// The immutable scene the renderer consumes: plain value types in world space, produced by
// scene::build from the AST (and glTF). Not a scene graph; holds no parser state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/file_loc.h"
#include "glint/core/math.h"
#include "glint/geom/adjacency.h"
#include "glint/geom/mesh.h"

namespace glint {

enum class ShadingModel {
  flat,            // GL_FLAT with face normals, lit at the triangle's last vertex
  flat_provoking,  // GL_FLAT on a smooth mesh: the last vertex's own lit colour
  gouraud,         // per-vertex GL lighting, colours interpolated perspective-correctly
  phong,           // per-sample lighting, reflection-vector specular (r.v)^s
  blinn_phong,     // per-sample lighting, half-vector specular (n.h)^s (GL's term)
  gooch,           // per-sample cool-to-warm tones (Gooch et al. 1998) + Phong highlight
  cel,             // per-sample diffuse quantised into bands or a palette, thresholded highlight
};

enum class LightType { point, directional, spot };
enum class NormalsPolicy { normalize, rescale, none };  // GL_NORMALIZE / GL_RESCALE_NORMAL / off
enum class CullMode { none, back, front };
enum class Projection { perspective, orthographic };

// Cutoff value meaning "no cone" (GL's GL_SPOT_CUTOFF 180).
inline constexpr float kNoSpotCutoffDeg = 180.0f;
// Range value meaning "no range window" (GL's lights reach everywhere).
inline constexpr float kNoLightRange = std::numeric_limits<float>::infinity();

struct Light {
  std::string name;
  LightType type = LightType::point;
  vec3 position{0.0f};  // world space (point, spot)
  // World space: the travel direction (directional), the cone axis (spot).
  vec3 direction{0.0f, 0.0f, -1.0f};
  vec3 ambient{0.0f};
  vec3 diffuse{1.0f};
  vec3 specular{1.0f};
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;
  float cutoff_deg = kNoSpotCutoffDeg;  // [0, 90] or 180
  float exponent = 0.0f;                // spot exponent, >= 0
  // Point and spot: beyond this distance the light adds nothing; below it the attenuation is
  // scaled by KHR_lights_punctual's window clamp(1 - (d/range)^4, 0, 1)^2. > 0; infinite: none.
  float range = kNoLightRange;
  FileLoc loc = kNoLoc;
};

// Gooch shading's two tones (shading gooch): warm faces the light, cool faces away.
struct GoochTones {
  vec3 cool{0.0f};
  vec3 warm{0.0f};
};

// Gooch shading's paper form (Gooch et al. 1998): k_cool = (0, 0, b) + alpha·k_d,
// k_warm = (y, y, 0) + beta·k_d, k_d the material's diffuse (shade::gooch_tones).
struct GoochPaper {
  float blue = 0.4f, yellow = 0.4f, alpha = 0.2f, beta = 0.6f;
};

// Cel shading's ramp (shading cel): `bands` equal bands, or, when `thresholds` is not empty,
// ascending thresholds on the diffuse intensity with one more palette colour than thresholds.
struct CelRamp {
  int bands = 3;
  std::vector<float> thresholds;
  std::vector<vec3> palette;
};

struct Material {
  std::string name;
  vec3 ambient{0.2f};
  vec3 diffuse{0.8f};
  vec3 specular{0.0f};
  vec3 emission{0.0f};
  vec3 shininess{0.0f};  // per RGB channel; a single number fills all three
  // gooch: the tones (`warm`, `cool`); unset = the paper's form from `diffuse` with
  // `gooch_paper`'s constants (shade::gooch_tones).
  std::optional<GoochTones> gooch;
  GoochPaper gooch_paper;
  CelRamp cel;  // cel
  FileLoc loc = kNoLoc;
};

// An object's edge lines (`lines { ... }`, render/lines_pass.h): which edges are drawn, and how.
struct LineSettings {
  bool silhouette = true;
  std::optional<float> crease_deg;  // crease where face normals differ by more; nullopt: off
  bool boundary = true;
  float width = 1.0f;    // pixels
  vec3 color{0.0f};      // scene-linear
  bool outline = false;  // image-space outline (raster/outline.h), for meshes without adjacency

  bool any_edges() const { return silhouette || crease_deg.has_value() || boundary; }
};

struct Object {
  std::string name;
  std::shared_ptr<const geom::Mesh> mesh;
  mat4 model{1.0f};  // object -> world
  Material front;
  std::optional<Material> back;  // used for back faces when the light model is two-sided
  ShadingModel shading = ShadingModel::gouraud;
  NormalsPolicy normals = NormalsPolicy::normalize;
  CullMode cull = CullMode::none;
  // Edge lines; nullopt: none. The adjacency (welded by position) is set when lines draws
  // mesh edges, built once per mesh and shared by the objects that share the mesh.
  std::optional<LineSettings> lines;
  std::shared_ptr<const geom::Adjacency> adjacency;
  // Light linking (`lights [key fill]`): indices into Scene::lights of the lights that light
  // this object, in ascending order; nullopt (the default) means every light. The light
  // model's ambient and the material's emission do not depend on it.
  std::optional<std::vector<uint32_t>> lights;
  FileLoc loc = kNoLoc;
};

struct Camera {
  Projection projection = Projection::perspective;
  vec3 position{0.0f, 0.0f, 5.0f};
  vec3 look_at{0.0f};
  vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_deg = 45.0f;    // perspective: vertical field of view
  float ortho_height = 2.0f;  // orthographic: view height in world units
  float near_plane = 0.1f;
  float far_plane = 100.0f;
};

struct ImageSettings {
  int width = 640;
  int height = 480;
  int samples = 1;  // per pixel: 1, 4 or 16
  vec3 background{0.0f};
  // `background none`: the background is transparent (colour 0, alpha 0), so every pixel's
  // alpha is its covered fraction and its colour premultiplied by it.
  bool transparent = false;
};

struct LightModel {
  vec3 ambient{0.2f};  // GL_LIGHT_MODEL_AMBIENT
  bool two_sided = false;
  bool local_viewer = false;
  bool clamp = true;  // clamp lit colours to [0,1] as GL does; off keeps HDR values
};

struct OutputSettings {
  std::string path;        // empty: the CLI picks SCENE.png; relative to the scene file
  std::string colorspace;  // OCIO colour space for the output, or empty
  std::string display;     // OCIO display (with view), or empty
  std::string view;
  int bit_depth = 0;  // 0 = the format's default (8 for PNG/JPEG/TIFF, 16 (half) for EXR)
  FileLoc loc = kNoLoc;
  FileLoc file_loc = kNoLoc, colorspace_loc = kNoLoc, display_loc = kNoLoc, view_loc = kNoLoc,
          bit_depth_loc = kNoLoc;  // each field's value
};

// A string of a `sweep { ... }` block (scene/sweep_block.h) and where it is spelled.
struct SweepText {
  std::string text;               // the string's contents, escapes resolved
  FileLoc loc = kNoLoc;           // the whole string value, quotes included
  FileLoc text_loc = kNoLoc;      // its first byte after the opening quote
  std::vector<uint32_t> escapes;  // offsets in `text` of the bytes written as two-byte escapes

  // The location of bytes [offset, offset + length) of `text` in the source: the columns
  // count the characters as written, so `\"` is two.
  FileLoc at(size_t offset, size_t length) const;
};

struct SweepBlockParam {
  std::string name;
  FileLoc loc = kNoLoc;  // the NAME
  SweepText values;      // the VALUES text
};

// The `sweep { ... }` block as written (format/SPEC.md §17): what `glint render` of the scene
// renders instead of one image. Its VALUES and pattern are read by batch/sweep.h.
struct SweepBlock {
  FileLoc loc = kNoLoc;  // the `sweep` key
  std::vector<SweepBlockParam> params;
  bool zip = false;
  std::optional<SweepText> file;     // the output pattern, relative to the scene file
  std::optional<SweepText> sheet;    // relative to the scene file
  std::vector<SweepText> manifests;  // each .csv or .json, relative to the scene file
};

struct Scene {
  std::string source_path;  // the scene file as given
  ImageSettings image;
  Camera camera;
  LightModel light_model;
  std::vector<Light> lights;
  std::vector<Object> objects;
  // Triangles of the frame, every instance counted, as the load's budget counted them before
  // tessellating (format/SPEC.md §13, Limits): right also when LoadOptions::make_meshes is
  // off and every object's mesh is empty.
  uint64_t triangle_count = 0;
  OutputSettings output;
  std::optional<SweepBlock> sweep;  // the scene's sweep block, when it has one
  // Resolved parameter values (after --set) as text, e.g. "32" or "[1 0 0]", for metadata.
  std::map<std::string, std::string> params;
  // Files read besides scene text (heightfield images, glTF), as opened, in first-use order:
  // what `glint deps` lists and the batch's up-to-date hash covers.
  std::vector<std::string> input_files;
};

}  // namespace glint
