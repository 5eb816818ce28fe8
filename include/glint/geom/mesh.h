// An indexed triangle mesh in object space, plus the derived data the renderer reuses
// (face normals, adjacency). Immutable once built. Does not know about transforms or shading.
#pragma once

#include <cstdint>
#include <vector>

#include "glint/core/math.h"

namespace glint::geom {

struct Mesh {
  std::vector<vec3> positions;
  std::vector<vec3> normals;       // one per position (smooth vertex normals), unit length
  std::vector<uint32_t> indices;   // 3 per triangle, counter-clockwise seen from the front
  std::vector<vec3> face_normals;  // one per triangle: normalize(cross(b - a, c - a)), unit length
  // Per-vertex colour (linear RGB), one per position, or empty: none. Where present it
  // replaces the material's ambient and diffuse at the vertex (GL_COLOR_MATERIAL with
  // GL_AMBIENT_AND_DIFFUSE; format/SPEC.md section 14).
  std::vector<vec3> colors;

  size_t triangle_count() const { return indices.size() / 3; }
  size_t vertex_count() const { return positions.size(); }
};

}  // namespace glint::geom
