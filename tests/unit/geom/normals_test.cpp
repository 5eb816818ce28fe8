#include "glint/geom/normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "glint/geom/primitives.h"

namespace glint::geom {
namespace {

void expect_near(vec3 a, vec3 b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// The regular tetrahedron (±1 corners), CCW from outside; face k is opposite vertex 3 - k.
Mesh tetrahedron() {
  Mesh m;
  m.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  m.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
  return m;
}

// A cube with 8 shared corners (corner i at bits (x, y, z) = (i>>2, i>>1, i) & 1). Each quad
// is split along the diagonal through its two even-parity corners when `parity_split`, so
// every corner has the same number of triangles from each of its three faces; otherwise
// always along q0-q2. Triangles are oriented outwards.
Mesh shared_cube(bool parity_split) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back(vec3((i >> 2 & 1) * 2 - 1, (i >> 1 & 1) * 2 - 1, (i & 1) * 2 - 1));
  const uint32_t quads[6][4] = {{4, 6, 7, 5}, {0, 2, 3, 1}, {2, 6, 7, 3},
                                {0, 4, 5, 1}, {1, 5, 7, 3}, {0, 4, 6, 2}};
  auto even = [](uint32_t i) { return ((i >> 2) ^ (i >> 1) ^ i) % 2 == 0; };
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
    const vec3 pa = m.positions[a], pb = m.positions[b], pc = m.positions[c];
    if (glm::dot(glm::cross(pb - pa, pc - pa), pa + pb + pc) < 0) std::swap(b, c);
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  for (const auto& q : quads) {
    const int s = parity_split && !even(q[0]) ? 1 : 0;
    emit(q[s], q[s + 1], q[(s + 2) % 4]);
    emit(q[s], q[(s + 2) % 4], q[(s + 3) % 4]);
  }
  return m;
}

TEST(FaceNormals, Tetrahedron) {
  Mesh m = tetrahedron();
  compute_face_normals(m);
  ASSERT_EQ(m.face_normals.size(), 4u);
  const float k = 1.0f / std::sqrt(3.0f);
  for (int f = 0; f < 4; ++f) expect_near(m.face_normals[f], -m.positions[3 - f] * k);
}

TEST(FaceNormals, DegenerateTriangleIsZero) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.indices = {0, 1, 2};
  compute_face_normals(m);
  EXPECT_EQ(m.face_normals[0], vec3(0.0f));
}

TEST(VertexNormals, TetrahedronUniformIsThePositionDirection) {
  for (auto w : {NormalWeighting::uniform, NormalWeighting::area, NormalWeighting::angle}) {
    Mesh m = tetrahedron();
    compute_vertex_normals(m, w);
    ASSERT_EQ(m.normals.size(), 4u);
    for (int v = 0; v < 4; ++v) expect_near(m.normals[v], glm::normalize(m.positions[v]));
  }
}

TEST(VertexNormals, PlanarQuadIsFlatForEveryWeighting) {
  for (auto w : {NormalWeighting::uniform, NormalWeighting::area, NormalWeighting::angle}) {
    for (float crease : {180.0f, 30.0f, 0.0f}) {
      Mesh m;
      m.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
      m.indices = {0, 1, 2, 0, 2, 3};
      compute_vertex_normals(m, w, crease);
      ASSERT_EQ(m.vertex_count(), 4u) << "coplanar faces never split";
      for (const vec3& n : m.normals) EXPECT_EQ(n, vec3(0, 0, 1));
      EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    }
  }
}

TEST(VertexNormals, WeightingsDiffer) {
  // Two triangles at the origin: +z with area 2 and a 90° corner; +x with area 0.5 and a 45°
  // corner.
  Mesh base;
  base.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 1, 0}, {0, 1, 1}};
  base.indices = {0, 1, 2, 0, 3, 4};
  Mesh u = base, a = base, g = base;
  compute_vertex_normals(u, NormalWeighting::uniform);
  compute_vertex_normals(a, NormalWeighting::area);
  compute_vertex_normals(g, NormalWeighting::angle);
  expect_near(u.normals[0], glm::normalize(vec3(1, 0, 1)));
  expect_near(a.normals[0], glm::normalize(vec3(0.5f, 0, 2)));
  expect_near(g.normals[0], glm::normalize(vec3(1, 0, 2)));  // π/4 : π/2
  expect_near(u.normals[1], vec3(0, 0, 1));
  expect_near(u.normals[4], vec3(1, 0, 0));
}

TEST(VertexNormals, SharedCubeCrease30GivesThreeAxisNormalsPerCorner) {
  Mesh m = shared_cube(true);
  compute_vertex_normals(m, NormalWeighting::uniform, 30.0f);
  ASSERT_EQ(m.vertex_count(), 24u);
  ASSERT_EQ(m.normals.size(), 24u);
  for (size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[m.indices[3 * t + k]], m.face_normals[t]);
  for (int corner = 0; corner < 8; ++corner) {
    int copies = 0;
    vec3 sum(0.0f);
    for (size_t v = 0; v < m.vertex_count(); ++v)
      if (m.positions[v] == m.positions[corner]) {
        ++copies;
        sum += m.normals[v];
        const vec3 n = m.normals[v];
        EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "an axis";
      }
    EXPECT_EQ(copies, 3);
    EXPECT_EQ(sum, m.positions[corner]) << "one normal per axis, pointing out";
  }
  // The first group keeps the original index.
  for (int corner = 0; corner < 8; ++corner)
    EXPECT_EQ(m.positions[corner], shared_cube(true).positions[corner]);
}

TEST(VertexNormals, SharedCubeCrease180IsTheDiagonal) {
  for (auto w : {NormalWeighting::uniform, NormalWeighting::area, NormalWeighting::angle}) {
    Mesh m = shared_cube(true);
    const std::vector<uint32_t> indices = m.indices;
    compute_vertex_normals(m, w, 180.0f);
    ASSERT_EQ(m.vertex_count(), 8u);
    EXPECT_EQ(m.indices, indices);
    for (int v = 0; v < 8; ++v) expect_near(m.normals[v], m.positions[v] / std::sqrt(3.0f), 1e-7f);
  }
}

TEST(VertexNormals, AngleWeightingIgnoresTriangulation) {
  Mesh angle = shared_cube(false);
  compute_vertex_normals(angle, NormalWeighting::angle);
  for (int v = 0; v < 8; ++v)
    expect_near(angle.normals[v], angle.positions[v] / std::sqrt(3.0f), 1e-7f);
  Mesh uniform = shared_cube(false);
  compute_vertex_normals(uniform, NormalWeighting::uniform);
  float worst = 0.0f;
  for (int v = 0; v < 8; ++v)
    worst =
        std::max(worst, glm::distance(uniform.normals[v], uniform.positions[v] / std::sqrt(3.0f)));
  EXPECT_GT(worst, 0.1f) << "uniform weighting depends on the diagonals";
}

TEST(VertexNormals, CreaseAboveEveryAngleChangesNothing) {
  const Mesh smooth = icosphere(2);
  Mesh creased = smooth;
  compute_vertex_normals(creased, NormalWeighting::uniform, 60.0f);
  ASSERT_EQ(creased.vertex_count(), smooth.vertex_count());
  EXPECT_EQ(std::memcmp(creased.normals.data(), smooth.normals.data(),
                        smooth.normals.size() * sizeof(vec3)),
            0);
  EXPECT_EQ(creased.indices, smooth.indices);
}

TEST(VertexNormals, DegenerateAndUnusedVerticesStayFinite) {
  for (float crease : {180.0f, 30.0f}) {
    Mesh m;
    // Triangle 0 is fine, triangle 1 is collinear (shares vertex 1), vertex 5 is unused.
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {9, 9, 9}};
    m.indices = {0, 1, 2, 1, 3, 4};
    compute_vertex_normals(m, NormalWeighting::angle, crease);
    ASSERT_EQ(m.vertex_count(), 6u);
    for (const vec3& n : m.normals) {
      EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    }
    EXPECT_EQ(m.normals[1], vec3(0, 0, 1));
    EXPECT_EQ(m.face_normals[1], vec3(0.0f));
  }
}

TEST(VertexNormals, OppositeFacesOnSharedVerticesDoNotGiveNaN) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2, 0, 2, 1};
  compute_vertex_normals(m);
  for (const vec3& n : m.normals) EXPECT_EQ(n, vec3(0, 0, 1)) << "first face's normal";
}

}  // namespace
}  // namespace glint::geom
