#include "glint/geom/edges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <utility>

#include "glint/core/parallel.h"
#include "glint/geom/primitives.h"

namespace glint::geom {
namespace {

// An edge by its two vertex indices, smaller first.
using IndexPair = std::pair<uint32_t, uint32_t>;
// An edge by its two end positions, ordered, so that a hand-written list of cube corners can be
// compared with whichever vertex copies the welded adjacency names.
using Corner = std::array<float, 3>;
using CornerPair = std::pair<Corner, Corner>;

CornerPair corners(const Mesh& m, const Edge& e) {
  const vec3 a = m.positions[e.v0], b = m.positions[e.v1];
  Corner p{a.x, a.y, a.z}, q{b.x, b.y, b.z};
  if (q < p) std::swap(p, q);
  return {p, q};
}

CornerPair cp(Corner p, Corner q) {
  if (q < p) std::swap(p, q);
  return {p, q};
}

std::set<CornerPair> corner_set(const Mesh& m, const Adjacency& a,
                                const std::vector<ClassifiedEdge>& edges, uint8_t kind) {
  std::set<CornerPair> s;
  for (const ClassifiedEdge& c : edges)
    if (c.kinds & kind) s.insert(corners(m, a.edges[c.edge]));
  return s;
}

std::set<IndexPair> index_set(const Adjacency& a, const std::vector<ClassifiedEdge>& edges,
                              uint8_t kind) {
  std::set<IndexPair> s;
  for (const ClassifiedEdge& c : edges)
    if (c.kinds & kind) s.insert({a.edges[c.edge].v0, a.edges[c.edge].v1});
  return s;
}

EdgeQuery perspective(vec3 eye) {
  EdgeQuery q;
  q.view.eye = eye;
  return q;
}

EdgeQuery orthographic(vec3 toward_eye) {
  EdgeQuery q;
  q.view.orthographic = true;
  q.view.toward_eye = toward_eye;
  return q;
}

// The 12 edges of the cube [-1, 1]^3.
std::set<CornerPair> cube_edges() {
  std::set<CornerPair> s;
  for (float a : {-1.0f, 1.0f})
    for (float b : {-1.0f, 1.0f}) {
      s.insert(cp({-1, a, b}, {1, a, b}));
      s.insert(cp({a, -1, b}, {a, 1, b}));
      s.insert(cp({a, b, -1}, {a, b, 1}));
    }
  return s;
}

TEST(Edges, CubeSeenAlongZInPerspective) {
  // Eye at (0, 0, 5). Face +z: (eye - p)·n = 5 - 1 = 4 > 0, front. Face +x: p on x = 1, so
  // (eye - p)·(1, 0, 0) = -1 < 0, back; likewise -x, ±y; face -z: -(5 + 1) < 0, back. Only +z
  // faces the eye, so the silhouette is the edges between +z and a side: the square around
  // the front face. Side-side edges have two back faces; the triangles' diagonals two
  // coplanar faces of one sign.
  const Mesh m = cube(1);
  const Adjacency a = build_adjacency(m, /*weld_by_position=*/true);
  const auto edges = classify_edges(m, a, perspective({0, 0, 5}));
  const std::set<CornerPair> expected = {cp({-1, -1, 1}, {1, -1, 1}), cp({1, -1, 1}, {1, 1, 1}),
                                         cp({1, 1, 1}, {-1, 1, 1}), cp({-1, 1, 1}, {-1, -1, 1})};
  EXPECT_EQ(corner_set(m, a, edges, kEdgeSilhouette), expected);
  EXPECT_TRUE(corner_set(m, a, edges, kEdgeBoundary).empty());
  EXPECT_TRUE(corner_set(m, a, edges, kEdgeCrease).empty());  // creases off by default
}

TEST(Edges, CubeSeenAlongOneTwoThreeOrthographic) {
  // toward_eye = (1, 2, 3): the faces +x, +y, +z have e·n = 1, 2, 3 > 0, the others < 0. The
  // silhouette is every edge between a front and a back face: the hexagon +x|-y, +x|-z,
  // +y|-x, +y|-z, +z|-x, +z|-y.
  const Mesh m = cube(1);
  const Adjacency a = build_adjacency(m, true);
  const auto edges = classify_edges(m, a, orthographic({1, 2, 3}));
  const std::set<CornerPair> expected = {cp({1, -1, -1}, {1, -1, 1}), cp({1, -1, -1}, {1, 1, -1}),
                                         cp({-1, 1, -1}, {-1, 1, 1}), cp({-1, 1, -1}, {1, 1, -1}),
                                         cp({-1, -1, 1}, {-1, 1, 1}), cp({-1, -1, 1}, {1, -1, 1})};
  EXPECT_EQ(corner_set(m, a, edges, kEdgeSilhouette), expected);
}

TEST(Edges, EdgeOnFacesMakeSilhouettesByTheLessOrEqual) {
  // Orthographic along +z: the four side faces have e·n = 0 exactly (axis normals are exact),
  // so by (e·n1)(e·n2) <= 0 every edge touching a side face is a silhouette: all 12 cube edges
  // and the diagonal of each side face (0 · 0), but not the diagonals of ±z (1·1, -1·-1).
  const Mesh m = cube(1);
  const Adjacency a = build_adjacency(m, true);
  const auto edges = classify_edges(m, a, orthographic({0, 0, 1}));
  const std::set<CornerPair> s = corner_set(m, a, edges, kEdgeSilhouette);
  ASSERT_EQ(s.size(), 16u);
  int diagonals = 0;
  for (const CornerPair& e : s) {
    if (cube_edges().count(e)) continue;
    ++diagonals;
    // A side diagonal keeps x = ±1 or y = ±1 at both ends and spans z.
    const bool side = (e.first[0] == e.second[0] && std::abs(e.first[0]) == 1.0f) ||
                      (e.first[1] == e.second[1] && std::abs(e.first[1]) == 1.0f);
    EXPECT_TRUE(side);
    EXPECT_NE(e.first[2], e.second[2]);
  }
  EXPECT_EQ(diagonals, 4);
}

TEST(Edges, CubeCreasesAtThirtyDegreesAreTheTwelveEdges) {
  // Adjacent cube faces have n1·n2 = 0 < cos 30°; the diagonals n1·n2 = 1. At 89° still all
  // twelve (0 < cos 89° = 0.017); at 91° none (0 < cos 91° = -0.017 is false). Exactly 90°
  // is a rounding tie (cos(π/2) comes out 6e-17, not 0) and is not tested.
  const Mesh m = cube(1);
  const Adjacency a = build_adjacency(m, true);
  EdgeQuery q = perspective({0, 0, 5});
  q.silhouette = false;
  q.crease_angle_deg = 30.0f;
  EXPECT_EQ(corner_set(m, a, classify_edges(m, a, q), kEdgeCrease), cube_edges());
  q.crease_angle_deg = 89.0f;
  EXPECT_EQ(corner_set(m, a, classify_edges(m, a, q), kEdgeCrease), cube_edges());
  q.crease_angle_deg = 91.0f;
  EXPECT_TRUE(classify_edges(m, a, q).empty());
}

TEST(Edges, CubeByIndexIsAllBoundaries) {
  // Without welding each face has its own vertices: 6 faces × 4 border edges, no interior
  // pair of faces except the 6 diagonals.
  const Mesh m = cube(1);
  const Adjacency a = build_adjacency(m);
  EdgeQuery q = perspective({0, 0, 5});
  q.silhouette = false;
  const auto edges = classify_edges(m, a, q);
  EXPECT_EQ(edges.size(), 24u);
  for (const ClassifiedEdge& e : edges) EXPECT_EQ(e.kinds, kEdgeBoundary);
}

// The level-0 icosphere (primitives.cpp's table). Vertex 0 = (-1, t, 0)/|.|, its antipode is
// vertex 3 = (1, -t, 0)/|.|. From the face list: the ring around 0 is {11, 5, 1, 7, 10}, the
// ring around 3 is {9, 4, 2, 6, 8}; the ten band faces join them by the zigzag below.
const std::set<IndexPair> kUpperRing = {{1, 5}, {5, 11}, {10, 11}, {7, 10}, {1, 7}};
const std::set<IndexPair> kZigzag = {{1, 9},  {5, 9},  {4, 5}, {4, 11}, {2, 11},
                                     {2, 10}, {6, 10}, {6, 7}, {7, 8},  {1, 8}};

TEST(Edges, IcosahedronAlongAVertexAxisOrthographic) {
  // Looking down the 5-fold axis a through vertex 0 (circumradius 1, inradius 0.7947): the
  // rings lie at a·p = ±1/√5 = ±0.447. Cap faces (0 and two upper ring vertices) have centroid
  // height (1 + 2·0.447)/3 = 0.631, so a·n = 0.631/0.7947 = 0.795 > 0; the band faces with two
  // upper vertices have height (2·0.447 - 0.447)/3 = 0.149, a·n = 0.1876 > 0; the other ten
  // faces are their antipodes (< 0). Front and back meet along the zigzag between the rings:
  // its ten edges project to the decagon outline.
  const Mesh m = icosphere(0);
  const Adjacency a = build_adjacency(m);
  ASSERT_EQ(a.edges.size(), 30u);
  EXPECT_EQ(index_set(a, classify_edges(m, a, orthographic(m.positions[0])), kEdgeSilhouette),
            kZigzag);
}

TEST(Edges, IcosahedronPerspectiveDependsOnTheEyeDistance) {
  // Eye at d·a: a face with unit normal n at distance r = 0.7947 from the centre faces the
  // eye iff (d·a - p)·n = d (a·n) - r > 0, i.e. a·n > r/d. At d = 5 (r/d = 0.159) the upper
  // band faces (a·n = 0.1876) still face it: the same zigzag as orthographic. At d = 2
  // (r/d = 0.397) only the five cap faces (0.795) do, and the silhouette shrinks to the upper
  // ring around vertex 0: what a camera close to the sphere sees, and what a view direction
  // alone would get wrong.
  const Mesh m = icosphere(0);
  const Adjacency a = build_adjacency(m);
  const vec3 axis = m.positions[0];
  EXPECT_EQ(index_set(a, classify_edges(m, a, perspective(5.0f * axis)), kEdgeSilhouette), kZigzag);
  EXPECT_EQ(index_set(a, classify_edges(m, a, perspective(2.0f * axis)), kEdgeSilhouette),
            kUpperRing);
}

TEST(Edges, IcosahedronCreasesAtItsDihedralAngle) {
  // The icosahedron's dihedral angle is 138.19°, so neighbouring face normals are
  // 180° - 138.19° = 41.81° apart: every one of the 30 edges is a crease for θ = 30° and 41.7°,
  // none for 41.9°.
  const Mesh m = icosphere(0);
  const Adjacency a = build_adjacency(m);
  EdgeQuery q = orthographic({0, 0, 1});
  q.silhouette = false;
  for (float theta : {30.0f, 41.7f}) {
    q.crease_angle_deg = theta;
    const auto edges = classify_edges(m, a, q);
    ASSERT_EQ(edges.size(), 30u) << theta;
    for (size_t i = 0; i < edges.size(); ++i) {
      EXPECT_EQ(edges[i].edge, i);  // edge index order
      EXPECT_EQ(edges[i].kinds, kEdgeCrease);
    }
  }
  q.crease_angle_deg = 41.9f;
  EXPECT_TRUE(classify_edges(m, a, q).empty());
}

TEST(Edges, PlaneBoundaryAndEdgeOnSilhouette) {
  // plane(3): 3×3 quads, 18 triangles, (3·18 + 12)/2 = 33 edges of which the 12 on the
  // border have one face. Seen from above every face is front-facing: no silhouette. Seen
  // edge-on along x every face has e·n = 0: all 21 interior edges are silhouettes.
  const Mesh m = plane(3);
  const Adjacency a = build_adjacency(m);
  ASSERT_EQ(a.edges.size(), 33u);
  const auto above = classify_edges(m, a, perspective({0.2f, 4.0f, 0.3f}));
  ASSERT_EQ(above.size(), 12u);
  for (const ClassifiedEdge& e : above) {
    EXPECT_EQ(e.kinds, kEdgeBoundary);
    const CornerPair c = corners(m, a.edges[e.edge]);
    // On the border: both ends share x = ±1 or z = ±1.
    EXPECT_TRUE((c.first[0] == c.second[0] && std::abs(c.first[0]) == 1.0f) ||
                (c.first[2] == c.second[2] && std::abs(c.first[2]) == 1.0f));
  }
  const auto edge_on = classify_edges(m, a, orthographic({1, 0, 0}));
  size_t silhouettes = 0, boundaries = 0;
  for (const ClassifiedEdge& e : edge_on) {
    silhouettes += e.kinds == kEdgeSilhouette;
    boundaries += e.kinds == kEdgeBoundary;
  }
  EXPECT_EQ(silhouettes, 21u);
  EXPECT_EQ(boundaries, 12u);
  EdgeQuery off = orthographic({1, 0, 0});
  off.silhouette = off.boundary = false;
  EXPECT_TRUE(classify_edges(m, a, off).empty());
}

TEST(Edges, SameAtAnyThreadCountAndAsASerialLoop) {
  // 20480 faces, 30720 edges: several chunks.
  const Mesh m = icosphere(5);
  const Adjacency a = build_adjacency(m);
  EdgeQuery q = perspective({0.3f, 0.2f, 2.5f});
  q.crease_angle_deg = 3.0f;
  std::vector<ClassifiedEdge> one, four;
  par::task_arena(1).execute([&] { classify_edges(m, a, q, one); });
  par::task_arena(4).execute([&] { classify_edges(m, a, q, four); });
  ASSERT_EQ(one.size(), four.size());
  std::vector<ClassifiedEdge> serial;
  const float c = std::cos(3.0f * 3.14159265358979f / 180.0f);
  for (size_t i = 0; i < a.edges.size(); ++i) {
    const Edge& e = a.edges[i];
    const vec3 n1 = m.face_normals[e.face0], n2 = m.face_normals[e.face1];
    // Each face's e·n at its first corner, as documented.
    const float s1 = glm::dot(q.view.eye - m.positions[m.indices[3 * e.face0]], n1);
    const float s2 = glm::dot(q.view.eye - m.positions[m.indices[3 * e.face1]], n2);
    uint8_t k = 0;
    if (s1 * s2 <= 0.0f) k |= kEdgeSilhouette;
    if (glm::dot(n1, n2) < c) k |= kEdgeCrease;
    if (k) serial.push_back({uint32_t(i), k});
  }
  ASSERT_EQ(one.size(), serial.size());
  size_t silhouettes = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].edge, four[i].edge);
    EXPECT_EQ(one[i].kinds, four[i].kinds);
    EXPECT_EQ(one[i].edge, serial[i].edge);
    EXPECT_EQ(one[i].kinds, serial[i].kinds);
    silhouettes += (one[i].kinds & kEdgeSilhouette) != 0;
  }
  EXPECT_GT(silhouettes, 100u);  // a closed loop around the sphere, not an empty answer
}

}  // namespace
}  // namespace glint::geom
