// Tessellates glint's primitives into indexed meshes in object space. The icosphere, plane
// and cube reproduce glref's tessellation exactly (same vertices, indices and winding; see
// ../shared/tools/glref/README.md "Tessellation"), so images can be compared pixel for pixel.
// Every mesh comes back with smooth vertex normals and face normals filled in.
// Does not transform, light or validate user input: callers check the ranges below and
// report errors at the input's location. Out-of-range counts are clamped into range here
// (never UB, never a crash), which is a safety net, not a substitute for validation.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "glint/geom/mesh.h"
#include "glint/geom/normals.h"

namespace glint::geom {

// Limits on tessellation so that a typo cannot ask for billions of triangles.
inline constexpr int kMaxIcosphereSubdiv = 8;     // 1,310,720 triangles
inline constexpr int kMaxGridSubdiv = 4096;       // plane/cube: 4096² quads per face
inline constexpr int kMaxRadialSegments = 65536;  // uv sphere, cylinder, cone, torus
inline constexpr int kMinRadialSegments = 3;      // fewer cannot enclose a volume
// uv sphere segments × rings, torus major × minor: 16M vertices (~1 GB with normals and
// indices); callers check the product too, as two maximal counts overflow 32-bit indices.
inline constexpr int64_t kMaxRadialVertices = int64_t(1) << 24;
static_assert(kMaxRadialVertices < (int64_t(1) << 32), "vertex indices are uint32_t");
static_assert(6 * int64_t(kMaxGridSubdiv + 1) * (kMaxGridSubdiv + 1) < (int64_t(1) << 32),
              "cube vertex indices must fit in uint32_t");

enum class SphereNormals {
  exact,     // the unit position vector
  averaged,  // normalised unweighted sum of adjacent face normals (glref's normals)
};

// Icosahedron subdivided `subdiv` times (×4 faces per level), vertices pushed to the unit
// sphere. 20·4^n triangles, 10·4^n + 2 vertices.
Mesh icosphere(int subdiv, SphereNormals normals = SphereNormals::averaged);

// y = 0, x,z in [-1, 1], front +y, an n×n grid of quads (glref's vertex and index order).
Mesh plane(int subdiv);

// [-1, 1]³, each face an n×n grid with its own vertices (hard edges).
Mesh cube(int subdiv);

// The analytic shapes below are CCW seen from outside and carry exact analytic normals
// (computed in double). Angle 0 around y is +z, increasing towards +x. They do not repeat
// a seam vertex, so adjacency by index sees a closed surface (except where noted).

// Unit sphere with `segments` (>= 3) around y and `rings` (>= 2) from pole to pole: one
// vertex per pole, rings - 1 latitude rings; normals = positions.
Mesh uv_sphere(int segments, int rings);

// Radius 1, y in [-1, 1], capped; caps have their own vertices (hard rim). Side normals
// (sin a, 0, cos a), cap normals ±y.
Mesh cylinder(int segments);
// Apex at y = 1, base radius 1 at y = -1, capped (own vertices, normal -y). Side normals
// (2 sin a, 1, 2 cos a)/√5; the apex has no normal, so every side triangle has its own apex
// vertex with the normal at the middle of its segment (weld by position for adjacency).
Mesh cone(int segments);
// Around y; `major` radius of the ring, `minor` of the tube; both counts >= 3.
Mesh torus(int major_segments, int minor_segments, float major, float minor);

// x,z in [-1, 1]; height y = f(x, z) sampled on the plane's n×n grid (same vertex and index
// order as plane()); normals from the grid (averaged face normals, as glref's).
Mesh heightfield(int subdiv, const std::function<float(float, float)>& f);
// Calls `visit(x, z)` at every grid vertex of heightfield(subdiv, f), with the same floats and
// in the order heightfield calls f: to evaluate the heights without making the mesh.
void heightfield_grid(int subdiv, const std::function<void(float, float)>& visit);
// The same from a row-major image of heights (width × height samples, width along x,
// top row = z = -1). Fewer than 2×2 samples, or a short vector, gives an empty mesh.
Mesh heightfield(const std::vector<float>& heights, int width, int height);

// A user's triangles. When `normals` is empty they are computed with `weighting` and
// `crease_angle_deg` (compute_vertex_normals, which may add vertices at creases); otherwise
// they are used as given. Throws glint::Error when the index count is not a multiple of 3,
// an index is >= positions.size(), or normals.size() != positions.size() (the glTF reader
// turns that into a diagnostic at its boundary).
Mesh triangle_mesh(std::vector<vec3> positions, std::vector<uint32_t> indices,
                   std::vector<vec3> normals, NormalWeighting weighting = NormalWeighting::uniform,
                   float crease_angle_deg = 180.0f);

}  // namespace glint::geom
