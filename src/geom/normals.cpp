#include "glint/geom/normals.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace glint::geom {
namespace {

using glm::dvec3;

// Face normals are computed in double from the float positions, exactly as glref's
// faceNormal(), so that averaged normals match glref bit for bit.
dvec3 face_normal_d(const Mesh& m, size_t t) {
  const dvec3 a(m.positions[m.indices[3 * t]]);
  const dvec3 b(m.positions[m.indices[3 * t + 1]]);
  const dvec3 c(m.positions[m.indices[3 * t + 2]]);
  const dvec3 x = glm::cross(b - a, c - a);
  // A degenerate triangle has no normal; zero keeps it out of every average (glm::normalize
  // would give NaN).
  return glm::dot(x, x) > 0.0 ? glm::normalize(x) : dvec3(0.0);
}

// Interior angle of triangle t at corner k, in radians (atan2 stays accurate near 0 and pi).
double corner_angle(const Mesh& m, size_t t, int k) {
  const dvec3 p(m.positions[m.indices[3 * t + k]]);
  const dvec3 e1 = dvec3(m.positions[m.indices[3 * t + (k + 1) % 3]]) - p;
  const dvec3 e2 = dvec3(m.positions[m.indices[3 * t + (k + 2) % 3]]) - p;
  return std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
}

// What corner k of triangle t adds to its vertex normal under `w`.
dvec3 corner_contribution(const Mesh& m, const std::vector<dvec3>& fn, size_t t, int k,
                          NormalWeighting w) {
  switch (w) {
    case NormalWeighting::uniform:
      return fn[t];
    case NormalWeighting::area: {
      // |cross| is twice the area, so the raw cross product is the area-weighted normal.
      const dvec3 a(m.positions[m.indices[3 * t]]);
      const dvec3 b(m.positions[m.indices[3 * t + 1]]);
      const dvec3 c(m.positions[m.indices[3 * t + 2]]);
      return glm::cross(b - a, c - a);
    }
    case NormalWeighting::angle:
      return fn[t] * corner_angle(m, t, k);
  }
  return fn[t];
}

// normalize(sum), or `fallback` when the sum vanished (an unused vertex, or faces that cancel).
vec3 unit_or(const dvec3& sum, const vec3& fallback) {
  const double len2 = glm::dot(sum, sum);
  return len2 > 0.0 && std::isfinite(len2) ? vec3(glm::normalize(sum)) : fallback;
}

bool same_bits(const vec3& a, const vec3& b) {
  return std::memcmp(&a, &b, sizeof(vec3)) == 0;
}

}  // namespace

void compute_face_normals(Mesh& mesh) {
  const size_t nt = mesh.triangle_count();
  mesh.face_normals.resize(nt);
  for (size_t t = 0; t < nt; ++t) mesh.face_normals[t] = vec3(face_normal_d(mesh, t));
}

void compute_vertex_normals(Mesh& mesh, NormalWeighting weighting, float crease_angle_deg) {
  const size_t nt = mesh.triangle_count();
  const size_t nv = mesh.vertex_count();
  std::vector<dvec3> fn(nt);
  for (size_t t = 0; t < nt; ++t) fn[t] = face_normal_d(mesh, t);
  mesh.face_normals.resize(nt);
  for (size_t t = 0; t < nt; ++t) mesh.face_normals[t] = vec3(fn[t]);

  // Vertices that no face uses, or whose faces cancel, fall back to their first face's normal
  // or to +z, so every normal is unit length.
  std::vector<vec3> fallback(nv, vec3(0.0f, 0.0f, 1.0f));
  std::vector<bool> has_fallback(nv, false);
  for (size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.indices[3 * t + k];
      if (!has_fallback[v] && glm::dot(fn[t], fn[t]) > 0.0) {
        fallback[v] = vec3(fn[t]);
        has_fallback[v] = true;
      }
    }
  }

  if (!(crease_angle_deg < 180.0f)) {
    // No crease: glref's buildPrimitive(), summed in triangle order so the result is bit-exact.
    std::vector<dvec3> acc(nv, dvec3(0.0));
    for (size_t t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k)
        acc[mesh.indices[3 * t + k]] += corner_contribution(mesh, fn, t, k, weighting);
    mesh.normals.resize(nv);
    for (size_t v = 0; v < nv; ++v) mesh.normals[v] = unit_or(acc[v], fallback[v]);
    return;
  }

  // Faces around each vertex (ascending face order, as the no-crease sum), CSR.
  std::vector<uint32_t> start(nv + 1, 0);
  for (uint32_t i : mesh.indices) ++start[i + 1];
  for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> corners(mesh.indices.size());  // 3 t + k, grouped by vertex
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t c = 0; c < mesh.indices.size(); ++c) corners[fill[mesh.indices[c]]++] = uint32_t(c);
  }

  // Each corner averages the faces around its vertex that are within the crease angle of its
  // own face; corners of one vertex whose normals come out identical share one vertex, the
  // others get copies. The first group keeps the original index, so a mesh without creases
  // keeps its vertices and indices. A small tolerance keeps coplanar faces together when
  // their normals differ in the last bits.
  const double cos_crease = std::cos(double(crease_angle_deg) * std::numbers::pi / 180.0) - 1e-12;
  std::vector<vec3> corner_normal(mesh.indices.size());
  std::vector<bool> degenerate(mesh.indices.size(), false);
  for (size_t v = 0; v < nv; ++v) {
    for (uint32_t a = start[v]; a < start[v + 1]; ++a) {
      const uint32_t ca = corners[a];
      const size_t ta = ca / 3;
      if (glm::dot(fn[ta], fn[ta]) == 0.0) {
        degenerate[ca] = true;  // joins the vertex's first group below; adds no copy
        continue;
      }
      dvec3 sum(0.0);
      for (uint32_t b = start[v]; b < start[v + 1]; ++b) {
        const uint32_t cb = corners[b];
        const size_t tb = cb / 3;
        if (tb == ta ? cb == ca : glm::dot(fn[ta], fn[tb]) >= cos_crease)
          sum += corner_contribution(mesh, fn, tb, int(cb % 3), weighting);
      }
      corner_normal[ca] = unit_or(sum, vec3(fn[ta]));
    }
  }

  // Unused vertices keep their fallback; a vertex used only by degenerate faces too.
  mesh.normals = fallback;
  std::vector<vec3> group_normal;
  std::vector<uint32_t> group_index;
  for (size_t v = 0; v < nv; ++v) {
    group_normal.clear();
    group_index.clear();
    for (uint32_t a = start[v]; a < start[v + 1]; ++a) {
      const uint32_t c = corners[a];
      if (degenerate[c]) continue;
      const vec3 n = corner_normal[c];
      size_t g = 0;
      while (g < group_normal.size() && !same_bits(group_normal[g], n)) ++g;
      if (g == group_normal.size()) {
        uint32_t index = uint32_t(v);
        if (g > 0) {
          index = uint32_t(mesh.positions.size());
          mesh.positions.push_back(mesh.positions[v]);
          mesh.normals.push_back(n);
        } else {
          mesh.normals[v] = n;
        }
        group_normal.push_back(n);
        group_index.push_back(index);
      }
      mesh.indices[c] = group_index[g];
    }
    // Degenerate corners keep index v, which is the first group (or the fallback normal).
  }
}

}  // namespace glint::geom
