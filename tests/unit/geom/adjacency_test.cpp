#include "glint/geom/adjacency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "glint/geom/primitives.h"

namespace glint::geom {
namespace {

Mesh mesh_of(std::vector<vec3> p, std::vector<uint32_t> i) {
  Mesh m;
  m.positions = std::move(p);
  m.indices = std::move(i);
  return m;
}

std::vector<uint32_t> faces_of(const Adjacency& a, uint32_t v) {
  return {a.vertex_faces.begin() + a.vertex_face_start[v],
          a.vertex_faces.begin() + a.vertex_face_start[v + 1]};
}

// Invariants every adjacency must satisfy, checked against the mesh itself.
void expect_consistent(const Mesh& m, const Adjacency& a) {
  ASSERT_EQ(a.vertex_face_start.size(), m.vertex_count() + 1);
  ASSERT_EQ(a.face_edges.size(), m.indices.size());
  for (size_t i = 1; i < a.edges.size(); ++i)
    EXPECT_LT(std::pair(a.edges[i - 1].v0, a.edges[i - 1].v1),
              std::pair(a.edges[i].v0, a.edges[i].v1));
  for (size_t f = 0; f < m.triangle_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Edge& e = a.edges[a.face_edges[3 * f + k]];
      const uint32_t p = m.indices[3 * f + k], q = m.indices[3 * f + (k + 1) % 3];
      EXPECT_EQ(std::min(p, q), e.v0);
      EXPECT_EQ(std::max(p, q), e.v1);
      EXPECT_TRUE(e.face0 == f || e.face1 == f || e.non_manifold);
      const auto fp = faces_of(a, p);
      EXPECT_NE(std::find(fp.begin(), fp.end(), f), fp.end());
    }
}

TEST(Adjacency, Tetrahedron) {
  const Mesh m = mesh_of({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                         {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2});
  const Adjacency a = build_adjacency(m);
  expect_consistent(m, a);
  ASSERT_EQ(a.edges.size(), 6u);
  for (const Edge& e : a.edges) {
    EXPECT_FALSE(e.boundary());
    EXPECT_FALSE(e.non_manifold);
    EXPECT_LT(e.face0, e.face1);
  }
  EXPECT_EQ(a.edges[0].v0, 0u);
  EXPECT_EQ(a.edges[0].v1, 1u);
  EXPECT_EQ(a.edges[0].face0, 0u);  // (0,1,2) and (0,3,1)
  EXPECT_EQ(a.edges[0].face1, 1u);
  EXPECT_EQ(faces_of(a, 0), (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(faces_of(a, 3), (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(a.face_edges[0], 0u);  // face 0, corner 0 -> 1: edge (0,1)
}

TEST(Adjacency, QuadHasFourBoundaryEdgesAndOneInterior) {
  const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 3});
  const Adjacency a = build_adjacency(m);
  expect_consistent(m, a);
  ASSERT_EQ(a.edges.size(), 5u);
  int boundary = 0;
  for (const Edge& e : a.edges) {
    boundary += e.boundary();
    if (!e.boundary()) {
      EXPECT_EQ(e.v0, 0u);
      EXPECT_EQ(e.v1, 2u);
      EXPECT_EQ(e.face0, 0u);
      EXPECT_EQ(e.face1, 1u);
    }
  }
  EXPECT_EQ(boundary, 4);
  EXPECT_EQ(faces_of(a, 1), (std::vector<uint32_t>{0}));
  EXPECT_EQ(faces_of(a, 2), (std::vector<uint32_t>{0, 1}));
}

TEST(Adjacency, GlrefCubeByIndexAndWelded) {
  const Mesh m = cube(1);
  const Adjacency by_index = build_adjacency(m);
  expect_consistent(m, by_index);
  EXPECT_EQ(by_index.edges.size(), 30u);  // 6 faces × (4 sides + 1 diagonal)
  int boundary = 0;
  for (const Edge& e : by_index.edges) boundary += e.boundary();
  EXPECT_EQ(boundary, 24);

  const Adjacency welded = build_adjacency(m, /*weld_by_position=*/true);
  ASSERT_EQ(welded.edges.size(), 18u);  // 12 cube edges + 6 diagonals
  for (const Edge& e : welded.edges) {
    EXPECT_FALSE(e.boundary());
    EXPECT_FALSE(e.non_manifold);
  }
  // Each copy of a corner sees the faces of all three cube faces at that corner.
  std::set<uint32_t> faces_at_corner;
  for (uint32_t f : faces_of(welded, 0)) faces_at_corner.insert(f);
  EXPECT_GE(faces_at_corner.size(), 3u);
  for (size_t v = 0; v < m.vertex_count(); ++v)
    if (m.positions[v] == m.positions[0]) {
      EXPECT_EQ(faces_of(welded, uint32_t(v)), faces_of(welded, 0));
    }
  for (const Edge& e : welded.edges) {  // edges name the first index of each position
    for (uint32_t v : {e.v0, e.v1})
      for (uint32_t u = 0; u < v; ++u) EXPECT_NE(m.positions[u], m.positions[v]);
  }
}

TEST(Adjacency, NonManifoldEdge) {
  // Three triangles on the edge (0, 1).
  const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                         {0, 1, 2, 1, 0, 3, 0, 1, 4});
  const Adjacency a = build_adjacency(m);
  expect_consistent(m, a);
  const Edge& e = a.edges[0];
  EXPECT_EQ(e.v0, 0u);
  EXPECT_EQ(e.v1, 1u);
  EXPECT_TRUE(e.non_manifold);
  EXPECT_EQ(e.face0, 0u);
  EXPECT_EQ(e.face1, 1u);
  EXPECT_EQ(a.face_edges[6], 0u);  // the third face still points at the edge
}

TEST(Adjacency, DegenerateTriangleDoesNotBreakIt) {
  const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 1, 1, 2});
  const Adjacency a = build_adjacency(m);
  ASSERT_EQ(a.face_edges.size(), 6u);
  EXPECT_EQ(faces_of(a, 1), (std::vector<uint32_t>{0, 1}));  // face 1 once
  const Edge& collapsed = a.edges[a.face_edges[3]];
  EXPECT_EQ(collapsed.v0, collapsed.v1);
  const Edge& shared = a.edges[a.face_edges[4]];  // (1, 2), also face 0's edge
  EXPECT_EQ(shared.face0, 0u);
  EXPECT_EQ(shared.face1, 1u);
}

TEST(Adjacency, EmptyMesh) {
  const Adjacency a = build_adjacency(Mesh{});
  EXPECT_EQ(a.vertex_face_start, (std::vector<uint32_t>{0}));
  EXPECT_TRUE(a.edges.empty());
}

}  // namespace
}  // namespace glint::geom
