#include "io/gltf/reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "glint/io/gltf.h"

namespace glint::io::gltf {

namespace {

// glTF's largest byteStride (glTF 2.0 §5.11.4); also keeps count * stride far from overflow.
constexpr uint64_t kMaxByteStride = 252;
// Elements read from all accessors of one file together (2^27, the scene's triangle budget):
// a small file of zero-filled accessors cannot allocate more than a few gigabytes.
constexpr uint64_t kMaxElementsPerFile = uint64_t(1) << 27;
static_assert(kMaxGltfAccessorCount <= kMaxElementsPerFile);

int component_bytes(int component_type) {
  switch (component_type) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
  }
  return 0;
}

// One component as float, normalized integers mapped as glTF 2.0 §3.11 specifies.
float component_value(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case kFloat: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case kByte: {
      const float c = float(int8_t(p[0]));
      return normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case kUnsignedByte:
      return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case kShort: {
      int16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? std::max(float(s) / 32767.0f, -1.0f) : float(s);
    }
    case kUnsignedShort: {
      uint16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? float(s) / 65535.0f : float(s);
    }
  }
  return 0.0f;
}

uint32_t index_value(const unsigned char* p, int component_type) {
  switch (component_type) {
    case kUnsignedByte:
      return p[0];
    case kUnsignedShort: {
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
  return t == kUnsignedByte || t == kUnsignedShort || t == kUnsignedInt;
}

}  // namespace

// "1 mesh", "2 meshes": the English plural of the few words used in messages.
std::string plural(uint64_t n, std::string_view word) {
  if (n == 1) return fmt::format("1 {}", word);
  if (word == "vertex") return fmt::format("{} vertices", n);
  if (word == "index") return fmt::format("{} indices", n);
  if (word == "mesh") return fmt::format("{} meshes", n);
  return fmt::format("{} {}s", n, word);
}

void Reader::error_at(FileLoc loc, const std::string& element, const std::string& message) {
  m_diags.error(loc.file == FileLoc::kNoFile ? m_loc : loc,
                fmt::format("{}: {}: {}", m_path, element, message));
}

void Reader::warning(const std::string& element, const std::string& message) {
  m_diags.warning(m_loc, fmt::format("{}: {}: {}", m_path, element, message));
}

void Reader::file_warning(const std::string& message) {
  m_diags.warning(m_loc, fmt::format("{}: {}", m_path, message));
}

const Accessor* Reader::accessor(int index, const std::string& where) {
  if (index < 0 || size_t(index) >= m_doc.accessors.size()) {
    error(where, fmt::format("accessor {} does not exist (the file has {})", index,
                             plural(m_doc.accessors.size(), "accessor")));
    return nullptr;
  }
  return &m_doc.accessors[size_t(index)];
}

bool Reader::span(int view, uint64_t offset, uint64_t count, uint64_t element_bytes, bool strided,
                  const std::string& what, Span& out) {
  if (view < 0 || size_t(view) >= m_doc.bufferViews.size()) {
    error(what, fmt::format("bufferView {} does not exist (the file has {})", view,
                            plural(m_doc.bufferViews.size(), "buffer view")));
    return false;
  }
  const BufferView& bv = m_doc.bufferViews[size_t(view)];
  const std::string bv_name = fmt::format("bufferViews[{}]", view);
  if (bv.buffer < 0 || size_t(bv.buffer) >= m_doc.buffers.size()) {
    error(bv_name, fmt::format("buffer {} does not exist (the file has {})", bv.buffer,
                               plural(m_doc.buffers.size(), "buffer")));
    return false;
  }
  const std::vector<unsigned char>& data = m_doc.buffers[size_t(bv.buffer)].data;
  if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset) {
    error(bv_name, fmt::format("bytes {} to {} lie outside buffers[{}] ({})", bv.byteOffset,
                               uint64_t(bv.byteOffset) + bv.byteLength, bv.buffer,
                               plural(data.size(), "byte")));
    return false;
  }
  uint64_t stride = element_bytes;
  if (strided && bv.byteStride != 0) {
    if (bv.byteStride > kMaxByteStride) {
      error(bv_name, fmt::format("byteStride {} is larger than glTF's maximum 252", bv.byteStride));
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
      error(what, fmt::format("{} at offset {} need {}, {} has {}", plural(count, "element"),
                              offset, plural(end, "byte"), bv_name, plural(bv.byteLength, "byte")));
      return false;
    }
  }
  out.base = data.data() + bv.byteOffset + offset;
  out.stride = stride;
  return true;
}

bool Reader::take_budget(uint64_t count, const std::string& what) {
  if (count > kMaxGltfAccessorCount || m_elements_read + count > kMaxElementsPerFile) {
    error(what,
          fmt::format("{} elements are more than glint reads from one file ({})", count,
                      count > kMaxGltfAccessorCount ? kMaxGltfAccessorCount : kMaxElementsPerFile));
    return false;
  }
  m_elements_read += count;
  return true;
}

bool Reader::floats(int index, const AttributeRule& rule, const std::string& where,
                    std::vector<float>& out, int& components) {
  const Accessor* a = accessor(index, where);
  if (!a) return false;
  const std::string name = fmt::format("accessors[{}]", index);
  components = component_count(a->type);
  if (components < rule.min_components || components > rule.max_components) {
    error(name,
          fmt::format("{} must be {}, found {}", rule.semantic, rule.expected, type_name(a->type)));
    return false;
  }
  const int cb = component_bytes(a->componentType);
  if (cb == 0 || a->componentType == kUnsignedInt) {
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
  if (a->sparse) {
    std::vector<uint32_t> at;
    Span values;
    if (!sparse_indices(*a, name, at) ||
        !span(a->sparse_values.bufferView, uint64_t(std::max(a->sparse_values.byteOffset, 0)),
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

bool Reader::indices(int index, const std::string& where, std::vector<uint32_t>& out) {
  const Accessor* a = accessor(index, where);
  if (!a) return false;
  const std::string name = fmt::format("accessors[{}]", index);
  if (a->type != AccessorType::scalar) {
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
  if (a->sparse) {
    std::vector<uint32_t> at;
    Span values;
    if (!sparse_indices(*a, name, at) ||
        !span(a->sparse_values.bufferView, uint64_t(std::max(a->sparse_values.byteOffset, 0)),
              at.size(), uint64_t(cb), false, name + ".sparse.values", values))
      return false;
    for (size_t k = 0; k < at.size(); ++k)
      out[at[k]] = index_value(values.base + k * size_t(cb), a->componentType);
  }
  return true;
}

bool Reader::sparse_indices(const Accessor& a, const std::string& name, std::vector<uint32_t>& at) {
  const std::string where = name + ".sparse";
  const auto& si = a.sparse_indices;
  if (a.sparse_count < 1 || uint64_t(a.sparse_count) > a.count) {
    error(where, fmt::format("count {} must be between 1 and the accessor's count {}",
                             a.sparse_count, a.count));
    return false;
  }
  if (!is_index_type(si.componentType)) {
    error(where + ".indices",
          fmt::format("componentType {} is not an index type", si.componentType));
    return false;
  }
  const int cb = component_bytes(si.componentType);
  Span s;
  if (!take_budget(uint64_t(a.sparse_count), where) ||
      !span(si.bufferView, uint64_t(std::max(si.byteOffset, 0)), uint64_t(a.sparse_count),
            uint64_t(cb), false, where + ".indices", s))
    return false;
  at.resize(size_t(a.sparse_count));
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

}  // namespace glint::io::gltf
