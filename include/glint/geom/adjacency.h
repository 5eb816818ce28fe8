// Mesh adjacency: the faces around each vertex and the one or two faces of each edge. Built
// once per mesh; used by normal averaging, creases and the edge-line (silhouette/crease) pass.
#pragma once

#include <cstdint>
#include <vector>

#include "glint/geom/mesh.h"

namespace glint::geom {

inline constexpr uint32_t kNoFace = 0xffffffffu;

struct Edge {
  uint32_t v0 = 0, v1 = 0;  // v0 <= v1 (equal only for a degenerate triangle's collapsed edge)
  uint32_t face0 = kNoFace, face1 = kNoFace;  // the two lowest face indices; face0 < face1
  bool non_manifold = false;                  // more than two faces share it

  bool boundary() const { return face1 == kNoFace; }  // only one face
};

struct Adjacency {
  // Faces around vertex v: vertex_faces[vertex_face_start[v] .. vertex_face_start[v + 1]).
  std::vector<uint32_t> vertex_face_start;
  std::vector<uint32_t> vertex_faces;
  std::vector<Edge> edges;  // sorted by (v0, v1)
  // The three edges of face f: face_edges[3 f + k] is the edge from corner k to k + 1.
  std::vector<uint32_t> face_edges;
};

// Adjacency by vertex index. Positions that coincide but have different indices (the hard
// edges of a cube) are different vertices; pass weld = true to join them by position
// (bit-identical floats, -0 == +0). Welded, every copy of a position lists all the faces of
// that position, and edges name the lowest index of each position. Face lists are in
// ascending face order; a degenerate face appears once per distinct vertex.
Adjacency build_adjacency(const Mesh& mesh, bool weld_by_position = false);

}  // namespace glint::geom
