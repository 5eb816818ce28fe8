// Edge classification for line drawing: which edges of a mesh are silhouettes, creases or
// boundaries from one view. Reads the mesh and its adjacency; does not project, clip or draw
// (raster/lines.h draws the segments), and knows no camera beyond an eye point or direction.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "glint/geom/adjacency.h"
#include "glint/geom/mesh.h"

namespace glint::geom {

// Kinds of an edge, as bits: an edge can be a silhouette and a crease at once.
inline constexpr uint8_t kEdgeSilhouette = 1u << 0;
inline constexpr uint8_t kEdgeCrease = 1u << 1;
inline constexpr uint8_t kEdgeBoundary = 1u << 2;

// Where the eye is, in the mesh's own (object) space: the space of Mesh::positions and
// Mesh::face_normals. A caller with a model matrix M passes inverse(M) applied to the world eye
// point (perspective) or to the world direction toward the eye (orthographic). The sign of
// (eye - p)·n is invariant under any invertible affine M (the normal transforms by the inverse
// transpose, the vector by M's linear part, and a mirror flips both normals of an edge), so the
// silhouette set is exact without transforming a single normal.
struct EdgeView {
  bool orthographic = false;
  vec3 eye{0.0f};                     // perspective: the eye position
  vec3 toward_eye{0.0f, 0.0f, 1.0f};  // orthographic: from the scene toward the eye; any length
};

struct EdgeQuery {
  EdgeView view;
  bool silhouette = true;
  bool boundary = true;
  // Crease where the two face normals are more than this many degrees apart (n1·n2 < cos θ):
  // 0 marks every non-flat edge, 180 none. Note Blender's crease angle is the dihedral angle,
  // 180° - θ. std::nullopt turns creases off. Measured on object-space normals, so the crease
  // set is the model's own and a non-uniform scale does not change it.
  std::optional<float> crease_angle_deg;
};

struct ClassifiedEdge {
  uint32_t edge = 0;  // index into Adjacency::edges
  uint8_t kinds = 0;  // kEdge* bits, never 0 in classify_edges' output
};

// Classifies every edge of `adjacency` (built from `mesh`; for a mesh with hard edges such as
// the cube, built with weld_by_position = true, or its edges are all boundaries):
// - silhouette: two faces and (e·n1)(e·n2) <= 0, e = eye - (a point of the edge) under
//   perspective, toward_eye under orthographic projection. Any point of a face's plane gives
//   the same sign, so each face's e·n is evaluated once, at its first corner: all edges of a
//   face agree on its facing (no rounding can flip it from one edge to the next) and
//   silhouette loops close. An edge-on face (e·n = 0) makes all of its edges silhouettes, as
//   the <= of the definition says.
// - crease: two faces and n1·n2 < cos θ.
// - boundary: one face.
// A non-manifold edge is classified from its two lowest faces (the ones Adjacency keeps); a
// collapsed edge (v0 == v1) is never reported. NaN normals classify as nothing.
// `out` is cleared, then gets the edges with at least one enabled kind, in edge index order.
// Parallel over fixed chunks of edges in oneTBB's current arena, linear in the edge count;
// the result does not depend on the number of threads.
void classify_edges(const Mesh& mesh, const Adjacency& adjacency, const EdgeQuery& query,
                    std::vector<ClassifiedEdge>& out);

std::vector<ClassifiedEdge> classify_edges(const Mesh& mesh, const Adjacency& adjacency,
                                           const EdgeQuery& query);

}  // namespace glint::geom
