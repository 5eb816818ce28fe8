// The one file that talks to tinygltf. tinygltf parses the JSON and fetches buffers; this file
// copies what glint reads into plain records (document.h) and converts tinygltf's own `err`
// text, once, into a Diagnostic. tinygltf does not check that accessors, buffer views and
// indices stay inside their buffers: reader.h does, on the copy.
#include <fmt/format.h>
#include <tiny_gltf.h>

#include <exception>
#include <filesystem>
#include <utility>

#include "io/gltf/container.h"
#include "io/gltf/document.h"

// Debian builds tinygltf as a shared library (README.Debian): TINYGLTF_IMPLEMENTATION is not
// defined here, TinyGLTF::TinyGLTF provides the code, stb included.

namespace glint::io::gltf {
namespace {

// document.h spells glTF's numbers itself; they are tinygltf's.
static_assert(kByte == TINYGLTF_COMPONENT_TYPE_BYTE &&
              kUnsignedByte == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
              kShort == TINYGLTF_COMPONENT_TYPE_SHORT &&
              kUnsignedShort == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
              kUnsignedInt == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT &&
              kFloat == TINYGLTF_COMPONENT_TYPE_FLOAT);
static_assert(kModePoints == TINYGLTF_MODE_POINTS && kModeLines == TINYGLTF_MODE_LINE &&
              kModeLineLoop == TINYGLTF_MODE_LINE_LOOP &&
              kModeLineStrip == TINYGLTF_MODE_LINE_STRIP &&
              kModeTriangles == TINYGLTF_MODE_TRIANGLES &&
              kModeTriangleStrip == TINYGLTF_MODE_TRIANGLE_STRIP &&
              kModeTriangleFan == TINYGLTF_MODE_TRIANGLE_FAN);

// tinygltf's messages end in newlines and may hold several lines: one line, "; " between.
std::string one_line(const std::string& text) {
  std::string out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string part = text.substr(start, end - start);
    while (!part.empty() && (part.back() == '\r' || part.back() == ' ')) part.pop_back();
    if (!part.empty()) out += (out.empty() ? "" : "; ") + part;
    start = end + 1;
  }
  return out;
}

// Images are never decoded: glint does not texture. tinygltf still needs a loader to call.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

AccessorType accessor_type(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return AccessorType::scalar;
    case TINYGLTF_TYPE_VEC2:
      return AccessorType::vec2;
    case TINYGLTF_TYPE_VEC3:
      return AccessorType::vec3;
    case TINYGLTF_TYPE_VEC4:
      return AccessorType::vec4;
    case TINYGLTF_TYPE_MAT2:
      return AccessorType::mat2;
    case TINYGLTF_TYPE_MAT3:
      return AccessorType::mat3;
    case TINYGLTF_TYPE_MAT4:
      return AccessorType::mat4;
  }
  return AccessorType::unknown;
}

Accessor accessor(const tinygltf::Accessor& a) {
  Accessor out;
  out.bufferView = a.bufferView;
  out.byteOffset = a.byteOffset;
  out.componentType = a.componentType;
  out.normalized = a.normalized;
  out.count = a.count;
  out.type = accessor_type(a.type);
  out.sparse = a.sparse.isSparse;
  out.sparse_count = a.sparse.count;
  out.sparse_indices = {a.sparse.indices.bufferView, a.sparse.indices.byteOffset,
                        a.sparse.indices.componentType};
  out.sparse_values = {a.sparse.values.bufferView, a.sparse.values.byteOffset, 0};
  return out;
}

Mesh mesh(const tinygltf::Mesh& m) {
  Mesh out;
  for (const tinygltf::Primitive& p : m.primitives) {
    Primitive prim;
    prim.attributes = p.attributes;
    prim.indices = p.indices;
    prim.material = p.material;
    prim.mode = p.mode;
    prim.draco = p.extensions.count("KHR_draco_mesh_compression") > 0;
    out.primitives.push_back(std::move(prim));
  }
  return out;
}

Material material(const tinygltf::Material& src) {
  Material m;
  m.name = src.name;
  const auto& pbr = src.pbrMetallicRoughness;
  m.baseColorFactor = pbr.baseColorFactor;
  m.metallicFactor = pbr.metallicFactor;
  m.roughnessFactor = pbr.roughnessFactor;
  m.emissiveFactor = src.emissiveFactor;
  auto strength = src.extensions.find("KHR_materials_emissive_strength");
  if (strength != src.extensions.end() && strength->second.Has("emissiveStrength")) {
    const tinygltf::Value& s = strength->second.Get("emissiveStrength");
    if (s.IsNumber()) m.emissive_strength = s.GetNumberAsDouble();
  }
  m.doubleSided = src.doubleSided;
  m.baseColorTexture = pbr.baseColorTexture.index;
  m.metallicRoughnessTexture = pbr.metallicRoughnessTexture.index;
  m.normalTexture = src.normalTexture.index;
  m.occlusionTexture = src.occlusionTexture.index;
  m.emissiveTexture = src.emissiveTexture.index;
  return m;
}

Node node(const tinygltf::Node& n) {
  Node out;
  out.name = n.name;
  out.children = n.children;
  out.mesh = n.mesh;
  out.camera = n.camera;
  out.skin = n.skin;
  out.matrix = n.matrix;
  out.translation = n.translation;
  out.rotation = n.rotation;
  out.scale = n.scale;
  auto ext = n.extensions.find("KHR_lights_punctual");
  if (ext != n.extensions.end()) {
    out.lights_punctual = true;
    const tinygltf::Value& v = ext->second;
    if (v.IsObject() && v.Has("light") && v.Get("light").IsNumber())
      out.light = v.Get("light").GetNumberAsInt();
  }
  return out;
}

Camera camera(const tinygltf::Camera& c) {
  Camera out;
  out.name = c.name;
  out.type = c.type;
  out.yfov = c.perspective.yfov;
  out.aspectRatio = c.perspective.aspectRatio;
  out.znear = c.perspective.znear;
  out.zfar = c.perspective.zfar;
  out.xmag = c.orthographic.xmag;
  out.ymag = c.orthographic.ymag;
  out.ortho_znear = c.orthographic.znear;
  out.ortho_zfar = c.orthographic.zfar;
  return out;
}

Light light(const tinygltf::Light& l) {
  Light out;
  out.name = l.name;
  out.type = l.type;
  out.color = l.color;
  out.intensity = l.intensity;
  out.range = l.range;
  out.innerConeAngle = l.spot.innerConeAngle;
  out.outerConeAngle = l.spot.outerConeAngle;
  return out;
}

Document document(tinygltf::Model& model) {
  Document d;
  for (const auto& a : model.accessors) d.accessors.push_back(accessor(a));
  for (const auto& bv : model.bufferViews)
    d.bufferViews.push_back({bv.buffer, bv.byteOffset, bv.byteLength, bv.byteStride});
  for (auto& b : model.buffers) d.buffers.push_back({std::move(b.data)});
  for (const auto& m : model.meshes) d.meshes.push_back(mesh(m));
  for (const auto& m : model.materials) d.materials.push_back(material(m));
  for (const auto& n : model.nodes) d.nodes.push_back(node(n));
  for (const auto& c : model.cameras) d.cameras.push_back(camera(c));
  for (const auto& l : model.lights) d.lights.push_back(light(l));
  for (const auto& s : model.scenes) d.scenes.push_back({s.name, s.nodes});
  d.defaultScene = model.defaultScene;
  d.extensionsRequired = model.extensionsRequired;
  return d;
}

}  // namespace

std::optional<Document> read_document(const std::string& path, FileLoc loc, Diagnostics& diags) {
  std::vector<unsigned char> bytes;
  std::string why;
  if (!read_file(path, bytes, why)) {
    diags.error(loc, fmt::format("cannot read glTF file \"{}\": {}", path, why));
    return std::nullopt;
  }
  const bool binary = is_glb(bytes);
  size_t length = bytes.size();
  if (binary) {
    length = check_glb(bytes, why);
    if (length == 0) {
      diags.error(loc, fmt::format("{}: {}", path, why));
      return std::nullopt;
    }
  } else if (bytes.empty()) {
    diags.error(loc, fmt::format("{}: empty file (neither glTF JSON nor GLB)", path));
    return std::nullopt;
  }

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(length),
                                              base_dir)
                : loader.LoadASCIIFromString(&model, &err, &warn,
                                             reinterpret_cast<const char*>(bytes.data()),
                                             unsigned(length), base_dir);
  } catch (const std::exception& e) {
    // tinygltf indexes with at() in places (an empty buffer, for one).
    err = e.what();
    ok = false;
  }
  // tinygltf 2.7 warns only about images it could not read; glint does not read images.
  (void)warn;
  if (!ok) {
    diags.error(loc,
                fmt::format("{}: {}", path, err.empty() ? "not a valid glTF file" : one_line(err)));
    return std::nullopt;
  }
  // tinygltf also reports problems it reads past (a misaligned chunk end) in `err`.
  if (!err.empty()) diags.warning(loc, fmt::format("{}: {}", path, one_line(err)));
  return document(model);
}

}  // namespace glint::io::gltf
