#include "glint/geom/primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

#include "glint/core/error.h"

namespace glint::geom {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

// Face normals plus glref's smooth normals (unweighted average, no crease).
Mesh finish(Mesh m) {
  compute_vertex_normals(m, NormalWeighting::uniform, 180.0f);
  return m;
}

// glref's grid(): (n x n) quads with corner c and edges u, v; front normal = u x v; quad
// diagonal (i,j)-(i+1,j+1).
void append_grid(Mesh& m, dvec3 c, dvec3 u, dvec3 v, int n) {
  const uint32_t base = uint32_t(m.positions.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      m.positions.push_back(vec3(c + u * (double(i) / n) + v * (double(j) / n)));
  auto id = [&](int i, int j) { return base + uint32_t(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m.indices.insert(m.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j),
                                         id(i + 1, j + 1), id(i, j + 1)});
}

// Quads of a (rows+1) x cols vertex band that wraps around in the column direction.
// Vertex (r, k) = base + r * cols + k; triangles CCW when rows run down and columns run
// towards +x seen from outside.
void append_wrapped_band(Mesh& m, uint32_t base, int rows, int cols) {
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) {
      // Unsigned arithmetic: beyond kMaxRadialVertices indices wrap instead of overflowing.
      const uint32_t row = uint32_t(r) * uint32_t(cols), next = row + uint32_t(cols);
      const uint32_t k0 = uint32_t(k), k1 = uint32_t((k + 1) % cols);
      const uint32_t tl = base + row + k0, tr = base + row + k1;
      const uint32_t bl = base + next + k0, br = base + next + k1;
      m.indices.insert(m.indices.end(), {tl, bl, br, tl, br, tr});
    }
}

// A flat disc of radius 1 at height y, its own vertices, normal +y (up) or -y.
void append_cap(Mesh& m, int segments, double y, bool up) {
  const uint32_t center = uint32_t(m.positions.size());
  const vec3 n(0.0f, up ? 1.0f : -1.0f, 0.0f);
  m.positions.push_back(vec3(0.0f, float(y), 0.0f));
  m.normals.push_back(n);
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * kPi * k / segments;
    m.positions.push_back(vec3(dvec3(std::sin(a), y, std::cos(a))));
    m.normals.push_back(n);
  }
  for (int k = 0; k < segments; ++k) {
    const uint32_t a = center + 1 + uint32_t(k), b = center + 1 + uint32_t((k + 1) % segments);
    if (up)
      m.indices.insert(m.indices.end(), {center, a, b});
    else
      m.indices.insert(m.indices.end(), {center, b, a});
  }
}

int clamp_segments(int s) {
  return std::clamp(s, 3, kMaxRadialSegments);
}

}  // namespace

Mesh icosphere(int subdiv, SphereNormals normals) {
  subdiv = std::clamp(subdiv, 0, kMaxIcosphereSubdiv);
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p = glm::normalize(p);
  std::vector<uint32_t> f = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                             4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                             6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  const size_t final_vertices = 10 * (size_t(1) << (2 * subdiv)) + 2;
  v.reserve(final_vertices);
  for (int s = 0; s < subdiv; ++s) {
    // Every triangle becomes four; the edge midpoint normalize(a + b) is made once per edge.
    std::unordered_map<uint64_t, uint32_t> mid;
    mid.reserve(f.size() / 2);
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const uint64_t k = a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
      const auto [it, inserted] = mid.try_emplace(k, uint32_t(v.size()));
      if (inserted) v.push_back(glm::normalize(v[a] + v[b]));
      return it->second;
    };
    std::vector<uint32_t> g;
    g.reserve(f.size() * 4);
    for (size_t i = 0; i < f.size(); i += 3) {
      const uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
      const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      g.insert(g.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f.swap(g);
  }
  Mesh m;
  m.positions.reserve(v.size());
  for (const auto& p : v) m.positions.push_back(vec3(p));
  m.indices = std::move(f);
  if (normals == SphereNormals::averaged) return finish(std::move(m));
  compute_face_normals(m);
  m.normals = m.positions;  // the positions are the unit vectors themselves
  return m;
}

Mesh plane(int subdiv) {
  const int n = std::clamp(subdiv, 1, kMaxGridSubdiv);
  Mesh m;
  append_grid(m, {-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, n);
  return finish(std::move(m));
}

Mesh cube(int subdiv) {
  const int n = std::clamp(subdiv, 1, kMaxGridSubdiv);
  Mesh m;
  const dvec3 x(2, 0, 0), y(0, 2, 0), z(0, 0, 2);
  const dvec3 uv[6][2] = {{y, z}, {z, y}, {z, x}, {x, z}, {x, y}, {y, x}};  // +x -x +y -y +z -z
  for (const auto& e : uv) {
    const dvec3 normal = glm::cross(e[0], e[1]) / 4.0;
    append_grid(m, normal - e[0] / 2.0 - e[1] / 2.0, e[0], e[1], n);
  }
  return finish(std::move(m));
}

Mesh uv_sphere(int segments, int rings) {
  segments = clamp_segments(segments);
  rings = std::clamp(rings, 2, kMaxRadialSegments);
  Mesh m;
  // North pole, rings - 1 latitude rings of `segments` vertices (no seam copy), south pole.
  m.positions.push_back(vec3(0.0f, 1.0f, 0.0f));
  for (int r = 1; r < rings; ++r) {
    const double phi = kPi * r / rings;
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * kPi * k / segments;
      m.positions.push_back(
          vec3(dvec3(std::sin(phi) * std::sin(a), std::cos(phi), std::sin(phi) * std::cos(a))));
    }
  }
  const uint32_t south = uint32_t(m.positions.size());
  m.positions.push_back(vec3(0.0f, -1.0f, 0.0f));
  for (int k = 0; k < segments; ++k)
    m.indices.insert(m.indices.end(), {0u, 1u + uint32_t(k), 1u + uint32_t((k + 1) % segments)});
  append_wrapped_band(m, 1, rings - 2, segments);
  const uint32_t last = 1 + uint32_t(rings - 2) * uint32_t(segments);
  for (int k = 0; k < segments; ++k)
    m.indices.insert(m.indices.end(),
                     {last + uint32_t(k), south, last + uint32_t((k + 1) % segments)});
  m.normals = m.positions;  // exact: the unit position (computed in double)
  compute_face_normals(m);
  return m;
}

Mesh cylinder(int segments) {
  segments = clamp_segments(segments);
  Mesh m;
  for (double y : {1.0, -1.0})
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * kPi * k / segments;
      m.positions.push_back(vec3(dvec3(std::sin(a), y, std::cos(a))));
      m.normals.push_back(vec3(dvec3(std::sin(a), 0.0, std::cos(a))));
    }
  append_wrapped_band(m, 0, 1, segments);
  append_cap(m, segments, 1.0, true);
  append_cap(m, segments, -1.0, false);
  compute_face_normals(m);
  return m;
}

Mesh cone(int segments) {
  segments = clamp_segments(segments);
  Mesh m;
  // The side's normal at angle a is (2 sin a, 1, 2 cos a) / sqrt(5) (height 2, radius 1). The
  // apex has none, so each side triangle gets its own apex vertex carrying the normal at the
  // middle of its segment (the usual compromise; the apex is a hard point).
  const double inv = 1.0 / std::sqrt(5.0);
  auto side_normal = [&](double a) {
    return vec3(dvec3(2.0 * std::sin(a), 1.0, 2.0 * std::cos(a)) * inv);
  };
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * kPi * k / segments;
    m.positions.push_back(vec3(dvec3(std::sin(a), -1.0, std::cos(a))));
    m.normals.push_back(side_normal(a));
  }
  for (int k = 0; k < segments; ++k) {
    const uint32_t apex = uint32_t(m.positions.size());
    m.positions.push_back(vec3(0.0f, 1.0f, 0.0f));
    m.normals.push_back(side_normal(2.0 * kPi * (k + 0.5) / segments));
    m.indices.insert(m.indices.end(), {apex, uint32_t(k), uint32_t((k + 1) % segments)});
  }
  append_cap(m, segments, -1.0, false);
  compute_face_normals(m);
  return m;
}

Mesh torus(int major_segments, int minor_segments, float major, float minor) {
  major_segments = clamp_segments(major_segments);
  minor_segments = clamp_segments(minor_segments);
  Mesh m;
  const size_t count = size_t(major_segments) * size_t(minor_segments);
  m.positions.reserve(count);
  m.normals.reserve(count);
  // Vertex (j, i): i around y (u), j around the tube (v); rows run over v, so a row step goes
  // around the tube and a column step around y: du x dv points outwards.
  for (int j = 0; j < minor_segments; ++j) {
    const double v = 2.0 * kPi * j / minor_segments;
    for (int i = 0; i < major_segments; ++i) {
      const double u = 2.0 * kPi * i / major_segments;
      const double ring = double(major) + double(minor) * std::cos(v);
      m.positions.push_back(
          vec3(dvec3(ring * std::sin(u), double(minor) * std::sin(v), ring * std::cos(u))));
      m.normals.push_back(
          vec3(dvec3(std::cos(v) * std::sin(u), std::sin(v), std::cos(v) * std::cos(u))));
    }
  }
  for (int j = 0; j < minor_segments; ++j) {
    const int j1 = (j + 1) % minor_segments;
    for (int i = 0; i < major_segments; ++i) {
      const int i1 = (i + 1) % major_segments;
      auto id = [&](int jj, int ii) {
        return uint32_t(jj) * uint32_t(major_segments) + uint32_t(ii);
      };
      m.indices.insert(m.indices.end(),
                       {id(j, i), id(j, i1), id(j1, i1), id(j, i), id(j1, i1), id(j1, i)});
    }
  }
  compute_face_normals(m);
  return m;
}

Mesh heightfield(int subdiv, const std::function<float(float, float)>& f) {
  const int n = std::clamp(subdiv, 1, kMaxGridSubdiv);
  Mesh m;
  append_grid(m, {-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, n);
  for (vec3& p : m.positions) p.y = f(p.x, p.z);
  return finish(std::move(m));
}

void heightfield_grid(int subdiv, const std::function<void(float, float)>& visit) {
  const int n = std::clamp(subdiv, 1, kMaxGridSubdiv);
  // append_grid's vertex (i, j) with heightfield's corner and axes.
  const dvec3 c{-1, 0, -1}, u{0, 0, 2}, v{2, 0, 0};
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const vec3 p(c + u * (double(i) / n) + v * (double(j) / n));
      visit(p.x, p.z);
    }
}

Mesh heightfield(const std::vector<float>& heights, int width, int height) {
  Mesh m;
  if (width < 2 || height < 2 || heights.size() < size_t(width) * size_t(height)) return m;
  m.positions.reserve(size_t(width) * size_t(height));
  for (int i = 0; i < height; ++i)
    for (int j = 0; j < width; ++j) {
      const double x = -1.0 + 2.0 * double(j) / (width - 1);
      const double z = -1.0 + 2.0 * double(i) / (height - 1);
      m.positions.push_back(vec3(float(x), heights[size_t(i) * width + j], float(z)));
    }
  auto id = [&](int i, int j) { return uint32_t(i) * uint32_t(width) + uint32_t(j); };
  for (int i = 0; i + 1 < height; ++i)
    for (int j = 0; j + 1 < width; ++j)
      m.indices.insert(m.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j),
                                         id(i + 1, j + 1), id(i, j + 1)});
  return finish(std::move(m));
}

Mesh triangle_mesh(std::vector<vec3> positions, std::vector<uint32_t> indices,
                   std::vector<vec3> normals, NormalWeighting weighting, float crease_angle_deg) {
  if (indices.size() % 3 != 0)
    throw Error("triangle mesh: " + std::to_string(indices.size()) +
                " indices is not a multiple of 3");
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= positions.size())
      throw Error("triangle mesh: index " + std::to_string(indices[i]) + " at position " +
                  std::to_string(i) + " is out of range (" + std::to_string(positions.size()) +
                  " vertices)");
  if (!normals.empty() && normals.size() != positions.size())
    throw Error("triangle mesh: " + std::to_string(normals.size()) + " normals for " +
                std::to_string(positions.size()) + " vertices");
  Mesh m;
  m.positions = std::move(positions);
  m.indices = std::move(indices);
  if (normals.empty()) {
    compute_vertex_normals(m, weighting, crease_angle_deg);
  } else {
    m.normals = std::move(normals);
    compute_face_normals(m);
  }
  return m;
}

}  // namespace glint::geom
