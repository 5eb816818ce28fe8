#include "glint/geom/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "glint/core/error.h"
#include "glint/geom/adjacency.h"

namespace glint::geom {
namespace {

using glm::dvec3;

// A verbatim copy of glref's tessellation (../shared/tools/glref/glref.cpp: icosphere(), grid(),
// faceNormal(), buildPrimitive(), flatten()), so the test compares against the reference's own
// algorithm rather than against our reading of it.
namespace ref {
struct Mesh {
  std::vector<vec3> pos, nrm;
  std::vector<uint32_t> idx;
};

Mesh icosphere(int n) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p = glm::normalize(p);
  std::vector<uint32_t> f = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                             4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                             6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int s = 0; s < n; ++s) {
    std::unordered_map<uint64_t, uint32_t> mid;
    auto m = [&](uint32_t a, uint32_t b) {
      uint64_t k = a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      return mid[k] = uint32_t(v.size() - 1);
    };
    std::vector<uint32_t> g;
    g.reserve(f.size() * 4);
    for (size_t i = 0; i < f.size(); i += 3) {
      uint32_t a = f[i], b = f[i + 1], c = f[i + 2], ab = m(a, b), bc = m(b, c), ca = m(c, a);
      g.insert(g.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f.swap(g);
  }
  Mesh r;
  for (auto& p : v) r.pos.push_back(vec3(p));
  r.idx = f;
  return r;
}

void grid(Mesh& m, dvec3 c, dvec3 U, dvec3 V, int n) {
  uint32_t b = uint32_t(m.pos.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      m.pos.push_back(vec3(c + U * (double(i) / n) + V * (double(j) / n)));
  auto id = [&](int i, int j) { return b + uint32_t(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m.idx.insert(m.idx.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j),
                                 id(i + 1, j + 1), id(i, j + 1)});
}

dvec3 faceNormal(const Mesh& m, size_t t) {
  dvec3 a(m.pos[m.idx[t]]), b(m.pos[m.idx[t + 1]]), c(m.pos[m.idx[t + 2]]);
  return glm::normalize(glm::cross(b - a, c - a));
}

Mesh buildPrimitive(const std::string& prim, int n) {
  Mesh m;
  if (prim == "icosphere") {
    m = icosphere(n);
  } else if (prim == "plane") {
    grid(m, {-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, n);
  } else {
    const dvec3 X(2, 0, 0), Y(0, 2, 0), Z(0, 0, 2);
    const dvec3 UV[6][2] = {{Y, Z}, {Z, Y}, {Z, X}, {X, Z}, {X, Y}, {Y, X}};
    for (auto& e : UV) {
      dvec3 N = glm::cross(e[0], e[1]) / 4.0;
      grid(m, N - e[0] / 2.0 - e[1] / 2.0, e[0], e[1], n);
    }
  }
  std::vector<dvec3> acc(m.pos.size(), dvec3(0));
  for (size_t t = 0; t < m.idx.size(); t += 3) {
    dvec3 fn = faceNormal(m, t);
    for (int k = 0; k < 3; ++k) acc[m.idx[t + k]] += fn;
  }
  for (auto& a : acc) m.nrm.push_back(vec3(glm::normalize(a)));
  return m;
}

// glref's flatten() gives each triangle vec3(faceNormal): our Mesh::face_normals.
std::vector<vec3> flat_normals(const Mesh& m) {
  std::vector<vec3> r;
  for (size_t t = 0; t < m.idx.size(); t += 3) r.push_back(vec3(faceNormal(m, t)));
  return r;
}
}  // namespace ref

template <class T>
bool bit_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_matches_glref(const Mesh& m, const std::string& prim, int n) {
  const ref::Mesh r = ref::buildPrimitive(prim, n);
  EXPECT_TRUE(bit_equal(m.positions, r.pos)) << prim << " " << n << ": positions";
  EXPECT_TRUE(bit_equal(m.indices, r.idx)) << prim << " " << n << ": indices";
  EXPECT_TRUE(bit_equal(m.normals, r.nrm)) << prim << " " << n << ": vertex normals";
  EXPECT_TRUE(bit_equal(m.face_normals, ref::flat_normals(r))) << prim << " " << n << ": faces";
}

// Every triangle's face normal points away from `inside`'s axis/centre.
template <class Outward>
void expect_outward(const Mesh& m, Outward outward) {
  ASSERT_EQ(m.face_normals.size(), m.triangle_count());
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const vec3 c = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                    m.positions[m.indices[3 * t + 2]]) /
                   3.0f;
    ASSERT_GT(glm::dot(m.face_normals[t], outward(c)), 0.0f) << "triangle " << t;
  }
}

void expect_unit_normals(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

void expect_closed(const Mesh& m) {
  const Adjacency adj = build_adjacency(m, /*weld_by_position=*/true);
  for (const Edge& e : adj.edges) {
    ASSERT_FALSE(e.boundary()) << e.v0 << "-" << e.v1;
    ASSERT_FALSE(e.non_manifold) << e.v0 << "-" << e.v1;
  }
}

TEST(Icosphere, CountsFollow20And10Times4PowN) {
  for (int n = 0; n <= 5; ++n) {
    const Mesh m = icosphere(n);
    const size_t p = size_t(1) << (2 * n);
    EXPECT_EQ(m.triangle_count(), 20 * p) << n;
    EXPECT_EQ(m.vertex_count(), 10 * p + 2) << n;
    EXPECT_EQ(m.normals.size(), m.vertex_count());
    EXPECT_EQ(m.face_normals.size(), m.triangle_count());
  }
  EXPECT_EQ(icosphere(3).triangle_count(), 1280u);
  EXPECT_EQ(icosphere(3).vertex_count(), 642u);
}

TEST(Icosphere, HardCodedValuesFromGlrefAlgorithm) {
  // t = (1 + √5)/2; |(-1, t, 0)| = sqrt(1 + t²) = 1.9021130325903071.
  const Mesh m0 = icosphere(0);
  EXPECT_NEAR(m0.positions[0].x, -0.52573111211913359, 1e-7);
  EXPECT_NEAR(m0.positions[0].y, 0.85065080835203988, 1e-7);
  EXPECT_EQ(m0.positions[0].z, 0.0f);
  EXPECT_NEAR(m0.positions[11].x, -0.85065080835203988, 1e-7);
  EXPECT_NEAR(m0.positions[11].z, 0.52573111211913359, 1e-7);
  EXPECT_EQ(m0.indices[0], 0u);
  EXPECT_EQ(m0.indices[1], 11u);
  EXPECT_EQ(m0.indices[2], 5u);
  EXPECT_EQ(m0.indices[57], 9u);
  EXPECT_EQ(m0.indices[59], 1u);
  // By symmetry the averaged normal of an icosahedron vertex is its position.
  EXPECT_NEAR(m0.normals[0].x, -0.52573111211913359, 1e-6);
  EXPECT_NEAR(m0.normals[0].y, 0.85065080835203988, 1e-6);
  EXPECT_NEAR(m0.normals[0].z, 0.0, 1e-6);

  // Level 1: triangle (0, 11, 5) -> (0, ab, ca, ...) with ab = 12 = normalize(v0 + v11),
  // bc = 13 = mid(11, 5), ca = 14 = mid(5, 0).
  const Mesh m1 = icosphere(1);
  EXPECT_EQ(m1.indices[0], 0u);
  EXPECT_EQ(m1.indices[1], 12u);
  EXPECT_EQ(m1.indices[2], 14u);
  EXPECT_EQ(m1.indices[3], 11u);
  EXPECT_EQ(m1.indices[4], 13u);
  EXPECT_EQ(m1.indices[5], 12u);
  // v0 + v11 = (-1.3763819, 0.8506508, 0.5257311) / |.| = 1.7013016.
  EXPECT_NEAR(m1.positions[12].x, -0.80901699437494742, 1e-7);
  EXPECT_NEAR(m1.positions[12].y, 0.5, 1e-7);
  EXPECT_NEAR(m1.positions[12].z, 0.30901699437494742, 1e-7);
}

TEST(Icosphere, MatchesGlrefBitForBit) {
  for (int n = 0; n <= 4; ++n) expect_matches_glref(icosphere(n), "icosphere", n);
}

TEST(Icosphere, ExactNormalsAreThePositions) {
  const Mesh m = icosphere(2, SphereNormals::exact);
  EXPECT_TRUE(bit_equal(m.normals, m.positions));
  EXPECT_TRUE(bit_equal(m.indices, icosphere(2).indices));
  EXPECT_TRUE(bit_equal(m.face_normals, icosphere(2).face_normals));
  expect_unit_normals(m);
}

TEST(Icosphere, AveragedNormalsAreCloseToButNotThePositions) {
  const Mesh m = icosphere(3);
  float worst = 0.0f;
  for (size_t v = 0; v < m.vertex_count(); ++v)
    worst = std::max(worst, glm::length(m.normals[v] - m.positions[v]));
  EXPECT_GT(worst, 1e-5f);
  EXPECT_LT(worst, 1e-2f);
  expect_unit_normals(m);
  expect_outward(m, [](vec3 c) { return c; });
  expect_closed(m);
}

TEST(Icosphere, OutOfRangeSubdivIsClampedNotUB) {
  EXPECT_EQ(icosphere(-3).triangle_count(), 20u);
}

TEST(Plane, HardCodedSubdiv1) {
  const Mesh m = plane(1);
  ASSERT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.positions[0], vec3(-1, 0, -1));
  EXPECT_EQ(m.positions[1], vec3(1, 0, -1));  // (i,j) = (0,1): +x
  EXPECT_EQ(m.positions[2], vec3(-1, 0, 1));  // (1,0): +z
  EXPECT_EQ(m.positions[3], vec3(1, 0, 1));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 2, 3, 0, 3, 1}));
  for (const vec3& n : m.normals) EXPECT_EQ(n, vec3(0, 1, 0));
  for (const vec3& n : m.face_normals) EXPECT_EQ(n, vec3(0, 1, 0));
}

TEST(Plane, MatchesGlrefBitForBit) {
  for (int n = 1; n <= 8; ++n) {
    const Mesh m = plane(n);
    EXPECT_EQ(m.triangle_count(), size_t(2 * n * n));
    expect_matches_glref(m, "plane", n);
  }
}

TEST(Plane, ZeroSubdivIsClampedToOne) {
  EXPECT_EQ(plane(0).triangle_count(), 2u);
}

TEST(Cube, HardCodedSubdiv1) {
  const Mesh m = cube(1);
  ASSERT_EQ(m.vertex_count(), 24u);
  ASSERT_EQ(m.triangle_count(), 12u);
  // +x face first: corner (1,-1,-1), u = +2y, v = +2z.
  EXPECT_EQ(m.positions[0], vec3(1, -1, -1));
  EXPECT_EQ(m.positions[1], vec3(1, -1, 1));
  EXPECT_EQ(m.positions[2], vec3(1, 1, -1));
  EXPECT_EQ(m.positions[3], vec3(1, 1, 1));
  EXPECT_EQ(m.normals[0], vec3(1, 0, 0));
  EXPECT_EQ(m.normals[4], vec3(-1, 0, 0));
  EXPECT_EQ(m.normals[8], vec3(0, 1, 0));
  EXPECT_EQ(m.normals[23], vec3(0, 0, -1));
  EXPECT_EQ(m.indices[6], 4u);  // -x face starts at vertex 4
  expect_outward(m, [](vec3 c) { return c; });
}

TEST(Cube, MatchesGlrefBitForBit) {
  for (int n = 1; n <= 4; ++n) {
    const Mesh m = cube(n);
    EXPECT_EQ(m.triangle_count(), size_t(12 * n * n));
    expect_matches_glref(m, "cube", n);
  }
}

TEST(Cube, HardEdgesButClosedWhenWelded) {
  const Mesh m = cube(2);
  const Adjacency by_index = build_adjacency(m);
  size_t boundary = 0;
  for (const Edge& e : by_index.edges) boundary += e.boundary();
  EXPECT_EQ(boundary, 6u * 8u);  // each face's own rim: 4 sides × 2 segments
  expect_closed(m);
}

TEST(UvSphere, CountsExactNormalsAndWinding) {
  const Mesh m = uv_sphere(16, 8);
  EXPECT_EQ(m.vertex_count(), 2u + 7u * 16u);
  EXPECT_EQ(m.triangle_count(), 2u * 16u * 7u);
  EXPECT_TRUE(bit_equal(m.normals, m.positions));
  expect_unit_normals(m);
  expect_outward(m, [](vec3 c) { return c; });
  expect_closed(m);
  EXPECT_TRUE(build_adjacency(m).edges.size() == m.triangle_count() * 3 / 2);  // closed by index
}

TEST(UvSphere, MinimumCounts) {
  const Mesh m = uv_sphere(3, 2);
  EXPECT_EQ(m.vertex_count(), 5u);
  EXPECT_EQ(m.triangle_count(), 6u);
  expect_outward(m, [](vec3 c) { return c; });
  expect_closed(m);
  EXPECT_EQ(uv_sphere(0, 0).triangle_count(), 6u);  // clamped to (3, 2)
}

TEST(Cylinder, NormalsWindingAndHardRims) {
  const int s = 12;
  const Mesh m = cylinder(s);
  EXPECT_EQ(m.vertex_count(), size_t(2 * s + 2 * (s + 1)));
  EXPECT_EQ(m.triangle_count(), size_t(2 * s + 2 * s));
  expect_unit_normals(m);
  for (size_t v = 0; v < size_t(2 * s); ++v) {  // side: radial
    EXPECT_NEAR(m.normals[v].x, m.positions[v].x, 1e-7);
    EXPECT_EQ(m.normals[v].y, 0.0f);
    EXPECT_NEAR(m.normals[v].z, m.positions[v].z, 1e-7);
  }
  for (size_t v = 2 * s; v < m.vertex_count(); ++v) EXPECT_EQ(std::abs(m.normals[v].y), 1.0f);
  expect_outward(
      m, [](vec3 c) { return std::abs(c.y) > 0.999f ? vec3(0, c.y, 0) : vec3(c.x, 0, c.z); });
  expect_closed(m);
  EXPECT_EQ(cylinder(3).triangle_count(), 12u);
}

TEST(Cone, AnalyticSideNormalsAndWinding) {
  const int s = 10;
  const Mesh m = cone(s);
  EXPECT_EQ(m.triangle_count(), size_t(2 * s));
  expect_unit_normals(m);
  const float k = 1.0f / std::sqrt(5.0f);
  for (size_t v = 0; v < size_t(s); ++v) {  // base ring of the side
    EXPECT_NEAR(m.normals[v].x, 2 * k * m.positions[v].x, 1e-6);
    EXPECT_NEAR(m.normals[v].y, k, 1e-6);
    EXPECT_NEAR(m.normals[v].z, 2 * k * m.positions[v].z, 1e-6);
  }
  expect_outward(m, [](vec3 c) {
    return c.y < -0.999f ? vec3(0, -1, 0) : vec3(2 * c.x, glm::length(vec2(c.x, c.z)), 2 * c.z);
  });
  expect_closed(m);
  EXPECT_EQ(cone(3).triangle_count(), 6u);
}

TEST(Torus, AnalyticNormalsAndWinding) {
  const float big = 2.0f, small = 0.5f;
  const Mesh m = torus(24, 12, big, small);
  EXPECT_EQ(m.vertex_count(), 24u * 12u);
  EXPECT_EQ(m.triangle_count(), 2u * 24u * 12u);
  expect_unit_normals(m);
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const vec3 p = m.positions[v];
    const vec3 ring = big * glm::normalize(vec3(p.x, 0, p.z));
    const vec3 expected = glm::normalize(p - ring);
    EXPECT_NEAR(glm::distance(m.normals[v], expected), 0.0f, 1e-6f);
  }
  expect_outward(m, [&](vec3 c) { return c - big * glm::normalize(vec3(c.x, 0, c.z)); });
  expect_closed(m);
  EXPECT_EQ(build_adjacency(m).edges.size(), m.triangle_count() * 3 / 2);
  EXPECT_EQ(torus(3, 3, 1.0f, 0.25f).triangle_count(), 18u);
}

TEST(Heightfield, FlatFunctionIsThePlane) {
  const Mesh m = heightfield(5, [](float, float) { return 0.0f; });
  const Mesh p = plane(5);
  EXPECT_TRUE(bit_equal(m.positions, p.positions));
  EXPECT_TRUE(bit_equal(m.indices, p.indices));
  EXPECT_TRUE(bit_equal(m.normals, p.normals));
}

TEST(Heightfield, SlopeGivesTiltedNormals) {
  const Mesh m = heightfield(4, [](float x, float z) { return 0.5f * x + 0.25f * z; });
  // y = 0.5x + 0.25z: normal ∝ (-0.5, 1, -0.25).
  const vec3 expected = glm::normalize(vec3(-0.5f, 1.0f, -0.25f));
  for (const vec3& n : m.normals) EXPECT_LT(glm::distance(n, expected), 1e-6f);
  for (const vec3& p : m.positions) EXPECT_FLOAT_EQ(p.y, 0.5f * p.x + 0.25f * p.z);
}

TEST(Heightfield, FromHeightGrid) {
  // 3 wide × 2 high; top row z = -1.
  const Mesh m = heightfield({0, 1, 2, 3, 4, 5}, 3, 2);
  ASSERT_EQ(m.vertex_count(), 6u);
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.positions[0], vec3(-1, 0, -1));
  EXPECT_EQ(m.positions[2], vec3(1, 2, -1));
  EXPECT_EQ(m.positions[4], vec3(0, 4, 1));
  // y = x + 1.5 (z + 1): slope 1 in x, 1.5 in z.
  const vec3 expected = glm::normalize(vec3(-1.0f, 1.0f, -1.5f));
  for (const vec3& n : m.normals) EXPECT_LT(glm::distance(n, expected), 1e-6f);
  EXPECT_EQ(heightfield({1.0f}, 1, 1).triangle_count(), 0u);
  EXPECT_EQ(heightfield({1.0f, 2.0f}, 2, 2).triangle_count(), 0u);  // too few samples
}

TEST(TriangleMesh, ValidatesIndicesAndNormals) {
  const std::vector<vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(triangle_mesh(p, {0, 1, 3}, {}), Error);
  EXPECT_THROW(triangle_mesh(p, {0, 1}, {}), Error);
  EXPECT_THROW(triangle_mesh(p, {0, 1, 2}, {{0, 0, 1}}), Error);
  EXPECT_NO_THROW(triangle_mesh(p, {0, 1, 2}, {}));
}

TEST(TriangleMesh, ComputesOrKeepsNormals) {
  const std::vector<vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Mesh computed = triangle_mesh(p, {0, 1, 2}, {});
  for (const vec3& n : computed.normals) EXPECT_EQ(n, vec3(0, 0, 1));
  EXPECT_EQ(computed.face_normals[0], vec3(0, 0, 1));
  const std::vector<vec3> given = {{1, 0, 0}, {0, 1, 0}, {0, 0, 2}};
  const Mesh kept = triangle_mesh(p, {0, 1, 2}, given);
  EXPECT_EQ(kept.normals, given);  // as given, not renormalised
  EXPECT_EQ(kept.face_normals[0], vec3(0, 0, 1));
}

TEST(Primitives, HeightfieldGridVisitsTheMeshsVerticesInOrder) {
  // glint check evaluates heights at these points instead of making the mesh: the same floats
  // in the same order, so the first non-finite height is reported at the same x and z.
  for (int n : {1, 3, 7}) {
    std::vector<std::pair<float, float>> calls, visits;
    const Mesh m = heightfield(n, [&](float x, float z) {
      calls.emplace_back(x, z);
      return 0.0f;
    });
    heightfield_grid(n, [&](float x, float z) { visits.emplace_back(x, z); });
    ASSERT_EQ(visits.size(), size_t(n + 1) * size_t(n + 1));
    EXPECT_EQ(visits, calls) << n;
    for (size_t i = 0; i < visits.size(); ++i) {
      EXPECT_EQ(visits[i].first, m.positions[i].x);
      EXPECT_EQ(visits[i].second, m.positions[i].z);
    }
  }
}

}  // namespace
}  // namespace glint::geom
