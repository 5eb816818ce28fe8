// The parts of a glTF 2.0 document glint reads, as plain records: what tinygltf parsed, copied
// out field for field (buffers moved) by the one file that includes tinygltf
// (tinygltf_document.cpp), so that the checks and conversions of the other files in
// src/io/gltf/ see glint's own types. Nothing here is checked yet: indices may point anywhere,
// accessors past their buffers (reader.h checks every read).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"

namespace glint::io::gltf {

// componentType values (glTF 2.0 §3.6.2.2).
inline constexpr int kByte = 5120;
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kShort = 5122;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;

// Primitive modes (glTF 2.0 §3.7.2.1).
inline constexpr int kModePoints = 0;
inline constexpr int kModeLines = 1;
inline constexpr int kModeLineLoop = 2;
inline constexpr int kModeLineStrip = 3;
inline constexpr int kModeTriangles = 4;
inline constexpr int kModeTriangleStrip = 5;
inline constexpr int kModeTriangleFan = 6;

enum class AccessorType { scalar, vec2, vec3, vec4, mat2, mat3, mat4, unknown };

// Components per element; -1 for an unknown type.
inline int component_count(AccessorType t) {
  switch (t) {
    case AccessorType::scalar:
      return 1;
    case AccessorType::vec2:
      return 2;
    case AccessorType::vec3:
      return 3;
    case AccessorType::vec4:
    case AccessorType::mat2:
      return 4;
    case AccessorType::mat3:
      return 9;
    case AccessorType::mat4:
      return 16;
    case AccessorType::unknown:
      break;
  }
  return -1;
}

inline const char* type_name(AccessorType t) {
  switch (t) {
    case AccessorType::scalar:
      return "SCALAR";
    case AccessorType::vec2:
      return "VEC2";
    case AccessorType::vec3:
      return "VEC3";
    case AccessorType::vec4:
      return "VEC4";
    case AccessorType::mat2:
      return "MAT2";
    case AccessorType::mat3:
      return "MAT3";
    case AccessorType::mat4:
      return "MAT4";
    case AccessorType::unknown:
      break;
  }
  return "an unknown type";
}

struct SparsePart {
  int bufferView = -1;
  int byteOffset = 0;
  int componentType = 0;  // indices only
};

struct Accessor {
  int bufferView = -1;  // -1: no data (zeros, or sparse values only)
  size_t byteOffset = 0;
  int componentType = -1;
  bool normalized = false;
  size_t count = 0;
  AccessorType type = AccessorType::unknown;
  bool sparse = false;
  int sparse_count = 0;
  SparsePart sparse_indices;
  SparsePart sparse_values;
};

struct BufferView {
  int buffer = -1;
  size_t byteOffset = 0;
  size_t byteLength = 0;
  size_t byteStride = 0;  // 0: tightly packed
};

struct Buffer {
  std::vector<unsigned char> data;
};

struct Primitive {
  std::map<std::string, int> attributes;  // semantic -> accessor
  int indices = -1;
  int material = -1;
  int mode = -1;       // -1: not given (triangles)
  bool draco = false;  // has a KHR_draco_mesh_compression extension object
};

struct Mesh {
  std::vector<Primitive> primitives;
};

struct Material {
  std::string name;
  std::vector<double> baseColorFactor;
  double metallicFactor = 1.0;
  double roughnessFactor = 1.0;
  std::vector<double> emissiveFactor;
  // KHR_materials_emissive_strength's emissiveStrength, when it is a number.
  std::optional<double> emissive_strength;
  bool doubleSided = false;
  // Texture indices (-1: the slot is unused).
  int baseColorTexture = -1, metallicRoughnessTexture = -1, normalTexture = -1,
      occlusionTexture = -1, emissiveTexture = -1;
};

struct Node {
  std::string name;
  std::vector<int> children;
  int mesh = -1;
  int camera = -1;
  int skin = -1;
  std::vector<double> matrix, translation, rotation, scale;  // empty: not given
  bool lights_punctual = false;  // has a KHR_lights_punctual extension object
  std::optional<int> light;      // its "light", when that is a number
};

struct Camera {
  std::string name;
  std::string type;  // "perspective", "orthographic" or what the file says
  double yfov = 0, aspectRatio = 0, znear = 0, zfar = 0;       // perspective
  double xmag = 0, ymag = 0, ortho_znear = 0, ortho_zfar = 0;  // orthographic
};

struct Light {
  std::string name;
  std::string type;
  std::vector<double> color;  // empty: not given
  double intensity = 1.0;
  double range = 0.0;
  double innerConeAngle = 0.0;
  double outerConeAngle = 0.7853981634;
};

struct SceneNodes {
  std::string name;
  std::vector<int> nodes;
};

struct Document {
  std::vector<Accessor> accessors;
  std::vector<BufferView> bufferViews;
  std::vector<Buffer> buffers;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Node> nodes;
  std::vector<Camera> cameras;
  std::vector<Light> lights;  // KHR_lights_punctual's
  std::vector<SceneNodes> scenes;
  int defaultScene = -1;
  std::vector<std::string> extensionsRequired;
};

// Reads and parses `path` (.gltf and its buffers, or .glb, told apart by the first bytes);
// the GLB container is checked first (container.h). Errors at `loc`, each starting with the
// path; nullopt after one.
std::optional<Document> read_document(const std::string& path, FileLoc loc, Diagnostics& diags);

}  // namespace glint::io::gltf
