// Mesh primitives (glTF 2.0 §3.7.2) as triangle geometry: POSITION, NORMAL and COLOR_0 read
// through the checked Reader, indices checked against the vertex count, strips and fans
// converted to triangle lists, points and lines skipped with a warning. A primitive's
// geometry is read once per distinct (mode, accessors) and shared by its instances.
#include <fmt/format.h>

#include <limits>

#include "io/gltf/loader.h"

namespace glint::io::gltf {
namespace {

std::vector<vec3> to_vec3(const std::vector<float>& f) {
  std::vector<vec3> v(f.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return v;
}

// Triangle list from a primitive's vertex sequence (glTF 2.0 §3.7.2.1).
std::vector<uint32_t> triangles(const std::vector<uint32_t>& seq, int mode) {
  std::vector<uint32_t> t;
  const size_t n = seq.size();
  if (mode == kModeTriangles) return seq;
  if (n < 3) return t;
  t.reserve(3 * (n - 2));
  for (size_t i = 0; i + 2 < n; ++i) {
    if (mode == kModeTriangleStrip) {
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
    case kModePoints:
      return "POINTS";
    case kModeLines:
      return "LINES";
    case kModeLineLoop:
      return "LINE_LOOP";
    case kModeLineStrip:
      return "LINE_STRIP";
  }
  return nullptr;
}

}  // namespace

void Loader::add_mesh(int index, const Node& n, const mat4& world) {
  if (size_t(n.mesh) >= m_doc.meshes.size() || n.mesh < 0) {
    m_reader.error(fmt::format("nodes[{}].mesh", index),
                   fmt::format("mesh {} does not exist (the file has {})", n.mesh,
                               plural(m_doc.meshes.size(), "mesh")));
    return;
  }
  // A skinned mesh ignores its node's transform (glTF 2.0 §3.7.3.1); without skinning it
  // is drawn where its vertices are, the bind pose.
  const bool skinned = n.skin >= 0;
  m_skinned = m_skinned || skinned;
  const Mesh& mesh = m_doc.meshes[size_t(n.mesh)];
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const Primitive& prim = mesh.primitives[p];
    const std::string where = fmt::format("meshes[{}].primitives[{}]", n.mesh, p);
    const int mode = prim.mode < 0 ? kModeTriangles : prim.mode;
    if (const char* skipped = skipped_mode_name(mode)) {
      if (m_warned_mode.insert({n.mesh, int(p)}).second)
        m_reader.warning(where, fmt::format("{} primitive skipped (glint draws triangles "
                                            "only)",
                                            skipped));
      continue;
    }
    if (mode != kModeTriangles && mode != kModeTriangleStrip && mode != kModeTriangleFan) {
      m_reader.error(where, fmt::format("mode {} is not a glTF primitive mode", mode));
      continue;
    }
    if (prim.material < -1 || prim.material >= int(m_doc.materials.size())) {
      m_reader.error(where + ".material",
                     fmt::format("material {} does not exist (the file has {})", prim.material,
                                 plural(m_doc.materials.size(), "material")));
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

int Loader::attribute(const Primitive& prim, const char* semantic) const {
  auto it = prim.attributes.find(semantic);
  return it == prim.attributes.end() ? -1 : it->second;
}

// The geometry of a primitive, read once per distinct (mode, accessors) key.
std::optional<size_t> Loader::geometry(int mesh, int p, const Primitive& prim, int mode,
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

std::optional<size_t> Loader::read_geometry(int mesh, int p, const Primitive& prim, int mode,
                                            int pos, int nrm, int col, const std::string& where) {
  if (pos < 0) {
    m_reader.error(where, "no POSITION attribute");
    return std::nullopt;
  }
  // A Draco primitive whose extension is not required may still lack the uncompressed
  // fallback: its POSITION accessor then has neither data nor sparse values.
  if (prim.draco && pos < int(m_doc.accessors.size())) {
    const Accessor& a = m_doc.accessors[size_t(pos)];
    if (a.bufferView < 0 && !a.sparse) {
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
      m_reader.error(where, fmt::format("COLOR_0 has {}, POSITION {}", plural(nc, "element"), nv));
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
        m_reader.error(where, fmt::format("index {} out of range for {}", i, plural(nv, "vertex")));
        return std::nullopt;
      }
    }
  } else if (prim.indices < -1) {
    m_reader.error(where + ".indices",
                   fmt::format("accessor {} does not exist (the file has {})", prim.indices,
                               plural(m_doc.accessors.size(), "accessor")));
    return std::nullopt;
  } else {
    if (nv > std::numeric_limits<uint32_t>::max()) return std::nullopt;  // kMax... bounds it
    seq.resize(nv);
    for (size_t i = 0; i < nv; ++i) seq[i] = uint32_t(i);
  }
  if (mode == kModeTriangles && seq.size() % 3 != 0) {
    m_reader.error(where, fmt::format("{} do not make whole triangles",
                                      plural(seq.size(), indexed ? "index" : "vertex")));
    return std::nullopt;
  }
  g.indices = triangles(seq, mode);
  m_out.geometries.push_back(std::move(g));
  return m_out.geometries.size() - 1;
}

}  // namespace glint::io::gltf
