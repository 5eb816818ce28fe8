#include "render/vertex_stage.h"

#include <algorithm>
#include <limits>
#include <string>

#include "core/fma.h"
#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/render/camera.h"
#include "render/transform.h"

namespace glint::render {
namespace {

// Vertices per task: large enough to amortise scheduling, small enough to balance 2-16 cores.
constexpr size_t kVertexGrain = 4096;

vec3 apply_policy(vec3 n, NormalsPolicy policy, float rescale) {
  switch (policy) {
    case NormalsPolicy::normalize: {
      const float len2 = glm::dot(n, n);
      return len2 > 0.0f ? n / std::sqrt(len2) : n;
    }
    case NormalsPolicy::rescale:
      return n * rescale;
    case NormalsPolicy::none:
      return n;
  }
  return n;
}

// Clip position, eye position and eye normal of mesh vertices [begin, end), stored from
// `first` on: the vertex stage's inner loop, built for FMA CPUs too (core/fma.h).
GLINT_FMA_CLONES void transform_vertices(const geom::Mesh& mesh, NormalsPolicy policy,
                                         const mat4& mv, const mat4& mvp, const mat3& normal_matrix,
                                         float rescale, size_t begin, size_t end, size_t first,
                                         VisibleFrame& frame) {
  for (size_t v = begin; v < end; ++v) {
    const vec4 p(mesh.positions[v], 1.0f);
    const size_t g = first + v;
    frame.clip[g] = transform_left_to_right(mvp, p);
    frame.eye_position[g] = vec3(mv * p);
    frame.eye_normal[g] = apply_policy(normal_matrix * mesh.normals[v], policy, rescale);
  }
}

}  // namespace

float rescale_normal_factor(const mat4& model_view) {
  // Mesa: f = m[2]^2 + m[6]^2 + m[10]^2 of the inverse model-view (its third row), and the
  // normal is scaled by 1/sqrt(f): exact for uniform scale, as GL_RESCALE_NORMAL specifies.
  const mat3 inv = glm::inverse(mat3(model_view));
  const float f = inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2];
  return f > 0.0f ? 1.0f / std::sqrt(f) : 1.0f;
}

vec3 eye_face_normal(const VisibleFrame& frame, uint32_t tri) {
  const uint32_t oi = frame.triangle_object[tri];
  const ObjectRange& r = frame.ranges[oi];
  const vec3 n = frame.key.objects[oi].mesh->face_normals[tri - r.first_triangle];
  return apply_policy(r.normal_matrix * n, r.normals, r.rescale);
}

void run_vertex_stage(const Scene& scene, VisibleFrame& frame) {
  frame.view = view_matrix(scene.camera);
  frame.projection = projection_matrix(scene.camera, scene.image.width, scene.image.height);

  size_t vertices = 0, triangles = 0;
  bool any_colored = false;
  frame.ranges.clear();
  for (const Object& o : scene.objects) {
    ObjectRange r;
    r.first_vertex = uint32_t(vertices);
    r.vertex_count = uint32_t(o.mesh->vertex_count());
    r.first_triangle = uint32_t(triangles);
    r.triangle_count = uint32_t(o.mesh->triangle_count());
    r.colored = !o.mesh->colors.empty();
    if (r.colored && o.mesh->colors.size() != o.mesh->vertex_count())
      throw Error("object \"" + o.name + "\": its mesh has " +
                  std::to_string(o.mesh->colors.size()) + " vertex colours for " +
                  std::to_string(o.mesh->vertex_count()) + " vertices");
    any_colored |= r.colored;
    vertices += o.mesh->vertex_count();
    triangles += o.mesh->triangle_count();
    // Triangle ids share 32 bits with the facing flag; vertex ids must fit 32 bits.
    if (triangles > raster::kTriangleIdMask || vertices > std::numeric_limits<uint32_t>::max())
      throw Error("scene too large: more than 2^31 triangles in one frame");
    frame.ranges.push_back(r);
  }
  frame.clip.resize(vertices);
  frame.eye_position.resize(vertices);
  frame.eye_normal.resize(vertices);
  frame.vertex_color.resize(any_colored ? vertices : 0);
  frame.indices.resize(triangles * 3);
  frame.triangle_object.resize(triangles);

  par::parallel_for(size_t(0), scene.objects.size(), [&](size_t oi) {
    const Object& o = scene.objects[oi];
    const geom::Mesh& mesh = *o.mesh;
    // The model-view and MVP are formed in float exactly as GL does (V·M, then P·(V·M)).
    const mat4 mv = frame.view * o.model;
    const mat4 mvp = frame.projection * mv;
    ObjectRange& r = frame.ranges[oi];
    r.normal_matrix = glm::transpose(glm::inverse(mat3(mv)));
    r.rescale = rescale_normal_factor(mv);
    r.normals = o.normals;
    const mat3 normal_matrix = r.normal_matrix;
    const float rescale = r.rescale;

    par::parallel_for(par::blocked_range<size_t>(0, mesh.vertex_count(), kVertexGrain),
                      [&](const par::blocked_range<size_t>& br) {
                        transform_vertices(mesh, o.normals, mv, mvp, normal_matrix, rescale,
                                           br.begin(), br.end(), r.first_vertex, frame);
                      });
    if (r.colored)
      std::copy(mesh.colors.begin(), mesh.colors.end(),
                frame.vertex_color.begin() + r.first_vertex);
    par::parallel_for(par::blocked_range<size_t>(0, mesh.triangle_count(), kVertexGrain),
                      [&](const par::blocked_range<size_t>& br) {
                        for (size_t t = br.begin(); t < br.end(); ++t) {
                          const size_t g = r.first_triangle + t;
                          for (int k = 0; k < 3; ++k)
                            frame.indices[3 * g + k] = r.first_vertex + mesh.indices[3 * t + k];
                          frame.triangle_object[g] = uint32_t(oi);
                        }
                      });
  });
}

}  // namespace glint::render
