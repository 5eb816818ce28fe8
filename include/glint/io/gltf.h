// Reads glTF 2.0 files (.gltf with its buffers, or .glb; told apart by the file's first bytes)
// into plain records: triangle geometry per distinct mesh primitive, the node hierarchy baked
// into one world matrix per drawn instance, materials' PBR factors, KHR_lights_punctual lights
// and cameras with their node transforms. Every accessor, buffer view and index is checked
// before it is read, so a corrupt or truncated file gives located errors, never a crash.
// Does not map anything to glint's Scene (scene/gltf_import does), decode textures, skin or
// animate. Implemented in src/io/gltf/, where only tinygltf_document.cpp includes tinygltf;
// the other files there work on its plain copy of the document (src/io/gltf/document.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/core/math.h"

namespace glint::io {

// Elements one accessor may hold: far beyond any model glint renders (the scene's triangle
// budget is 2^27), small enough that a 100-byte file cannot ask for gigabytes of zeros.
inline constexpr size_t kMaxGltfAccessorCount = size_t(1) << 26;
// Deepest node chain followed: real files stay under 50; bounds the traversal stack.
inline constexpr size_t kMaxGltfNodeDepth = 1024;
// Largest file read: GLB's own length field is 32 bits, and glint holds the file in memory.
inline constexpr uint64_t kMaxGltfFileBytes = uint64_t(1) << 32;

// Triangles of one glTF mesh primitive, in the mesh's own space. Primitives of different
// glTF meshes that use the same accessors (and mode) share one record: the instancing that
// MetalRoughSpheres-like files rely on.
struct GltfGeometry {
  int mesh = 0;       // the first meshes[] entry that uses it (for messages)
  int primitive = 0;  // its index in meshes[mesh].primitives[]
  std::vector<vec3> positions;
  std::vector<vec3> normals;      // one per position, as in the file (not normalised); empty: none
  std::vector<vec4> colors;       // COLOR_0 as linear RGBA (RGB gets a = 1); empty: none
  std::vector<uint32_t> indices;  // 3 per triangle, the file's winding; strips and fans converted
  size_t triangle_count() const { return indices.size() / 3; }
};

// One node's use of one mesh primitive.
struct GltfInstance {
  size_t geometry = 0;  // index into GltfModel::geometries
  int mesh = 0;
  int primitive = 0;
  int node = 0;
  int material = -1;  // index into GltfModel::materials; -1: the primitive names none
  // Name segments from the scene root down to the node: the node's name, "nodes[7]" when it
  // has none, "Name[7]" when several nodes of the file share that name.
  std::vector<std::string> node_path;
  std::string name;  // the node's own segment, "/", the primitive index: "Wheels.001/0"
  mat4 world{1.0f};  // node hierarchy baked (matrix or TRS at every level); skinned: identity
};

struct GltfMaterial {
  std::string name;  // "materials[2]" when the file gives none
  vec4 base_color{1.0f};
  float metallic = 1.0f;
  float roughness = 1.0f;
  vec3 emissive{0.0f};  // emissiveFactor times KHR_materials_emissive_strength
  bool double_sided = false;
  bool textured = false;           // any texture slot used (ignored by glint; factors used alone)
  bool emissive_textured = false;  // emissiveTexture given: the factor only scales it
};

enum class GltfLightType { directional, point, spot };

// A KHR_lights_punctual light placed by its node (one record per node that carries one).
struct GltfLight {
  std::string name;  // the light's name, else the node's segment
  GltfLightType type = GltfLightType::point;
  vec3 color{1.0f};
  float intensity = 1.0f;   // candela (point, spot) or lux (directional), as in the file
  float range = 0.0f;       // 0: infinite
  float inner_cone = 0.0f;  // radians, spot only
  float outer_cone = 0.78539816339744831f;  // radians, spot only
  vec3 position{0.0f};                      // world: the node's origin
  vec3 direction{0.0f, 0.0f, -1.0f};        // world, unit: the node's -Z, where light travels
  int node = 0;
};

struct GltfCamera {
  std::string name;  // the camera's name, else the node's segment
  bool perspective = true;
  float yfov = 0.0f;               // radians, perspective
  float aspect_ratio = 0.0f;       // 0: not given
  float xmag = 0.0f, ymag = 0.0f;  // orthographic half extents
  float znear = 0.0f;
  float zfar = 0.0f;  // 0: infinite (perspective only)
  mat4 world{1.0f};   // the node's world matrix; the camera looks down its -Z with +Y up
  int node = 0;
};

struct GltfModel {
  std::string path;  // as given
  std::vector<GltfGeometry> geometries;
  std::vector<GltfInstance> instances;  // depth-first order of the scene's nodes
  std::vector<GltfMaterial> materials;  // all of the file's, index-aligned with materials[]
  std::vector<GltfLight> lights;
  std::vector<GltfCamera> cameras;
};

struct GltfLoadOptions {
  std::string scene;  // a glTF scene's name; empty: the file's default scene (or scenes[0])
  // A node's name: only its subtree is loaded, still placed by its ancestors' transforms.
  std::string node;
  // Where the scene file gave `scene` and `node`: errors about those names are reported
  // there rather than at the entry (kNoLoc: at the entry).
  FileLoc scene_loc = kNoLoc;
  FileLoc node_loc = kNoLoc;
};

// Loads `path`. Problems are reported in `diags` at `loc` (the scene entry that named the
// file), each message starting with the path and naming the glTF element, e.g.
// `truck.glb: meshes[3].primitives[0]: index 9001 out of range for 24 vertices`. Returns
// nullopt when an error was reported. Warnings (skipped points and lines, ignored textures
// and skins) do not stop the load.
std::optional<GltfModel> load_gltf(const std::string& path, const GltfLoadOptions& options,
                                   FileLoc loc, Diagnostics& diags);

// True when the file starts with the GLB magic "glTF" (false when it cannot be read).
bool is_glb_file(const std::string& path);

}  // namespace glint::io
