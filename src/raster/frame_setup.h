// What setup() hands the tile rasterizer: fixed-point triangle records, the sample grid and the
// per-tile bins, plus the edge-function helpers both sides evaluate. Private to src/raster/.
//
// Coordinates are integers in 1/kSubpixelScale pixel, in *buffer* space: x right, y DOWN (row 0
// of the visibility buffer is the top of the image; buffer y = height - GL window y). A pixel
// (px, py) spans [px, px+1) × [py, py+1) pixels, its centre is (px+0.5, py+0.5), and sample s
// sits at (px * 256 + ox[s], py * 256 + oy[s]).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "glint/core/huge_pages.h"
#include "glint/raster/raster.h"

namespace glint::raster {

// x and y are clipped against |x|, |y| <= kGuardBandNdc * w only where a vertex falls outside;
// 4 keeps a triangle up to 4× the screen unclipped (GPUs use a similar band) while the range
// below still fits.
inline constexpr int kGuardBandNdc = 4;

// Window x lies in [(1 - g) / 2, (1 + g) / 2] · width, buffer y likewise, so every snapped
// coordinate (and a sample position, which lies within the framebuffer) has |c| <= kMaxCoord.
inline constexpr int64_t kMaxCoord =
    int64_t(kGuardBandNdc + 1) * kMaxFramebufferDim / 2 * kSubpixelScale + 64 * kSubpixelScale;
// Differences of two such coordinates are exact in float: depth evaluation relies on it.
static_assert(kMaxCoord < (int64_t(1) << 24), "sub-pixel coordinates must stay float-exact");
// An edge value a·X + b·Y + c is a sum of two products of differences (each < 2·kMaxCoord) plus
// block offsets: far inside int64, so no supported framebuffer can overflow an edge function.
static_assert(2 * (2 * kMaxCoord) * (2 * kMaxCoord) < (int64_t(1) << 60),
              "edge functions must not overflow int64");
// Pixel bounding boxes are stored as uint16.
static_assert(kMaxFramebufferDim <= 65536);
static_assert(kMaxFramebufferDim % kTileSize == 0);

// One triangle after clipping, snapping and culling: 48 bytes, written once by setup and read
// by every tile it is binned into. With the 16-byte projected vertex and an 8-byte bin entry
// per (triangle, tile), 1M triangles over 0.5M vertices take ~65 MiB a frame.
//
// Vertices are reordered so that the edge functions below are positive inside, i.e.
// (x1 - x0)·(y2 - y0) - (x2 - x0)·(y1 - y0) > 0 in y-down buffer space: clockwise as seen on
// screen (and in GL window space).
struct TriSetup {
  int32_t x[3], y[3];           // snapped vertices, buffer space
  float z0, dzdx, dzdy;         // window depth at vertex 0; its gradient per sub-pixel step
  uint32_t id;                  // triangle id | kBackFacingBit
  uint16_t px0, py0, px1, py1;  // inclusive pixel box holding every sample it can cover
};
static_assert(sizeof(TriSetup) == 48);

// Sample offsets of one pattern in sub-pixels, with their bounding box.
struct SampleGrid {
  int count = 1;
  int32_t ox[16] = {}, oy[16] = {};
  int32_t ox_min = 0, ox_max = 0, oy_min = 0, oy_max = 0;
};

// E_i(X, Y) = a_i·X + b_i·Y + c_i for the edge from vertex i to i+1. A sample is covered iff all
// three are >= 0: c carries the fill-rule bias, so the tie E == 0 counts only on a left or
// bottom edge.
//
// Fill rule (llvmpipe's, into a framebuffer object; stated in buffer space with y down): a
// sample exactly on an edge belongs to the triangle iff the edge is a *left* edge (not
// horizontal, triangle to its right) or a *bottom* edge (horizontal, triangle above it).
// llvmpipe applies D3D's top-left rule to its own rows, and in an FBO its row 0 is GL's bottom
// row (st_atom_rasterizer.c sets bottom_edge_rule only for window-system buffers), so its
// "top" is glint's bottom. With the inside-positive winding an edge going up (dy < 0) is a
// left edge and one going left on a horizontal (dy == 0, dx < 0) is a bottom edge. Two
// triangles sharing an edge see it with opposite directions, so exactly one of them owns a
// sample on it.
inline constexpr bool owns_edge_ties(int64_t dx, int64_t dy) {
  return dy < 0 || (dy == 0 && dx < 0);
}

struct Edges {
  int64_t a[3], b[3], c[3];
};

inline Edges make_edges(const TriSetup& t) {
  Edges e;
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const int64_t dx = int64_t(t.x[j]) - t.x[i];
    const int64_t dy = int64_t(t.y[j]) - t.y[i];
    e.a[i] = -dy;
    e.b[i] = dx;
    e.c[i] = dy * t.x[i] - dx * t.y[i] - (owns_edge_ties(dx, dy) ? 0 : 1);
  }
  return e;
}

// Largest and smallest value of edge i over the samples of an n×n pixel block, relative to its
// value at the block's top-left corner (X, Y) = (bx·256, by·256).
struct BlockBounds {
  int64_t hi[3], lo[3];
};

inline BlockBounds block_bounds(const Edges& e, const SampleGrid& g, int n) {
  BlockBounds r;
  const int64_t span = int64_t(n - 1) * kSubpixelScale;
  for (int i = 0; i < 3; ++i) {
    const int64_t ax_lo = e.a[i] * g.ox_min, ax_hi = e.a[i] * (span + g.ox_max);
    const int64_t by_lo = e.b[i] * g.oy_min, by_hi = e.b[i] * (span + g.oy_max);
    r.hi[i] = std::max(ax_lo, ax_hi) + std::max(by_lo, by_hi);
    r.lo[i] = std::min(ax_lo, ax_hi) + std::min(by_lo, by_hi);
  }
  return r;
}

inline int64_t edge_at(const Edges& e, int i, int64_t X, int64_t Y) {
  return e.a[i] * X + e.b[i] * Y + e.c[i];
}

enum class BlockCover { none, partial, full };

inline BlockCover classify_block(const Edges& e, const BlockBounds& bb, int px, int py) {
  const int64_t X = int64_t(px) * kSubpixelScale, Y = int64_t(py) * kSubpixelScale;
  bool full = true;
  for (int i = 0; i < 3; ++i) {
    const int64_t v = edge_at(e, i, X, Y);
    if (v + bb.hi[i] < 0) return BlockCover::none;
    full = full && v + bb.lo[i] >= 0;
  }
  return full ? BlockCover::full : BlockCover::partial;
}

// A vertex after projection: snapped buffer-space position and window depth (16 bytes).
// x, y and z are meaningful only when no clip bit (kClipAll) is set in `outcode`.
struct WinVertex {
  int32_t x, y;
  float z;
  uint32_t outcode;
};

// Triangles binned to one tile, in submission order.
class FrameSetup {
 public:
  int width = 0, height = 0, samples = 1;
  int tiles_x = 0, tiles_y = 0;
  SampleGrid grid;
  // Triangle records of each fixed chunk of the input, in submission order: chunk c writes its
  // slice of `records` (one slot per input triangle), or `spill[c]` when clipping into fans
  // makes it outgrow that slice.
  HugeBuffer<TriSetup> records;
  HugeBuffer<WinVertex> vertices;  // setup's scratch: window positions and outcodes
  std::vector<std::vector<TriSetup>> spill;
  std::vector<std::span<const TriSetup>> chunks;
  // Bin of tile t: bins[tile_start[t] .. tile_start[t + 1]).
  HugeBuffer<const TriSetup*> bins;
  std::vector<uint32_t> tile_start;
  size_t triangle_count = 0;
};

}  // namespace glint::raster
