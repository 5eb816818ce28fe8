// The tile rasterizer: answers "which triangle is visible at each sample" and nothing else.
// setup() clips triangles in homogeneous space, snaps them to fixed point, culls, computes
// edge and depth planes once per triangle, and bins them into kTileSize² tiles in submission
// order; rasterize_tile() then fills one tile of the visibility buffer. Knows nothing of
// lighting, materials or colour (raster/ never includes shade/).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "glint/core/math.h"
#include "glint/raster/sample_pattern.h"
#include "glint/raster/visibility.h"

namespace glint::raster {

// Tiles are the unit of parallel work (64 = llvmpipe's tile size: a 64×64 tile of 16
// samples/pixel fits ids + depth in 512 KiB, roughly L2).
inline constexpr int kTileSize = 64;

// Window coordinates snap to 1/256 pixel (D3D10+ and llvmpipe use 8 bits as well): fine enough
// that snapping moves a vertex by at most 1/512 pixel, coarse enough for 64-bit edge functions
// with a wide guard band (limits in src/raster/frame_setup.h).
inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixelScale = 1 << kSubpixelBits;

// Largest supported width or height. Together with kSubpixelBits and the guard band this bounds
// every fixed-point coordinate below 2^24 (exact in float) and every edge value below 2^50;
// setup() throws glint::Error for a larger framebuffer.
inline constexpr int kMaxFramebufferDim = 16384;

enum class Cull { none, back, front };  // front = counter-clockwise in window space (GL)

// A run of triangles drawn with one culling mode, in submission order.
struct DrawCall {
  uint32_t first_triangle = 0;  // index into RasterInput::indices / 3
  uint32_t triangle_count = 0;
  Cull cull = Cull::none;
};

struct RasterInput {
  int width = 0;
  int height = 0;
  int samples = 1;                    // 1, 4 or 16 (sample_pattern.h)
  std::span<const vec4> clip;         // clip-space vertex positions (GL convention)
  std::span<const uint32_t> indices;  // 3 per triangle into `clip`; triangle id = position / 3
  std::span<const DrawCall> draws;    // covers the triangles to draw, in order
};

// Everything setup() computed: per-triangle fixed-point edges and depth planes, and the bins.
// Opaque to callers; immutable after setup; shared by all tile tasks.
class FrameSetup;

struct FrameSetupDeleter {
  void operator()(FrameSetup* p) const;
};
using FrameSetupPtr = std::unique_ptr<FrameSetup, FrameSetupDeleter>;

// Runs setup and binning. Uses the current arena (the caller limits threads with a
// par::task_arena, glint/core/parallel.h); the result does not depend on the number of
// threads. Triangles and vertex indices outside `indices` / `clip` are skipped. Throws glint::Error
// for a size outside [1, kMaxFramebufferDim] or an unsupported sample count (the caller validates
// options first). `reuse`, a previous frame's setup, lends its buffers to this one (fewer fresh
// pages).
FrameSetupPtr setup(const RasterInput& input, FrameSetupPtr reuse = nullptr);

int tile_count_x(const FrameSetup& s);
int tile_count_y(const FrameSetup& s);
// Triangles that survived clipping, culling and the "covers no sample position" test; a
// triangle cut by the near or far plane counts once per piece of its clipped fan.
size_t setup_triangle_count(const FrameSetup& s);
// Bytes the setup holds (vertex scratch, triangle records, spill, bins), for memory reports.
size_t setup_memory_bytes(const FrameSetup& s);

// Rasterizes tile (tx, ty) into `out`, which must have been made with make_visibility() for the
// same size and sample count (else glint::Error). First resets the tile to kEmptySample / depth
// 1, then draws its bin in submission order with GL_LESS. Writes only that tile's samples, so
// tiles may run concurrently.
void rasterize_tile(const FrameSetup& s, int tx, int ty, VisibilityBuffer& out);

}  // namespace glint::raster
