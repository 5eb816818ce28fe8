#include "glint/geom/edges.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace glint::geom {
namespace {

// Edges per parallel chunk: fixed by the input alone (never by the thread count), and large
// enough that the per-chunk prefix sum is negligible.
constexpr size_t kEdgeChunk = 16384;

struct Classifier {
  const Mesh& mesh;
  const EdgeQuery& query;
  float crease_cos;  // n1·n2 below this is a crease; -2 (never) when creases are off

  uint8_t operator()(const Edge& e) const {
    if (e.v0 == e.v1 || e.face0 == kNoFace) return 0;
    if (e.face1 == kNoFace) return query.boundary ? kEdgeBoundary : 0;
    const vec3 n1 = mesh.face_normals[e.face0], n2 = mesh.face_normals[e.face1];
    uint8_t kinds = 0;
    if (query.silhouette) {
      const vec3 to_eye =
          query.view.orthographic ? query.view.toward_eye : query.view.eye - mesh.positions[e.v0];
      const float s1 = glm::dot(to_eye, n1), s2 = glm::dot(to_eye, n2);
      // (s1 s2 <= 0) without the product, which could underflow to 0 for tiny factors.
      if ((s1 <= 0.0f && s2 >= 0.0f) || (s1 >= 0.0f && s2 <= 0.0f)) kinds |= kEdgeSilhouette;
    }
    if (glm::dot(n1, n2) < crease_cos) kinds |= kEdgeCrease;
    return kinds;
  }
};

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
  const Classifier classify{mesh, query, crease_cos};

  // Pass 1: kinds per edge and a count per chunk; pass 2: each chunk writes its slice.
  const size_t n = edges.size();
  const size_t chunks = (n + kEdgeChunk - 1) / kEdgeChunk;
  std::vector<uint8_t> kinds(n);
  std::vector<size_t> start(chunks + 1, 0);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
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
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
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
