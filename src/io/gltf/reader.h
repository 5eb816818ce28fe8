// Checked reads of a glTF document's accessors: every buffer view, byte range, stride and
// sparse index is checked before a byte is read, and each problem is a located error naming
// the glTF element (`truck.glb: accessors[4]: ...`). Decodes components (normalized
// integers as glTF 2.0 §3.11 maps them) and applies sparse substitution. Does not know what
// an attribute means beyond its allowed types (AttributeRule).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "io/gltf/document.h"

namespace glint::io::gltf {

// "1 mesh", "2 meshes": the English plural of the few words used in messages.
std::string plural(uint64_t n, std::string_view word);

// Which attribute an accessor is read for, and what it may hold.
// Integer components (normalized or not, KHR_mesh_quantization) are accepted for all three;
// 32-bit integers are not a glTF attribute type.
struct AttributeRule {
  const char* semantic;
  int min_components, max_components;
  const char* expected;  // the types allowed, for messages
};
inline constexpr AttributeRule kPosition{"POSITION", 3, 3, "VEC3"};
inline constexpr AttributeRule kNormal{"NORMAL", 3, 3, "VEC3"};
inline constexpr AttributeRule kColor{"COLOR_0", 3, 4, "VEC3 or VEC4"};

// A checked, contiguous run of `count` elements of `element_bytes` each, `stride` apart.
struct Span {
  const unsigned char* base = nullptr;
  uint64_t stride = 0;
};

class Reader {
 public:
  Reader(const Document& doc, const std::string& path, FileLoc loc, Diagnostics& diags)
      : m_doc(doc), m_path(path), m_loc(loc), m_diags(diags) {}

  void error(const std::string& element, const std::string& message) {
    error_at(m_loc, element, message);
  }
  // At `loc` (the scene-file value that named the element) when it is known, else the entry.
  void error_at(FileLoc loc, const std::string& element, const std::string& message);
  void warning(const std::string& element, const std::string& message);
  void file_warning(const std::string& message);

  // Checks that `index` names an accessor; `where` is the referring element.
  const Accessor* accessor(int index, const std::string& where);

  // The bytes of bufferView `view`, from `offset`, for `count` elements of `element_bytes`
  // `stride` apart (0: tight). `what` names the accessor part for messages.
  bool span(int view, uint64_t offset, uint64_t count, uint64_t element_bytes, bool strided,
            const std::string& what, Span& out);

  // Counts `count` elements against the file's read budget (kMaxElementsPerFile).
  bool take_budget(uint64_t count, const std::string& what);

  // Reads accessor `index` as floats, `components` per element (the accessor's own width,
  // which `rule` bounds). Applies sparse substitution.
  bool floats(int index, const AttributeRule& rule, const std::string& where,
              std::vector<float>& out, int& components);

  bool indices(int index, const std::string& where, std::vector<uint32_t>& out);

 private:
  // The element numbers a sparse accessor replaces, each checked against the accessor's count.
  bool sparse_indices(const Accessor& a, const std::string& name, std::vector<uint32_t>& at);

  const Document& m_doc;
  const std::string& m_path;
  FileLoc m_loc;
  Diagnostics& m_diags;
  uint64_t m_elements_read = 0;
};

}  // namespace glint::io::gltf
