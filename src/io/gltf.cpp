// The one file that talks to tinygltf. tinygltf parses the JSON and fetches buffers; it does
// not check that accessors, buffer views and indices stay inside their buffers, so every read
// below goes through `Reader`, which checks each range first and reports a located error.
// tinygltf's own `err` text is converted here, once, into a Diagnostic.
#include "glint/io/gltf.h"

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <tuple>

// Debian builds tinygltf as a shared library (README.Debian): TINYGLTF_IMPLEMENTATION is not
// defined here, TinyGLTF::TinyGLTF provides the code, stb included.

namespace glint::io {
namespace {

// glTF's largest byteStride (glTF 2.0 §5.11.4); also keeps count * stride far from overflow.
constexpr uint64_t kMaxByteStride = 252;
// Elements read from all accessors of one file together (2^27, the scene's triangle budget):
// a small file of zero-filled accessors cannot allocate more than a few gigabytes.
constexpr uint64_t kMaxElementsPerFile = uint64_t(1) << 27;
static_assert(kMaxGltfAccessorCount <= kMaxElementsPerFile);

constexpr uint32_t kGlbMagic = 0x46546c67;      // "glTF"
constexpr uint32_t kGlbJsonChunk = 0x4e4f534a;  // "JSON"
constexpr uint32_t kGlbBinChunk = 0x004e4942;   // "BIN\0"
constexpr size_t kGlbHeaderBytes = 12;
constexpr size_t kGlbChunkHeaderBytes = 8;

// Required extensions glint can load: read here, or safe to ignore because they only change
// textures or shading terms glint does not model (the file still describes its geometry).
constexpr std::array<const char*, 16> kSupportedRequiredExtensions = {
    "KHR_lights_punctual",              // read: lights
    "KHR_mesh_quantization",            // read: normalized integer attributes
    "KHR_materials_emissive_strength",  // read: scales emissiveFactor
    "KHR_texture_transform",            // textures are ignored
    "KHR_texture_basisu",               // textures are ignored
    "EXT_texture_webp",                 // textures are ignored
    "KHR_materials_transmission",       // shading term glint does not model
    "KHR_materials_volume",             // shading term glint does not model
    "KHR_materials_ior",                // shading term glint does not model
    "KHR_materials_specular",           // shading term glint does not model
    "KHR_materials_sheen",              // shading term glint does not model
    "KHR_materials_clearcoat",          // shading term glint does not model
    "KHR_materials_iridescence",        // shading term glint does not model
    "KHR_materials_anisotropy",         // shading term glint does not model
    "KHR_materials_unlit",              // shading term glint does not model
    "KHR_materials_variants",           // the default material is used
};

uint32_t read_u32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// "1 mesh", "2 meshes": the English plural of the few words used in messages.
std::string plural(uint64_t n, std::string_view word) {
  if (n == 1) return fmt::format("1 {}", word);
  if (word == "vertex") return fmt::format("{} vertices", n);
  if (word == "index") return fmt::format("{} indices", n);
  if (word == "mesh") return fmt::format("{} meshes", n);
  return fmt::format("{} {}s", n, word);
}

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

bool read_file(const std::string& path, std::vector<unsigned char>& bytes, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    why = "cannot tell its size";
    return false;
  }
  if (uint64_t(size) >= kMaxGltfFileBytes) {
    why = fmt::format("{} bytes is more than glint reads (4 GiB)", size);
    return false;
  }
  in.seekg(0, std::ios::beg);
  bytes.resize(size_t(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    why = "read failed";
    return false;
  }
  return true;
}

// The container checks of a GLB (glTF 2.0 §4.4), in glint's words, before tinygltf sees it.
// Returns the length the header declares (what tinygltf may read), or 0 after an error.
size_t check_glb(const std::vector<unsigned char>& b, std::string& why) {
  if (b.size() < kGlbHeaderBytes) {
    why = fmt::format("truncated GLB: {} of the 12 header bytes", b.size());
    return 0;
  }
  const uint32_t version = read_u32(&b[4]);
  const uint32_t length = read_u32(&b[8]);
  if (version != 2) {
    why = fmt::format("unsupported GLB version {} (glint reads glTF 2.0)", version);
    return 0;
  }
  if (length > b.size()) {
    why = fmt::format("truncated GLB: the header says {} bytes, the file has {}", length, b.size());
    return 0;
  }
  if (length < kGlbHeaderBytes + kGlbChunkHeaderBytes) {
    why = fmt::format("corrupt GLB: length {} leaves no room for the JSON chunk", length);
    return 0;
  }
  const uint64_t json_length = read_u32(&b[12]);
  if (read_u32(&b[16]) != kGlbJsonChunk) {
    why = "corrupt GLB: the first chunk is not JSON";
    return 0;
  }
  const uint64_t json_end = kGlbHeaderBytes + kGlbChunkHeaderBytes + json_length;
  if (json_length == 0 || json_end > length) {
    why = fmt::format("corrupt GLB: the JSON chunk of {} bytes ends past the file's {} bytes",
                      json_length, length);
    return 0;
  }
  if (json_end < length) {
    if (json_end + kGlbChunkHeaderBytes > length) {
      why = fmt::format("corrupt GLB: {} bytes after the JSON chunk are not a chunk",
                        length - json_end);
      return 0;
    }
    const uint64_t bin_length = read_u32(&b[json_end]);
    if (json_end + kGlbChunkHeaderBytes + bin_length > length) {
      why = fmt::format("corrupt GLB: the BIN chunk of {} bytes ends past the file's {} bytes",
                        bin_length, length);
      return 0;
    }
    if (read_u32(&b[json_end + 4]) != kGlbBinChunk) {
      why = "corrupt GLB: the second chunk is not BIN";
      return 0;
    }
  }
  return length;
}

// Images are never decoded: glint does not texture. tinygltf still needs a loader to call.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
  }
  return "an unknown type";
}

int component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
  }
  return 0;
}

// One component as float, normalized integers mapped as glTF 2.0 §3.11 specifies.
float component_value(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float c = float(int8_t(p[0]));
      return normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? std::max(float(s) / 32767.0f, -1.0f) : float(s);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? float(s) / 65535.0f : float(s);
    }
  }
  return 0.0f;
}

uint32_t index_value(const unsigned char* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t s;
      std::memcpy(&s, p, 2);
      return s;
    }
    default: {
      uint32_t u;
      std::memcpy(&u, p, 4);
      return u;
    }
  }
}

bool is_index_type(int t) {
  return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// Which attribute an accessor is read for, and what it may hold.
// Integer components (normalized or not, KHR_mesh_quantization) are accepted for all three;
// 32-bit integers are not a glTF attribute type.
struct AttributeRule {
  const char* semantic;
  int min_components, max_components;
  const char* expected;  // the types allowed, for messages
};
constexpr AttributeRule kPosition{"POSITION", 3, 3, "VEC3"};
constexpr AttributeRule kNormal{"NORMAL", 3, 3, "VEC3"};
constexpr AttributeRule kColor{"COLOR_0", 3, 4, "VEC3 or VEC4"};

// A checked, contiguous run of `count` elements of `element_bytes` each, `stride` apart.
struct Span {
  const unsigned char* base = nullptr;
  uint64_t stride = 0;
};

class Reader {
 public:
  Reader(const tinygltf::Model& m, const std::string& path, FileLoc loc, Diagnostics& diags)
      : m_model(m), m_path(path), m_loc(loc), m_diags(diags) {}

  void error(const std::string& element, const std::string& message) {
    error_at(m_loc, element, message);
  }
  // At `loc` (the scene-file value that named the element) when it is known, else the entry.
  void error_at(FileLoc loc, const std::string& element, const std::string& message) {
    m_diags.error(loc.file == FileLoc::kNoFile ? m_loc : loc,
                  fmt::format("{}: {}: {}", m_path, element, message));
  }
  void warning(const std::string& element, const std::string& message) {
    m_diags.warning(m_loc, fmt::format("{}: {}: {}", m_path, element, message));
  }
  void file_warning(const std::string& message) {
    m_diags.warning(m_loc, fmt::format("{}: {}", m_path, message));
  }

  // Checks that `index` names an accessor; `where` is the referring element.
  const tinygltf::Accessor* accessor(int index, const std::string& where) {
    if (index < 0 || size_t(index) >= m_model.accessors.size()) {
      error(where, fmt::format("accessor {} does not exist (the file has {})", index,
                               plural(m_model.accessors.size(), "accessor")));
      return nullptr;
    }
    return &m_model.accessors[size_t(index)];
  }

  // The bytes of bufferView `view`, from `offset`, for `count` elements of `element_bytes`
  // `stride` apart (0: tight). `what` names the accessor part for messages.
  bool span(int view, uint64_t offset, uint64_t count, uint64_t element_bytes, bool strided,
            const std::string& what, Span& out) {
    if (view < 0 || size_t(view) >= m_model.bufferViews.size()) {
      error(what, fmt::format("bufferView {} does not exist (the file has {})", view,
                              plural(m_model.bufferViews.size(), "buffer view")));
      return false;
    }
    const tinygltf::BufferView& bv = m_model.bufferViews[size_t(view)];
    const std::string bv_name = fmt::format("bufferViews[{}]", view);
    if (bv.buffer < 0 || size_t(bv.buffer) >= m_model.buffers.size()) {
      error(bv_name, fmt::format("buffer {} does not exist (the file has {})", bv.buffer,
                                 plural(m_model.buffers.size(), "buffer")));
      return false;
    }
    const std::vector<unsigned char>& data = m_model.buffers[size_t(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset) {
      error(bv_name, fmt::format("bytes {} to {} lie outside buffers[{}] ({})", bv.byteOffset,
                                 uint64_t(bv.byteOffset) + bv.byteLength, bv.buffer,
                                 plural(data.size(), "byte")));
      return false;
    }
    uint64_t stride = element_bytes;
    if (strided && bv.byteStride != 0) {
      if (bv.byteStride > kMaxByteStride) {
        error(bv_name,
              fmt::format("byteStride {} is larger than glTF's maximum 252", bv.byteStride));
        return false;
      }
      if (bv.byteStride < element_bytes) {
        error(bv_name, fmt::format("byteStride {} is smaller than the {}-byte elements of {}",
                                   bv.byteStride, element_bytes, what));
        return false;
      }
      stride = bv.byteStride;
    }
    if (count > 0) {
      // count <= kMaxGltfAccessorCount and stride <= 252: no overflow in 64 bits.
      const uint64_t end = offset + (count - 1) * stride + element_bytes;
      if (offset > bv.byteLength || end > bv.byteLength) {
        error(what,
              fmt::format("{} at offset {} need {}, {} has {}", plural(count, "element"), offset,
                          plural(end, "byte"), bv_name, plural(bv.byteLength, "byte")));
        return false;
      }
    }
    out.base = data.data() + bv.byteOffset + offset;
    out.stride = stride;
    return true;
  }

  bool take_budget(uint64_t count, const std::string& what) {
    if (count > kMaxGltfAccessorCount || m_elements_read + count > kMaxElementsPerFile) {
      error(what, fmt::format(
                      "{} elements are more than glint reads from one file ({})", count,
                      count > kMaxGltfAccessorCount ? kMaxGltfAccessorCount : kMaxElementsPerFile));
      return false;
    }
    m_elements_read += count;
    return true;
  }

  // Reads accessor `index` as floats, `components` per element (the accessor's own width,
  // which `rule` bounds). Applies sparse substitution.
  bool floats(int index, const AttributeRule& rule, const std::string& where,
              std::vector<float>& out, int& components) {
    const tinygltf::Accessor* a = accessor(index, where);
    if (!a) return false;
    const std::string name = fmt::format("accessors[{}]", index);
    components = tinygltf::GetNumComponentsInType(uint32_t(a->type));
    if (components < rule.min_components || components > rule.max_components) {
      error(name, fmt::format("{} must be {}, found {}", rule.semantic, rule.expected,
                              type_name(a->type)));
      return false;
    }
    const int cb = component_bytes(a->componentType);
    if (cb == 0 || a->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      error(name,
            fmt::format("componentType {} is not valid for {}", a->componentType, rule.semantic));
      return false;
    }
    if (!take_budget(a->count, name)) return false;
    const uint64_t element_bytes = uint64_t(cb) * uint64_t(components);
    // The range is checked before anything is allocated: a corrupt count fails here.
    Span s;
    if (a->bufferView >= 0 &&
        !span(a->bufferView, a->byteOffset, a->count, element_bytes, true, name, s))
      return false;
    out.assign(a->count * size_t(components), 0.0f);
    if (a->bufferView >= 0) {
      for (size_t i = 0; i < a->count; ++i)
        for (int c = 0; c < components; ++c)
          out[i * size_t(components) + size_t(c)] = component_value(
              s.base + i * s.stride + size_t(c * cb), a->componentType, a->normalized);
    }
    if (a->sparse.isSparse) {
      std::vector<uint32_t> at;
      Span values;
      if (!sparse_indices(*a, name, at) ||
          !span(a->sparse.values.bufferView, uint64_t(std::max(a->sparse.values.byteOffset, 0)),
                at.size(), element_bytes, false, name + ".sparse.values", values))
        return false;
      for (size_t k = 0; k < at.size(); ++k)
        for (int c = 0; c < components; ++c)
          out[at[k] * size_t(components) + size_t(c)] = component_value(
              values.base + k * element_bytes + size_t(c * cb), a->componentType, a->normalized);
    }
    for (size_t i = 0; i < out.size(); ++i) {
      if (!std::isfinite(out[i])) {
        error(name, fmt::format("{} element {} is not a finite number", rule.semantic,
                                i / size_t(components)));
        return false;
      }
    }
    return true;
  }

  bool indices(int index, const std::string& where, std::vector<uint32_t>& out) {
    const tinygltf::Accessor* a = accessor(index, where);
    if (!a) return false;
    const std::string name = fmt::format("accessors[{}]", index);
    if (a->type != TINYGLTF_TYPE_SCALAR) {
      error(name, fmt::format("indices must be SCALAR, found {}", type_name(a->type)));
      return false;
    }
    if (!is_index_type(a->componentType)) {
      error(name, fmt::format("componentType {} is not valid for indices (5121, 5123 or 5125)",
                              a->componentType));
      return false;
    }
    if (!take_budget(a->count, name)) return false;
    const int cb = component_bytes(a->componentType);
    // Index buffer views have no stride (glTF 2.0 §3.6.2.4): read them tightly packed. The
    // range is checked before anything is allocated.
    Span s;
    if (a->bufferView >= 0 &&
        !span(a->bufferView, a->byteOffset, a->count, uint64_t(cb), false, name, s))
      return false;
    out.assign(a->count, 0u);
    if (a->bufferView >= 0) {
      for (size_t i = 0; i < a->count; ++i)
        out[i] = index_value(s.base + i * size_t(cb), a->componentType);
    }
    if (a->sparse.isSparse) {
      std::vector<uint32_t> at;
      Span values;
      if (!sparse_indices(*a, name, at) ||
          !span(a->sparse.values.bufferView, uint64_t(std::max(a->sparse.values.byteOffset, 0)),
                at.size(), uint64_t(cb), false, name + ".sparse.values", values))
        return false;
      for (size_t k = 0; k < at.size(); ++k)
        out[at[k]] = index_value(values.base + k * size_t(cb), a->componentType);
    }
    return true;
  }

 private:
  // The element numbers a sparse accessor replaces, each checked against the accessor's count.
  bool sparse_indices(const tinygltf::Accessor& a, const std::string& name,
                      std::vector<uint32_t>& at) {
    const std::string where = name + ".sparse";
    const auto& si = a.sparse.indices;
    if (a.sparse.count < 1 || uint64_t(a.sparse.count) > a.count) {
      error(where, fmt::format("count {} must be between 1 and the accessor's count {}",
                               a.sparse.count, a.count));
      return false;
    }
    if (!is_index_type(si.componentType)) {
      error(where + ".indices",
            fmt::format("componentType {} is not an index type", si.componentType));
      return false;
    }
    const int cb = component_bytes(si.componentType);
    Span s;
    if (!take_budget(uint64_t(a.sparse.count), where) ||
        !span(si.bufferView, uint64_t(std::max(si.byteOffset, 0)), uint64_t(a.sparse.count),
              uint64_t(cb), false, where + ".indices", s))
      return false;
    at.resize(size_t(a.sparse.count));
    for (size_t k = 0; k < at.size(); ++k) {
      at[k] = index_value(s.base + k * size_t(cb), si.componentType);
      if (at[k] >= a.count) {
        error(where + ".indices",
              fmt::format("index {} out of range for {}", at[k], plural(a.count, "element")));
        return false;
      }
    }
    return true;
  }

  const tinygltf::Model& m_model;
  const std::string& m_path;
  FileLoc m_loc;
  Diagnostics& m_diags;
  uint64_t m_elements_read = 0;
};

std::vector<vec3> to_vec3(const std::vector<float>& f) {
  std::vector<vec3> v(f.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return v;
}

// Triangle list from a primitive's vertex sequence (glTF 2.0 §3.7.2.1).
std::vector<uint32_t> triangles(const std::vector<uint32_t>& seq, int mode) {
  std::vector<uint32_t> t;
  const size_t n = seq.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) return seq;
  if (n < 3) return t;
  t.reserve(3 * (n - 2));
  for (size_t i = 0; i + 2 < n; ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}
      t.insert(t.end(), {seq[i], seq[i + 1 + i % 2], seq[i + 2 - i % 2]});
    } else {
      // Fan: p_i = {v_{i+1}, v_{i+2}, v_0}
      t.insert(t.end(), {seq[i + 1], seq[i + 2], seq[0]});
    }
  }
  return t;
}

const char* skipped_mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
  }
  return nullptr;
}

bool all_finite(const std::vector<double>& v) {
  for (double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

class Loader {
 public:
  Loader(const tinygltf::Model& m, const std::string& path, FileLoc loc, Diagnostics& diags)
      : m_model(m), m_reader(m, path, loc, diags), m_diags(diags) {
    m_out.path = path;
  }

  std::optional<GltfModel> run(const GltfLoadOptions& options) {
    const size_t errors_before = m_diags.error_count();
    check_required_extensions();
    read_materials();
    if (!check_hierarchy()) return std::nullopt;
    name_nodes();
    std::vector<int> roots;
    if (!select_roots(options, roots)) return std::nullopt;
    for (int r : roots) visit(r, m_root_parent_world, 0);
    if (m_skinned)
      m_reader.file_warning("skins are ignored: skinned meshes are drawn in their bind pose");
    if (m_textured > 0)
      m_reader.file_warning(fmt::format("textures are ignored ({}): only the factors are used",
                                        plural(m_textured, "textured material")));
    if (m_diags.error_count() > errors_before) return std::nullopt;
    return std::move(m_out);
  }

 private:
  void check_required_extensions() {
    for (const std::string& ext : m_model.extensionsRequired) {
      bool known = false;
      for (const char* s : kSupportedRequiredExtensions) known = known || ext == s;
      if (known) continue;
      const bool compression = ext == "KHR_draco_mesh_compression" ||
                               ext == "EXT_meshopt_compression" || ext == "KHR_meshopt_compression";
      m_reader.error("extensionsRequired",
                     fmt::format("extension \"{}\" is required and glint does not support it{}",
                                 ext, compression ? " (compressed geometry)" : ""));
    }
  }

  void read_materials() {
    for (size_t i = 0; i < m_model.materials.size(); ++i) {
      const tinygltf::Material& src = m_model.materials[i];
      const std::string where = fmt::format("materials[{}]", i);
      GltfMaterial m;
      m.name = src.name.empty() ? where : src.name;
      const auto& pbr = src.pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4 && all_finite(pbr.baseColorFactor))
        m.base_color = vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                            float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
      else
        m_reader.error(where, "baseColorFactor must be 4 finite numbers");
      m.metallic = float(pbr.metallicFactor);
      m.roughness = float(pbr.roughnessFactor);
      if (!(m.metallic >= 0.0f && m.metallic <= 1.0f))
        m_reader.error(where, fmt::format("metallicFactor {} is outside [0, 1]", m.metallic));
      if (!(m.roughness >= 0.0f && m.roughness <= 1.0f))
        m_reader.error(where, fmt::format("roughnessFactor {} is outside [0, 1]", m.roughness));
      if (src.emissiveFactor.size() == 3 && all_finite(src.emissiveFactor))
        m.emissive = vec3(float(src.emissiveFactor[0]), float(src.emissiveFactor[1]),
                          float(src.emissiveFactor[2]));
      else if (!src.emissiveFactor.empty())
        m_reader.error(where, "emissiveFactor must be 3 finite numbers");
      auto strength = src.extensions.find("KHR_materials_emissive_strength");
      if (strength != src.extensions.end() && strength->second.Has("emissiveStrength")) {
        const tinygltf::Value& s = strength->second.Get("emissiveStrength");
        if (s.IsNumber() && std::isfinite(s.GetNumberAsDouble()) && s.GetNumberAsDouble() >= 0)
          m.emissive *= float(s.GetNumberAsDouble());
      }
      m.double_sided = src.doubleSided;
      m.textured = pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
                   src.normalTexture.index >= 0 || src.occlusionTexture.index >= 0 ||
                   src.emissiveTexture.index >= 0;
      m.emissive_textured = src.emissiveTexture.index >= 0;
      if (m.textured) ++m_textured;
      m_out.materials.push_back(std::move(m));
    }
  }

  // Children in range, one parent each: the hierarchy is a forest, so walking it from the
  // roots terminates (glTF 2.0 §3.5.3).
  bool check_hierarchy() {
    const size_t n = m_model.nodes.size();
    m_parent.assign(n, -1);
    bool ok = true;
    for (size_t i = 0; i < n; ++i) {
      const auto& children = m_model.nodes[i].children;
      for (size_t k = 0; k < children.size(); ++k) {
        const int c = children[k];
        const std::string where = fmt::format("nodes[{}].children[{}]", i, k);
        if (c < 0 || size_t(c) >= n) {
          m_reader.error(
              where, fmt::format("node {} does not exist (the file has {})", c, plural(n, "node")));
          ok = false;
        } else if (size_t(c) == i) {
          m_reader.error(where, "a node cannot be its own child");
          ok = false;
        } else if (m_parent[size_t(c)] >= 0) {
          m_reader.error(where, fmt::format("nodes[{}] is already a child of nodes[{}]", c,
                                            m_parent[size_t(c)]));
          ok = false;
        } else {
          m_parent[size_t(c)] = int(i);
        }
      }
    }
    return ok;
  }

  void name_nodes() {
    std::map<std::string, int> uses;
    for (const auto& node : m_model.nodes)
      if (!node.name.empty()) ++uses[node.name];
    m_segment.resize(m_model.nodes.size());
    for (size_t i = 0; i < m_model.nodes.size(); ++i) {
      const std::string& name = m_model.nodes[i].name;
      m_segment[i] = name.empty()     ? fmt::format("nodes[{}]", i)
                     : uses[name] > 1 ? fmt::format("{}[{}]", name, i)
                                      : name;
    }
  }

  bool select_roots(const GltfLoadOptions& options, std::vector<int>& roots) {
    std::vector<int> scene_nodes;
    std::string scene_where;
    if (!options.scene.empty()) {
      std::vector<std::string> names;
      int found = -1;
      for (size_t i = 0; i < m_model.scenes.size(); ++i) {
        names.push_back(m_model.scenes[i].name);
        if (m_model.scenes[i].name == options.scene && found < 0) found = int(i);
      }
      if (found < 0) {
        const std::string near = suggest(options.scene, names);
        m_reader.error_at(options.scene_loc, "scenes",
                          fmt::format("no scene is named \"{}\"{}", options.scene,
                                      near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
        return false;
      }
      scene_nodes = m_model.scenes[size_t(found)].nodes;
      scene_where = fmt::format("scenes[{}]", found);
    } else if (!m_model.scenes.empty()) {
      int s = m_model.defaultScene;
      if (s < 0 || size_t(s) >= m_model.scenes.size()) {
        if (s >= 0) {
          m_reader.error("scene", fmt::format("scene {} does not exist (the file has {})", s,
                                              plural(m_model.scenes.size(), "scene")));
          return false;
        }
        s = 0;
      }
      scene_nodes = m_model.scenes[size_t(s)].nodes;
      scene_where = fmt::format("scenes[{}]", s);
    } else {
      // No scene: glTF leaves it to the application; glint draws every root node.
      for (size_t i = 0; i < m_model.nodes.size(); ++i)
        if (m_parent[i] < 0) scene_nodes.push_back(int(i));
      scene_where = "nodes";
    }
    for (size_t k = 0; k < scene_nodes.size(); ++k) {
      const int r = scene_nodes[k];
      const std::string where = fmt::format("{}.nodes[{}]", scene_where, k);
      if (r < 0 || size_t(r) >= m_model.nodes.size()) {
        m_reader.error(where, fmt::format("node {} does not exist (the file has {})", r,
                                          plural(m_model.nodes.size(), "node")));
        return false;
      }
      if (m_parent[size_t(r)] >= 0) {
        m_reader.error(where, fmt::format("nodes[{}] is not a root: it is a child of nodes[{}]", r,
                                          m_parent[size_t(r)]));
        return false;
      }
    }
    if (options.node.empty()) {
      roots = scene_nodes;
      return true;
    }
    // A node by name: it must be unique and inside the selected scene.
    std::vector<int> matches;
    std::vector<std::string> names;
    for (size_t i = 0; i < m_model.nodes.size(); ++i) {
      names.push_back(m_model.nodes[i].name);
      if (m_model.nodes[i].name == options.node) matches.push_back(int(i));
    }
    if (matches.empty()) {
      const std::string near = suggest(options.node, names);
      m_reader.error_at(options.node_loc, "nodes",
                        fmt::format("no node is named \"{}\"{}", options.node,
                                    near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
      return false;
    }
    if (matches.size() > 1) {
      m_reader.error_at(options.node_loc, "nodes",
                        fmt::format("{} nodes are named \"{}\" (nodes[{}] and nodes[{}] "
                                    "first); name one that is unique",
                                    matches.size(), options.node, matches[0], matches[1]));
      return false;
    }
    // Walk up to its root (the forest check bounds the walk), composing the ancestors.
    const int node = matches[0];
    std::vector<int> chain;
    for (int p = m_parent[size_t(node)]; p >= 0 && chain.size() <= m_model.nodes.size();
         p = m_parent[size_t(p)])
      chain.push_back(p);
    const int root = chain.empty() ? node : chain.back();
    bool in_scene = false;
    for (int r : scene_nodes) in_scene = in_scene || r == root;
    if (!in_scene || chain.size() > m_model.nodes.size()) {
      m_reader.error_at(options.node_loc, fmt::format("nodes[{}]", node),
                        fmt::format("node \"{}\" is not in {}", options.node, scene_where));
      return false;
    }
    mat4 world(1.0f);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      m_root_path.push_back(m_segment[size_t(*it)]);
      mat4 local;
      if (!local_matrix(*it, local)) return false;
      world = world * local;
    }
    m_root_parent_world = world;
    roots = {node};
    return true;
  }

  bool local_matrix(int index, mat4& out) {
    const tinygltf::Node& n = m_model.nodes[size_t(index)];
    const std::string where = fmt::format("nodes[{}]", index);
    if (!n.matrix.empty()) {
      if (n.matrix.size() != 16 || !all_finite(n.matrix)) {
        m_reader.error(where, "matrix must be 16 finite numbers");
        return false;
      }
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c][r] = float(n.matrix[size_t(4 * c + r)]);
      return true;
    }
    vec3 t(0.0f), s(1.0f);
    glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
    if (!n.translation.empty()) {
      if (n.translation.size() != 3 || !all_finite(n.translation)) {
        m_reader.error(where, "translation must be 3 finite numbers");
        return false;
      }
      t = vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
    }
    if (!n.scale.empty()) {
      if (n.scale.size() != 3 || !all_finite(n.scale)) {
        m_reader.error(where, "scale must be 3 finite numbers");
        return false;
      }
      s = vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4 || !all_finite(n.rotation)) {
        m_reader.error(where, "rotation must be 4 finite numbers (a quaternion x y z w)");
        return false;
      }
      // glTF stores x y z w; glm's constructor takes w first.
      q = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                    float(n.rotation[2]));
      const float len = glm::length(q);
      if (!(len > 0.0f)) {
        m_reader.error(where, "rotation is the zero quaternion");
        return false;
      }
      q = q / len;  // glTF requires unit quaternions; exporters round
    }
    out = glm::translate(mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(mat4(1.0f), s);
    return true;
  }

  void visit(int index, const mat4& parent_world, size_t depth) {
    if (depth >= kMaxGltfNodeDepth) {
      m_reader.error(fmt::format("nodes[{}]", index),
                     fmt::format("the node hierarchy is deeper than {} levels", kMaxGltfNodeDepth));
      return;
    }
    if (m_diags.at_cap()) return;
    const tinygltf::Node& n = m_model.nodes[size_t(index)];
    mat4 local;
    if (!local_matrix(index, local)) return;
    const mat4 world = parent_world * local;
    m_path.push_back(m_segment[size_t(index)]);
    if (n.mesh >= 0 || n.mesh < -1) add_mesh(index, n, world);
    if (n.camera != -1) add_camera(index, n, world);
    auto ext = n.extensions.find("KHR_lights_punctual");
    if (ext != n.extensions.end()) add_light(index, ext->second, world);
    for (int c : n.children) visit(c, world, depth + 1);
    m_path.pop_back();
  }

  std::vector<std::string> full_path() const {
    std::vector<std::string> p = m_root_path;
    p.insert(p.end(), m_path.begin(), m_path.end());
    return p;
  }

  void add_mesh(int index, const tinygltf::Node& n, const mat4& world) {
    if (size_t(n.mesh) >= m_model.meshes.size() || n.mesh < 0) {
      m_reader.error(fmt::format("nodes[{}].mesh", index),
                     fmt::format("mesh {} does not exist (the file has {})", n.mesh,
                                 plural(m_model.meshes.size(), "mesh")));
      return;
    }
    // A skinned mesh ignores its node's transform (glTF 2.0 §3.7.3.1); without skinning it
    // is drawn where its vertices are, the bind pose.
    const bool skinned = n.skin >= 0;
    m_skinned = m_skinned || skinned;
    const tinygltf::Mesh& mesh = m_model.meshes[size_t(n.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string where = fmt::format("meshes[{}].primitives[{}]", n.mesh, p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (const char* skipped = skipped_mode_name(mode)) {
        if (m_warned_mode.insert({n.mesh, int(p)}).second)
          m_reader.warning(where, fmt::format("{} primitive skipped (glint draws triangles "
                                              "only)",
                                              skipped));
        continue;
      }
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        m_reader.error(where, fmt::format("mode {} is not a glTF primitive mode", mode));
        continue;
      }
      if (prim.material < -1 || prim.material >= int(m_model.materials.size())) {
        m_reader.error(where + ".material",
                       fmt::format("material {} does not exist (the file has {})", prim.material,
                                   plural(m_model.materials.size(), "material")));
        continue;
      }
      const std::optional<size_t> g = geometry(n.mesh, int(p), prim, mode, where);
      if (!g) continue;
      GltfInstance inst;
      inst.geometry = *g;
      inst.mesh = n.mesh;
      inst.primitive = int(p);
      inst.node = index;
      inst.material = prim.material;
      inst.node_path = full_path();
      inst.name = fmt::format("{}/{}", m_segment[size_t(index)], p);
      inst.world = skinned ? mat4(1.0f) : world;
      m_out.instances.push_back(std::move(inst));
    }
  }

  int attribute(const tinygltf::Primitive& prim, const char* semantic) const {
    auto it = prim.attributes.find(semantic);
    return it == prim.attributes.end() ? -1 : it->second;
  }

  // The geometry of a primitive, read once per distinct (mode, accessors) key.
  std::optional<size_t> geometry(int mesh, int p, const tinygltf::Primitive& prim, int mode,
                                 const std::string& where) {
    const int pos = attribute(prim, "POSITION");
    const int nrm = attribute(prim, "NORMAL");
    const int col = attribute(prim, "COLOR_0");
    const auto key = std::make_tuple(mode, prim.indices, pos, nrm, col);
    auto known = m_geometry_of.find(key);
    if (known != m_geometry_of.end()) return known->second;
    std::optional<size_t> result = read_geometry(mesh, p, prim, mode, pos, nrm, col, where);
    m_geometry_of.emplace(key, result);
    return result;
  }

  std::optional<size_t> read_geometry(int mesh, int p, const tinygltf::Primitive& prim, int mode,
                                      int pos, int nrm, int col, const std::string& where) {
    if (pos < 0) {
      m_reader.error(where, "no POSITION attribute");
      return std::nullopt;
    }
    // A Draco primitive whose extension is not required may still lack the uncompressed
    // fallback: its POSITION accessor then has neither data nor sparse values.
    if (prim.extensions.count("KHR_draco_mesh_compression") &&
        pos < int(m_model.accessors.size())) {
      const tinygltf::Accessor& a = m_model.accessors[size_t(pos)];
      if (a.bufferView < 0 && !a.sparse.isSparse) {
        m_reader.error(where,
                       "Draco-compressed, without uncompressed data (glint does not decode "
                       "KHR_draco_mesh_compression)");
        return std::nullopt;
      }
    }
    GltfGeometry g;
    g.mesh = mesh;
    g.primitive = p;
    std::vector<float> f;
    int components = 0;
    if (!m_reader.floats(pos, kPosition, where + ".attributes.POSITION", f, components))
      return std::nullopt;
    g.positions = to_vec3(f);
    const size_t nv = g.positions.size();
    if (nrm >= 0) {
      if (!m_reader.floats(nrm, kNormal, where + ".attributes.NORMAL", f, components))
        return std::nullopt;
      g.normals = to_vec3(f);
      if (g.normals.size() != nv) {
        m_reader.error(where, fmt::format("NORMAL has {}, POSITION {}",
                                          plural(g.normals.size(), "element"), nv));
        return std::nullopt;
      }
    }
    if (col >= 0) {
      if (!m_reader.floats(col, kColor, where + ".attributes.COLOR_0", f, components))
        return std::nullopt;
      const size_t nc = f.size() / size_t(components);
      if (nc != nv) {
        m_reader.error(where,
                       fmt::format("COLOR_0 has {}, POSITION {}", plural(nc, "element"), nv));
        return std::nullopt;
      }
      g.colors.resize(nc);
      for (size_t i = 0; i < nc; ++i) {
        const float* c = &f[i * size_t(components)];
        g.colors[i] = vec4(c[0], c[1], c[2], components == 4 ? c[3] : 1.0f);
      }
    }
    std::vector<uint32_t> seq;
    const bool indexed = prim.indices >= 0;
    if (indexed) {
      if (!m_reader.indices(prim.indices, where + ".indices", seq)) return std::nullopt;
      for (uint32_t i : seq) {
        if (i >= nv) {
          m_reader.error(where,
                         fmt::format("index {} out of range for {}", i, plural(nv, "vertex")));
          return std::nullopt;
        }
      }
    } else if (prim.indices < -1) {
      m_reader.error(where + ".indices",
                     fmt::format("accessor {} does not exist (the file has {})", prim.indices,
                                 plural(m_model.accessors.size(), "accessor")));
      return std::nullopt;
    } else {
      if (nv > std::numeric_limits<uint32_t>::max()) return std::nullopt;  // kMax... bounds it
      seq.resize(nv);
      for (size_t i = 0; i < nv; ++i) seq[i] = uint32_t(i);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES && seq.size() % 3 != 0) {
      m_reader.error(where, fmt::format("{} do not make whole triangles",
                                        plural(seq.size(), indexed ? "index" : "vertex")));
      return std::nullopt;
    }
    g.indices = triangles(seq, mode);
    m_out.geometries.push_back(std::move(g));
    return m_out.geometries.size() - 1;
  }

  void add_camera(int index, const tinygltf::Node& n, const mat4& world) {
    const std::string where = fmt::format("nodes[{}].camera", index);
    if (n.camera < 0 || size_t(n.camera) >= m_model.cameras.size()) {
      m_reader.error(where, fmt::format("camera {} does not exist (the file has {})", n.camera,
                                        plural(m_model.cameras.size(), "camera")));
      return;
    }
    const tinygltf::Camera& src = m_model.cameras[size_t(n.camera)];
    const std::string cw = fmt::format("cameras[{}]", n.camera);
    GltfCamera c;
    c.name = src.name.empty() ? m_segment[size_t(index)] : src.name;
    c.world = world;
    c.node = index;
    if (src.type == "perspective") {
      const auto& p = src.perspective;
      c.yfov = float(p.yfov);
      c.aspect_ratio = float(p.aspectRatio);
      c.znear = float(p.znear);
      c.zfar = float(p.zfar);
      if (!(c.yfov > 0.0f && c.yfov < 3.14159265f)) {
        m_reader.error(cw, fmt::format("yfov {} must be between 0 and pi", c.yfov));
        return;
      }
      if (!(c.znear > 0.0f) || !(c.zfar == 0.0f || c.zfar > c.znear)) {
        m_reader.error(
            cw, fmt::format("znear {} and zfar {} must satisfy 0 < znear < zfar", c.znear, c.zfar));
        return;
      }
    } else if (src.type == "orthographic") {
      const auto& o = src.orthographic;
      c.perspective = false;
      c.xmag = float(o.xmag);
      c.ymag = float(o.ymag);
      c.znear = float(o.znear);
      c.zfar = float(o.zfar);
      if (!(c.ymag != 0.0f && std::isfinite(c.ymag)) || !(c.znear >= 0.0f) || !(c.zfar > c.znear) ||
          !std::isfinite(c.zfar)) {
        m_reader.error(cw, fmt::format("orthographic ymag {}, znear {}, zfar {} must satisfy "
                                       "ymag != 0 and 0 <= znear < zfar",
                                       c.ymag, c.znear, c.zfar));
        return;
      }
    } else {
      m_reader.error(cw, fmt::format("unknown camera type \"{}\"", src.type));
      return;
    }
    m_out.cameras.push_back(std::move(c));
  }

  void add_light(int index, const tinygltf::Value& ext, const mat4& world) {
    const std::string where = fmt::format("nodes[{}].extensions.KHR_lights_punctual", index);
    if (!ext.IsObject() || !ext.Has("light") || !ext.Get("light").IsNumber()) {
      m_reader.error(where, "has no light index");
      return;
    }
    const int li = ext.Get("light").GetNumberAsInt();
    if (li < 0 || size_t(li) >= m_model.lights.size()) {
      m_reader.error(where, fmt::format("light {} does not exist (the file has {})", li,
                                        plural(m_model.lights.size(), "light")));
      return;
    }
    const tinygltf::Light& src = m_model.lights[size_t(li)];
    const std::string lw = fmt::format("extensions.KHR_lights_punctual.lights[{}]", li);
    GltfLight l;
    l.name = src.name.empty() ? m_segment[size_t(index)] : src.name;
    l.node = index;
    if (src.type == "directional") {
      l.type = GltfLightType::directional;
    } else if (src.type == "point") {
      l.type = GltfLightType::point;
    } else if (src.type == "spot") {
      l.type = GltfLightType::spot;
    } else {
      m_reader.error(lw, fmt::format("unknown light type \"{}\"", src.type));
      return;
    }
    if (!src.color.empty()) {
      if (src.color.size() != 3 || !all_finite(src.color) || src.color[0] < 0 || src.color[1] < 0 ||
          src.color[2] < 0) {
        m_reader.error(lw, "color must be 3 finite numbers, none negative");
        return;
      }
      l.color = vec3(float(src.color[0]), float(src.color[1]), float(src.color[2]));
    }
    l.intensity = float(src.intensity);
    l.range = float(src.range);
    if (!(l.intensity >= 0.0f) || !std::isfinite(l.intensity)) {
      m_reader.error(lw, fmt::format("intensity {} must be a finite number >= 0", l.intensity));
      return;
    }
    if (!(l.range >= 0.0f) || !std::isfinite(l.range)) {
      m_reader.error(lw, fmt::format("range {} must be a finite number > 0", l.range));
      return;
    }
    if (l.type == GltfLightType::spot) {
      l.inner_cone = float(src.spot.innerConeAngle);
      l.outer_cone = float(src.spot.outerConeAngle);
      constexpr float kHalfPi = 1.57079632679489662f;
      if (!(l.inner_cone >= 0.0f && l.inner_cone < l.outer_cone && l.outer_cone <= kHalfPi)) {
        m_reader.error(lw, fmt::format("cone angles {} and {} must satisfy "
                                       "0 <= innerConeAngle < outerConeAngle <= pi/2",
                                       l.inner_cone, l.outer_cone));
        return;
      }
    }
    l.position = vec3(world * vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const vec3 d = vec3(world * vec4(0.0f, 0.0f, -1.0f, 0.0f));
    const float len = glm::length(d);
    if (!(len > 0.0f) || !std::isfinite(len)) {
      m_reader.error(where, "the node's transform collapses the light's direction");
      return;
    }
    l.direction = d / len;
    m_out.lights.push_back(std::move(l));
  }

  const tinygltf::Model& m_model;
  Reader m_reader;
  Diagnostics& m_diags;
  GltfModel m_out;
  std::vector<int> m_parent;
  std::vector<std::string> m_segment;
  std::vector<std::string> m_root_path;  // ancestors of a selected node
  std::vector<std::string> m_path;       // segments of the nodes being visited
  mat4 m_root_parent_world{1.0f};
  std::map<std::tuple<int, int, int, int, int>, std::optional<size_t>> m_geometry_of;
  std::set<std::pair<int, int>> m_warned_mode;
  size_t m_textured = 0;
  bool m_skinned = false;
};

}  // namespace

bool is_glb_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  return in.read(reinterpret_cast<char*>(magic), 4) && read_u32(magic) == kGlbMagic;
}

std::optional<GltfModel> load_gltf(const std::string& path, const GltfLoadOptions& options,
                                   FileLoc loc, Diagnostics& diags) {
  std::vector<unsigned char> bytes;
  std::string why;
  if (!read_file(path, bytes, why)) {
    diags.error(loc, fmt::format("cannot read glTF file \"{}\": {}", path, why));
    return std::nullopt;
  }
  const bool binary = bytes.size() >= 4 && read_u32(bytes.data()) == kGlbMagic;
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
  return Loader(model, path, loc, diags).run(options);
}

}  // namespace glint::io
