// Image-space passes after the tile pass's barrier, where NPR edge lines and outlines go:
// each sees the whole visible frame, read-only, and the shaded image, which it changes in
// place. The frame runs them in list order (RenderOptions::post_passes), after render() and
// reshade() alike. Does not rasterize triangles or shade surfaces.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "glint/core/image.h"
#include "glint/core/math.h"
#include "glint/scene/scene.h"

namespace glint::render {

// What visible-surface determination left for one frame: read-only views, valid during
// PostPass::run.
struct VisibleView {
  int width = 0, height = 0, samples = 1;
  // Per sample s of pixel (x, y), at index (y * width + x) * samples + s, rows top-down:
  std::span<const uint32_t> ids;  // triangle id | raster::kBackFacingBit, or kEmptySample
  std::span<const float> depth;   // window-space depth in [0, 1]
  // Per frame triangle (an id & raster::kTriangleIdMask):
  std::span<const vec3> face_normals;         // eye space, after the object's normals policy (made
                                              // for the post passes only, once per frame)
  std::span<const uint32_t> triangle_object;  // index into Scene::objects
  std::span<const uint32_t> indices;          // its 3 frame vertices
  // Per frame vertex:
  std::span<const vec4> clip;
  std::span<const vec3> eye_position;
  mat4 view{1.0f}, projection{1.0f};
  // Object i's triangles are [first_triangle[i], first_triangle[i] + triangle_count[i]) and
  // its vertices start at first_vertex[i] (mesh vertex v is frame vertex first_vertex[i] + v).
  std::span<const uint32_t> first_triangle, triangle_count, first_vertex;
};

class PostPass {
 public:
  virtual ~PostPass() = default;
  virtual std::string_view name() const = 0;
  // Runs once per frame after every tile is shaded, inside the render's arena (it may use
  // TBB). `scene` is the scene being rendered (per-object settings, meshes). The image it
  // leaves must not depend on the number of threads. Throws glint::Error only for limits.
  virtual void run(const Scene& scene, const VisibleView& frame, FloatImage& image) const = 0;
};

}  // namespace glint::render
