#include "glint/geom/edges.h"

#include <algorithm>
#include <cmath>

#include "glint/core/parallel.h"

namespace glint::geom {
namespace {

// Edges per parallel chunk: fixed by the input alone (never by the thread count), and large
// enough that the per-chunk prefix sum is negligible.
constexpr size_t kEdgeChunk = 16384;

struct Classifier {
  const Mesh& mesh;
  const EdgeQuery& query;
  const std::vector<float>& facing;  // per face: (e·n), > 0 toward the eye
  float crease_cos;                  // n1·n2 below this is a crease; -2 (never) when off

  uint8_t operator()(const Edge& e) const {
    if (e.v0 == e.v1 || e.face0 == kNoFace) return 0;
    if (e.face1 == kNoFace) return query.boundary ? kEdgeBoundary : 0;
    uint8_t kinds = 0;
    if (query.silhouette) {
      const float s1 = facing[e.face0], s2 = facing[e.face1];
      // (s1 s2 <= 0) without the product, which could underflow to 0 for tiny factors.
      if ((s1 <= 0.0f && s2 >= 0.0f) || (s1 >= 0.0f && s2 <= 0.0f)) kinds |= kEdgeSilhouette;
    }
    if (crease_cos > -2.0f &&
        glm::dot(mesh.face_normals[e.face0], mesh.face_normals[e.face1]) < crease_cos)
      kinds |= kEdgeCrease;
    return kinds;
  }
};

// e·n of every face, e taken at the face's first corner: one facing decision per face, so
// that all edges of a face agree on it (rounding cannot make a face front-facing for one
// edge and back-facing for the next) and silhouette loops close.
void face_facing(const Mesh& mesh, const EdgeView& view, std::vector<float>& facing) {
  const size_t nt = mesh.triangle_count();
  facing.resize(nt);
  par::parallel_for(
      par::blocked_range<size_t>(0, nt, kEdgeChunk), [&](const par::blocked_range<size_t>& r) {
        for (size_t f = r.begin(); f != r.end(); ++f) {
          const vec3 to_eye =
              view.orthographic ? view.toward_eye : view.eye - mesh.positions[mesh.indices[3 * f]];
          facing[f] = glm::dot(to_eye, mesh.face_normals[f]);
        }
      });
}

}  // namespace

void classify_edges(const Mesh& mesh, const Adjacency& adjacency, const EdgeQuery& query,
                    std::vector<ClassifiedEdge>& out) {
  out.clear();
  const std::vector<Edge>& edges = adjacency.edges;
  float crease_cos = -2.0f;
  if (query.crease_angle_deg) {
    const double theta = std::clamp(double(*query.crease_angle_deg), 0.0, 180.0);
    crease_cos = float(std::cos(theta * 3.14159265358979323846 / 180.0));
  }
  std::vector<float> facing;
  if (query.silhouette) face_facing(mesh, query.view, facing);
  const Classifier classify{mesh, query, facing, crease_cos};

  // Pass 1: kinds per edge and a count per chunk; pass 2: each chunk writes its slice.
  const size_t n = edges.size();
  const size_t chunks = (n + kEdgeChunk - 1) / kEdgeChunk;
  std::vector<uint8_t> kinds(n);
  std::vector<size_t> start(chunks + 1, 0);
  par::parallel_for(size_t(0), chunks, [&](size_t c) {
    const size_t e0 = c * kEdgeChunk, e1 = std::min(n, e0 + kEdgeChunk);
    size_t count = 0;
    for (size_t e = e0; e < e1; ++e) {
      kinds[e] = classify(edges[e]);
      count += kinds[e] != 0;
    }
    start[c + 1] = count;
  });
  for (size_t c = 0; c < chunks; ++c) start[c + 1] += start[c];
  out.resize(start[chunks]);
  par::parallel_for(size_t(0), chunks, [&](size_t c) {
    const size_t e0 = c * kEdgeChunk, e1 = std::min(n, e0 + kEdgeChunk);
    size_t w = start[c];
    for (size_t e = e0; e < e1; ++e)
      if (kinds[e] != 0) out[w++] = ClassifiedEdge{uint32_t(e), kinds[e]};
  });
}

std::vector<ClassifiedEdge> classify_edges(const Mesh& mesh, const Adjacency& adjacency,
                                           const EdgeQuery& query) {
  std::vector<ClassifiedEdge> out;
  classify_edges(mesh, adjacency, query, out);
  return out;
}

}  // namespace glint::geom
