// Face and vertex normals of indexed meshes: averaging adjacent face normals (uniform,
// area- or angle-weighted) with an optional crease angle that splits vertices at sharp
// edges. Does not tessellate.
#pragma once

#include "glint/geom/mesh.h"

namespace glint::geom {

enum class NormalWeighting { uniform, area, angle };

// Fills mesh.face_normals (normalize(cross(b - a, c - a)), computed in double from the float
// positions, as glref's faceNormal()). A degenerate triangle gets (0, 0, 0).
void compute_face_normals(Mesh& mesh);

// Fills mesh.face_normals, then mesh.normals from them: normalize(Σ w · face normal) over the
// faces using the vertex, in double, w = 1 (uniform; bit-exact with glref's buildPrimitive),
// the triangle's area (area) or its interior angle at the vertex (angle; independent of how
// a polygon was triangulated). Degenerate faces add nothing; a vertex with no usable face
// gets its first face's normal or +z, so every normal is unit length.
// With a crease angle below 180°, each corner averages only the faces around its vertex
// whose normals are within the angle of its own face's; corners of a vertex that come out
// different get copies of the vertex (positions appended, indices rewritten; the first group
// keeps the original index, so a mesh without creases keeps its vertices and indices).
void compute_vertex_normals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::uniform,
                            float crease_angle_deg = 180.0f);

}  // namespace glint::geom
