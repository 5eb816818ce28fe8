// Helpers for the rasterizer tests: hand-built RasterInputs and whole-frame rendering.
#pragma once

#include <cstdint>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/raster/raster.h"

namespace glint::raster::test {

// Triangles, their vertices and draw calls, owning what a RasterInput points at.
struct Mesh {
  std::vector<vec4> clip;
  std::vector<uint32_t> indices;
  std::vector<DrawCall> draws;

  uint32_t add_vertex(const vec4& v) {
    clip.push_back(v);
    return uint32_t(clip.size() - 1);
  }
  // Adds a triangle (and a draw call of its own) and returns its id.
  uint32_t add_triangle(uint32_t a, uint32_t b, uint32_t c, Cull cull = Cull::none) {
    const uint32_t id = uint32_t(indices.size() / 3);
    indices.insert(indices.end(), {a, b, c});
    draws.push_back(DrawCall{id, 1, cull});
    return id;
  }
  uint32_t add_triangle(const vec4& a, const vec4& b, const vec4& c, Cull cull = Cull::none) {
    return add_triangle(add_vertex(a), add_vertex(b), add_vertex(c), cull);
  }

  RasterInput input(int width, int height, int samples) const {
    RasterInput in;
    in.width = width;
    in.height = height;
    in.samples = samples;
    in.clip = clip;
    in.indices = indices;
    in.draws = draws;
    return in;
  }
};

// A vertex at buffer position (x, y) in pixels (y down, as the visibility buffer's rows) and
// window depth z, as clip coordinates with w = 1. Exact for power-of-two sizes and positions
// on the 1/256 grid.
inline vec4 at_pixel(float x, float y, float z, int width, int height) {
  return vec4(2.0f * x / float(width) - 1.0f, 1.0f - 2.0f * y / float(height), 2.0f * z - 1.0f,
              1.0f);
}

// Sets up and rasterizes every tile (tiles in parallel in the current arena).
inline VisibilityBuffer render(const RasterInput& in) {
  FrameSetupPtr s = setup(in);
  VisibilityBuffer v = make_visibility(in.width, in.height, in.samples);
  const int tx = tile_count_x(*s), ty = tile_count_y(*s);
  par::parallel_for(0, tx * ty, [&](int t) { rasterize_tile(*s, t % tx, t / tx, v); });
  return v;
}

// Renders each draw call on its own and counts, per sample, how many of them cover it.
inline std::vector<int> hits_per_sample(const Mesh& m, int width, int height, int samples) {
  std::vector<int> hits(size_t(width) * size_t(height) * size_t(samples), 0);
  for (const DrawCall& d : m.draws) {
    Mesh one = m;
    one.draws = {d};
    const VisibilityBuffer v = render(one.input(width, height, samples));
    for (size_t i = 0; i < hits.size(); ++i) hits[i] += v.ids[i] != kEmptySample;
  }
  return hits;
}

// Pixels (x, y) with sample 0 covered by triangle `id` (ignoring the facing bit).
inline std::vector<std::pair<int, int>> covered_pixels(const VisibilityBuffer& v, uint32_t id) {
  std::vector<std::pair<int, int>> r;
  for (int y = 0; y < v.height; ++y) {
    for (int x = 0; x < v.width; ++x) {
      const uint32_t s = v.ids[v.index(x, y, 0)];
      if (s != kEmptySample && (s & kTriangleIdMask) == id) r.emplace_back(x, y);
    }
  }
  return r;
}

}  // namespace glint::raster::test
