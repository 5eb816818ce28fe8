// The state kept between visible-surface determination and shading: transformed geometry,
// the triangle setup and the visibility buffer. Internal to render/.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "glint/core/huge_pages.h"
#include "glint/raster/raster.h"
#include "glint/raster/visibility.h"
#include "glint/render/render.h"

namespace glint::render {

// Where one object's vertices and triangles live in the frame-wide arrays.
struct ObjectRange {
  uint32_t first_vertex = 0;
  uint32_t vertex_count = 0;
  uint32_t first_triangle = 0;
  uint32_t triangle_count = 0;
  // How the object's normals reach eye space.
  mat3 normal_matrix{1.0f};  // inverse transpose of the model-view
  float rescale = 1.0f;      // GL_RESCALE_NORMAL factor
  NormalsPolicy normals = NormalsPolicy::normalize;
  bool colored = false;  // the mesh has vertex colours: VisibleFrame::vertex_color holds them
};

// What must be equal between two scenes for visibility to be reusable.
struct GeometryKey {
  struct ObjectKey {
    std::shared_ptr<const geom::Mesh> mesh;  // kept alive for the comparison and face normals
    mat4 model;
    CullMode cull;
    NormalsPolicy normals;
  };
  Camera camera;
  int width = 0, height = 0, samples = 1;
  std::vector<ObjectKey> objects;
};

class VisibleFrame {
 public:
  GeometryKey key;
  mat4 view{1.0f};
  mat4 projection{1.0f};
  std::vector<ObjectRange> ranges;  // one per scene object
  // Frame-sized arrays, written in full by the vertex stage (huge pages, no zero fill).
  FrameVector<vec4> clip;          // per vertex
  FrameVector<vec3> eye_position;  // per vertex
  FrameVector<vec3> eye_normal;    // per vertex, after the normals policy
  // Per vertex, written only in the ranges of colored objects; empty when no object is.
  FrameVector<vec3> vertex_color;
  FrameVector<uint32_t> indices;          // frame-wide vertex indices, 3 per triangle
  FrameVector<uint32_t> triangle_object;  // per triangle: index into ranges / scene objects
  raster::VisibilityBuffer visibility;
  // With RenderOptions::keep_weights: per tile (row-major), the interpolation weights
  // float(barycentrics) of each of its shading requests in request order; else empty.
  std::vector<std::vector<vec3>> tile_weights;
  // With keep_weights too: the vertices and triangles some sample of the visibility sees,
  // ascending (so grouped by object), and where each object's run starts in them (one entry
  // per object and one past the end). reshade() lights only these for face- and vertex-lit
  // models: no other lit colour is ever read. Empty otherwise (every vertex and face is lit).
  std::vector<uint32_t> seen_vertices, seen_triangles;
  std::vector<size_t> seen_vertex_begin, seen_triangle_begin;
  raster::FrameSetupPtr setup;  // kept only to lend its buffers to the next frame's setup
};

}  // namespace glint::render
