#include "glint/geom/adjacency.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace glint::geom {
namespace {

struct PositionKey {
  uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = k.x * 0x9e3779b97f4a7c15ull;
    h ^= (h >> 29) ^ (uint64_t(k.y) * 0xbf58476d1ce4e5b9ull);
    h ^= (h >> 31) ^ (uint64_t(k.z) * 0x94d049bb133111ebull);
    return size_t(h ^ (h >> 32));
  }
};

PositionKey key_of(vec3 p) {
  // -0 and +0 are the same position.
  for (int i = 0; i < 3; ++i)
    if (p[i] == 0.0f) p[i] = 0.0f;
  PositionKey k;
  std::memcpy(&k, &p, sizeof k);
  return k;
}

// Vertex v -> the lowest index with bit-identical position (or v itself without welding).
std::vector<uint32_t> canonical_vertices(const Mesh& mesh, bool weld) {
  std::vector<uint32_t> canon(mesh.vertex_count());
  for (size_t v = 0; v < canon.size(); ++v) canon[v] = uint32_t(v);
  if (!weld) return canon;
  std::unordered_map<PositionKey, uint32_t, PositionHash> first;
  first.reserve(canon.size());
  for (size_t v = 0; v < canon.size(); ++v)
    canon[v] = first.try_emplace(key_of(mesh.positions[v]), uint32_t(v)).first->second;
  return canon;
}

struct HalfEdge {
  uint64_t key;     // v0 << 32 | v1, v0 <= v1
  uint32_t corner;  // 3 f + k
};

}  // namespace

Adjacency build_adjacency(const Mesh& mesh, bool weld_by_position) {
  const size_t nv = mesh.vertex_count();
  const size_t nt = mesh.triangle_count();
  const std::vector<uint32_t> canon = canonical_vertices(mesh, weld_by_position);
  Adjacency adj;

  // Faces around each canonical vertex, ascending, a face once even if degenerate.
  std::vector<uint32_t> count(nv + 1, 0);
  auto for_each_distinct = [&](size_t t, auto&& fn) {
    const uint32_t a = canon[mesh.indices[3 * t]], b = canon[mesh.indices[3 * t + 1]],
                   c = canon[mesh.indices[3 * t + 2]];
    fn(a);
    if (b != a) fn(b);
    if (c != a && c != b) fn(c);
  };
  for (size_t t = 0; t < nt; ++t) for_each_distinct(t, [&](uint32_t v) { ++count[v + 1]; });
  for (size_t v = 0; v < nv; ++v) count[v + 1] += count[v];
  std::vector<uint32_t> canon_faces(count[nv]);
  {
    std::vector<uint32_t> fill(count.begin(), count.end() - 1);
    for (size_t t = 0; t < nt; ++t)
      for_each_distinct(t, [&](uint32_t v) { canon_faces[fill[v]++] = uint32_t(t); });
  }
  if (!weld_by_position) {
    adj.vertex_face_start = std::move(count);
    adj.vertex_faces = std::move(canon_faces);
  } else {
    // Every copy of a position lists the faces of the position.
    adj.vertex_face_start.resize(nv + 1);
    adj.vertex_face_start[0] = 0;
    for (size_t v = 0; v < nv; ++v)
      adj.vertex_face_start[v + 1] =
          adj.vertex_face_start[v] + (count[canon[v] + 1] - count[canon[v]]);
    adj.vertex_faces.reserve(adj.vertex_face_start[nv]);
    for (size_t v = 0; v < nv; ++v)
      adj.vertex_faces.insert(adj.vertex_faces.end(), canon_faces.begin() + count[canon[v]],
                              canon_faces.begin() + count[canon[v] + 1]);
  }

  // Edges: sort the 3 nt corner edges by (v0, v1, face) and merge equal keys.
  std::vector<HalfEdge> half(3 * nt);
  for (size_t c = 0; c < 3 * nt; ++c) {
    const size_t t = c / 3;
    uint32_t a = canon[mesh.indices[c]];
    uint32_t b = canon[mesh.indices[3 * t + (c % 3 + 1) % 3]];
    if (a > b) std::swap(a, b);
    half[c] = {uint64_t(a) << 32 | b, uint32_t(c)};
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.corner < y.corner;
  });
  adj.face_edges.assign(3 * nt, 0);
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    Edge e;
    e.v0 = uint32_t(half[i].key >> 32);
    e.v1 = uint32_t(half[i].key & 0xffffffffu);
    uint32_t faces = 0;
    uint32_t last_face = kNoFace;
    const uint32_t index = uint32_t(adj.edges.size());
    for (; j < half.size() && half[j].key == half[i].key; ++j) {
      const uint32_t f = half[j].corner / 3;
      adj.face_edges[half[j].corner] = index;
      if (f == last_face) continue;  // a degenerate face touching the edge twice counts once
      last_face = f;
      if (faces == 0)
        e.face0 = f;
      else if (faces == 1)
        e.face1 = f;
      ++faces;
    }
    e.non_manifold = faces > 2;
    adj.edges.push_back(e);
    i = j;
  }
  return adj;
}

}  // namespace glint::geom
