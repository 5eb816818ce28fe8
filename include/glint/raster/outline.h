// Image-space outlines: line coverage where the visibility buffer shows a discontinuity in
// object, depth or normal between neighbouring pixels, for meshes without usable adjacency
// (triangle soups). Reads only the visibility buffer and per-triangle data the caller maps;
// does not composite (raster/lines.h composite_coverage does) and knows no scene.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "glint/core/math.h"
#include "glint/raster/visibility.h"

namespace glint::raster {

struct OutlineInput {
  // Per visibility-buffer triangle id (without kBackFacingBit): the object it belongs to.
  // Ids at or beyond its size count as no object (like an empty sample).
  std::span<const uint32_t> triangle_object;
  // Per triangle id: unit face normal, any one space for all (eye space, say); flipped for a
  // sample that shows the triangle's back face. Empty turns the normal test off.
  std::span<const vec3> face_normals;
  // Per object: nonzero to outline it. Objects at or beyond its size are not outlined.
  std::span<const uint8_t> object_enabled;
};

struct OutlineParams {
  // The camera's projection, to turn window depth back into eye distance (a depth jump is
  // judged in eye space, where it means a step in the scene, not in the nonlinear depth).
  bool orthographic = false;
  float near_plane = 0.1f, far_plane = 100.0f;
  // Depth discontinuity: eye distances d1 < d2 with d2 - d1 > depth_ratio · d1. 0.1 (a 10%
  // step) ignores surfaces up to ~85° from facing the eye at 1/1000-radian pixels and keeps an
  // object 10% behind another separate.
  float depth_ratio = 0.1f;
  // Normal discontinuity: n1·n2 < cos(normal_angle_deg); 45° ≈ Blender Freestyle's default
  // crease (45.57°). Above 180 turns it off.
  float normal_angle_deg = 45.0f;
};

// For every pixel (row-major, width × height), the fraction of its samples that lie on an
// outline. Sample s of a pixel and sample s of each 4-neighbour form a pair; the pair is a
// discontinuity when exactly one shows a surface, or their objects differ, or (same object)
// their eye distances or facing-corrected normals differ beyond the thresholds. A
// discontinuity counts when either side's object is enabled, and marks the nearer sample of
// the pair (equal depth: the one earlier in row-major order), so outlines are one sample wide
// and lie on the front object, never on the background. Parallel over rows in oneTBB's
// current arena; the result does not depend on the number of threads. `coverage` is resized
// and overwritten. Throws glint::Error when the visibility buffer's arrays do not match its
// size.
void outline_coverage(const VisibilityBuffer& visibility, const OutlineInput& input,
                      const OutlineParams& params, std::vector<float>& coverage);

}  // namespace glint::raster
