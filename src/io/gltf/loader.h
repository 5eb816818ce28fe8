// The conversion of a glTF document (document.h) into GltfModel's records: one Loader per
// load, its work split by concept over the files of src/io/gltf/ (materials.cpp, nodes.cpp,
// primitives.cpp, cameras_lights.cpp; load_gltf.cpp runs them). Every read of a buffer goes
// through `Reader`; every index into the document is checked where it is followed.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "glint/io/gltf.h"
#include "io/gltf/document.h"
#include "io/gltf/reader.h"

namespace glint::io::gltf {

inline bool all_finite(const std::vector<double>& v) {
  for (double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

class Loader {
 public:
  Loader(const Document& doc, const std::string& path, FileLoc loc, Diagnostics& diags)
      : m_doc(doc), m_reader(doc, path, loc, diags), m_diags(diags) {
    m_out.path = path;
  }

  std::optional<GltfModel> run(const GltfLoadOptions& options);

 private:
  // load_gltf.cpp
  void check_required_extensions();
  // materials.cpp
  void read_materials();
  // nodes.cpp
  bool check_hierarchy();
  void name_nodes();
  bool select_roots(const GltfLoadOptions& options, std::vector<int>& roots);
  bool local_matrix(int index, mat4& out);
  void visit(int index, const mat4& parent_world, size_t depth);
  std::vector<std::string> full_path() const;
  // primitives.cpp
  void add_mesh(int index, const Node& n, const mat4& world);
  int attribute(const Primitive& prim, const char* semantic) const;
  std::optional<size_t> geometry(int mesh, int p, const Primitive& prim, int mode,
                                 const std::string& where);
  std::optional<size_t> read_geometry(int mesh, int p, const Primitive& prim, int mode, int pos,
                                      int nrm, int col, const std::string& where);
  // cameras_lights.cpp
  void add_camera(int index, const Node& n, const mat4& world);
  void add_light(int index, const Node& n, const mat4& world);

  const Document& m_doc;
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

}  // namespace glint::io::gltf
