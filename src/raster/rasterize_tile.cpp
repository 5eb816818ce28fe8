// rasterize_tile(): coverage, depth test and visibility writes for one 64×64 tile (llvmpipe's
// lp_rast). Triangles come pre-set-up from setup.cpp; here they are only evaluated.
//
// A triangle at most kSmallExtent sub-pixels across (almost every triangle of a dense mesh) is
// scanned sample by sample over its box, with 32-bit edge values and no branches (at one sample
// per pixel four pixels of a row at a time in SSE2, part of baseline x86-64). A larger one
// walks 16×16 blocks and then 4×4 blocks, using the 64-bit edge values at block corners to
// reject blocks outside it and to fill blocks inside it without per-sample edge tests; only
// blocks on an edge are scanned sample by sample.
#include "glint/raster/raster.h"

#include <algorithm>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glint/core/error.h"
#include "raster/frame_setup.h"

namespace glint::raster {

namespace {

// 16 pixels. Over the samples of such a triangle's box an edge value is at most
// 2 · kSmallExtent · (kSmallExtent + kSubpixelScale) + 1 in magnitude, so 32 bits suffice.
constexpr int32_t kSmallExtent = 16 * kSubpixelScale;
static_assert(2 * int64_t(kSmallExtent) * (kSmallExtent + kSubpixelScale) + 1 < (int64_t(1) << 31));
constexpr int kCoarseBlock = 16;
constexpr int kFineBlock = 4;
static_assert(kTileSize % kCoarseBlock == 0 && kCoarseBlock % kFineBlock == 0);

struct Target {
  uint32_t* ids;
  float* depth;
  size_t width;
  int x0, y0, x1, y1;  // inclusive pixel rectangle of the tile inside the framebuffer
};

// A triangle prepared for evaluation in this tile.
template <int S>
struct Prepared {
  Edges e;
  int64_t sample_offset[3][S];  // a·ox[s] + b·oy[s]: edge value of sample s minus its pixel's
  float z0, dzdx, dzdy;
  int32_t vx, vy;  // vertex 0, the depth plane's origin
  uint32_t id;
};

template <int S>
void prepare(const TriSetup& t, const SampleGrid& g, Prepared<S>& p) {
  p.e = make_edges(t);
  for (int i = 0; i < 3; ++i) {
    for (int s = 0; s < S; ++s) p.sample_offset[i][s] = p.e.a[i] * g.ox[s] + p.e.b[i] * g.oy[s];
  }
  p.z0 = t.z0, p.dzdx = t.dzdx, p.dzdy = t.dzdy;
  p.vx = t.x[0], p.vy = t.y[0];
  p.id = t.id;
}

// Depth of the plane at sample (X, Y), always as (z0 + dzdy·ΔY) + dzdx·ΔX so that every path
// (scan or fill, any tile) gives the same float for the same sample. ΔX and ΔY are exact in
// float (frame_setup.h), and z is clamped to GL's depth range.
inline float row_depth(float z0, float dzdy, int32_t Y, int32_t vy) {
  return z0 + dzdy * float(Y - vy);
}
// Written as _mm_max_ps(z, 0) then _mm_min_ps(z, 1) compute, so that the SSE path below gives
// the same bits (-0 and NaN included).
inline float clamp01(float z) {
  z = z > 0.0f ? z : 0.0f;
  return z < 1.0f ? z : 1.0f;
}

// Per-sample edge test, depth test and write over pixels [x0, x1] × [y0, y1].
template <int S>
void scan(const Prepared<S>& p, const SampleGrid& g, const Target& t, int x0, int y0, int x1,
          int y1) {
  const int64_t step[3] = {p.e.a[0] * kSubpixelScale, p.e.a[1] * kSubpixelScale,
                           p.e.a[2] * kSubpixelScale};
  const int32_t X0 = x0 * kSubpixelScale;
  for (int y = y0; y <= y1; ++y) {
    const int32_t Y = y * kSubpixelScale;
    int64_t e0 = edge_at(p.e, 0, X0, Y), e1 = edge_at(p.e, 1, X0, Y), e2 = edge_at(p.e, 2, X0, Y);
    float zrow[S];
    for (int s = 0; s < S; ++s) zrow[s] = row_depth(p.z0, p.dzdy, Y + g.oy[s], p.vy);
    const size_t base = (size_t(y) * t.width + size_t(x0)) * S;
    uint32_t* ids = t.ids + base;
    float* depth = t.depth + base;
    for (int x = x0; x <= x1; ++x) {
      const int32_t X = x * kSubpixelScale;
      for (int s = 0; s < S; ++s) {
        const int64_t inside = (e0 + p.sample_offset[0][s]) | (e1 + p.sample_offset[1][s]) |
                               (e2 + p.sample_offset[2][s]);
        if (inside < 0) continue;
        const float z = clamp01(zrow[s] + p.dzdx * float(X + g.ox[s] - p.vx));
        if (z < depth[s]) {
          depth[s] = z;
          ids[s] = p.id;
        }
      }
      e0 += step[0], e1 += step[1], e2 += step[2];
      ids += S, depth += S;
    }
  }
}

// Depth test and write over pixels [x0, x1] × [y0, y1], all of whose samples are covered.
// Branch-free so that the compiler vectorizes the row.
template <int S>
void fill(const Prepared<S>& p, const SampleGrid& g, const Target& t, int x0, int y0, int x1,
          int y1) {
  const int n = x1 - x0 + 1;
  for (int y = y0; y <= y1; ++y) {
    const int32_t Y = y * kSubpixelScale;
    float zrow[S];
    for (int s = 0; s < S; ++s) zrow[s] = row_depth(p.z0, p.dzdy, Y + g.oy[s], p.vy);
    const size_t base = (size_t(y) * t.width + size_t(x0)) * S;
    uint32_t* ids = t.ids + base;
    float* depth = t.depth + base;
    for (int i = 0; i < n; ++i) {
      const int32_t X = (x0 + i) * kSubpixelScale - p.vx;
      for (int s = 0; s < S; ++s) {
        const float z = clamp01(zrow[s] + p.dzdx * float(X + g.ox[s]));
        const bool pass = z < depth[i * S + s];
        depth[i * S + s] = pass ? z : depth[i * S + s];
        ids[i * S + s] = pass ? p.id : ids[i * S + s];
      }
    }
  }
}

// The small-triangle path: scan() in 32 bits, branch-free so that mispredictions do not
// dominate boxes of a few pixels. Gives the same coverage and depth as scan() and fill().
template <int S>
void scan_small(const TriSetup& tri, const SampleGrid& g, const Target& t, int x0, int y0, int x1,
                int y1) {
  int32_t a[3], e_row[3], b_step[3], so[3][S];
  const int32_t X0 = x0 * kSubpixelScale, Y0 = y0 * kSubpixelScale;
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const int32_t dx = tri.x[j] - tri.x[i], dy = tri.y[j] - tri.y[i];
    a[i] = -dy * kSubpixelScale;
    b_step[i] = dx * kSubpixelScale;
    e_row[i] = -dy * (X0 - tri.x[i]) + dx * (Y0 - tri.y[i]) - (owns_edge_ties(dx, dy) ? 0 : 1);
    for (int s = 0; s < S; ++s) so[i][s] = -dy * g.ox[s] + dx * g.oy[s];
  }
  const uint32_t id = tri.id;
  for (int y = y0; y <= y1; ++y) {
    const int32_t Y = y * kSubpixelScale;
    float zrow[S];
    for (int s = 0; s < S; ++s) zrow[s] = row_depth(tri.z0, tri.dzdy, Y + g.oy[s], tri.y[0]);
    const size_t base = (size_t(y) * t.width + size_t(x0)) * S;
    uint32_t* ids = t.ids + base;
    float* depth = t.depth + base;
    int32_t e0 = e_row[0], e1 = e_row[1], e2 = e_row[2];
    for (int x = x0; x <= x1; ++x) {
      const int32_t X = x * kSubpixelScale - tri.x[0];
      for (int s = 0; s < S; ++s) {
        const bool inside = ((e0 + so[0][s]) | (e1 + so[1][s]) | (e2 + so[2][s])) >= 0;
        const float z = clamp01(zrow[s] + tri.dzdx * float(X + g.ox[s]));
        const bool pass = inside & (z < depth[s]);
        depth[s] = pass ? z : depth[s];
        ids[s] = pass ? id : ids[s];
      }
      e0 += a[0], e1 += a[1], e2 += a[2];
      ids += S, depth += S;
    }
    e_row[0] += b_step[0], e_row[1] += b_step[1], e_row[2] += b_step[2];
  }
}

#if defined(__SSE2__)
// scan_small() for one sample per pixel, four pixels of a row per SSE2 vector (SSE2 is part of
// x86-64, so this needs no -march). A row's pixels are covered by 4-wide windows that start
// no later than the tile's last four columns: pixels of a window outside the triangle's box
// fail the exact edge test, and a pixel seen twice by overlapping windows is rewritten with
// the same value. Needs a tile at least 4 pixels wide.
void scan_small_sse(const TriSetup& tri, const SampleGrid& g, const Target& t, int x0, int y0,
                    int x1, int y1) {
  const int last = t.x1 - 3;  // last window start inside the tile
  const int xs = std::min(x0, last);
  const int32_t X0 = xs * kSubpixelScale + g.ox[0], Y0 = y0 * kSubpixelScale + g.oy[0];
  __m128i e[3], row_step[3];
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const int32_t dx = tri.x[j] - tri.x[i], dy = tri.y[j] - tri.y[i];
    const int32_t e0 =
        -dy * (X0 - tri.x[i]) + dx * (Y0 - tri.y[i]) - (owns_edge_ties(dx, dy) ? 0 : 1);
    const int32_t step = -dy * kSubpixelScale;
    e[i] = _mm_setr_epi32(e0, e0 + step, e0 + 2 * step, e0 + 3 * step);
    row_step[i] = _mm_set1_epi32(dx * kSubpixelScale);
  }
  // Window offsets for a window starting at xs + k·4 are e + k·4·step; recomputed per window.
  const __m128i zero = _mm_setzero_si128();
  const __m128 zero_f = _mm_setzero_ps(), one_f = _mm_set1_ps(1.0f);
  const __m128i id = _mm_set1_epi32(int32_t(tri.id));
  for (int y = y0; y <= y1; ++y) {
    const float zrow = row_depth(tri.z0, tri.dzdy, y * kSubpixelScale + g.oy[0], tri.y[0]);
    for (int wx = xs;; wx = std::min(wx + 4, last)) {
      // Edge values of this window: the row's values moved by (wx - xs) pixels.
      __m128i in = zero;
      for (int i = 0; i < 3; ++i) {
        const int32_t shift = (tri.y[i] - tri.y[i == 2 ? 0 : i + 1]) * kSubpixelScale * (wx - xs);
        in = _mm_or_si128(in, _mm_add_epi32(e[i], _mm_set1_epi32(shift)));
      }
      const __m128i inside = _mm_cmpgt_epi32(in, _mm_set1_epi32(-1));
      const int32_t X = wx * kSubpixelScale + g.ox[0] - tri.x[0];
      const __m128 dxv = _mm_cvtepi32_ps(
          _mm_setr_epi32(X, X + kSubpixelScale, X + 2 * kSubpixelScale, X + 3 * kSubpixelScale));
      __m128 z = _mm_add_ps(_mm_set1_ps(zrow), _mm_mul_ps(_mm_set1_ps(tri.dzdx), dxv));
      z = _mm_min_ps(_mm_max_ps(z, zero_f), one_f);
      const size_t base = size_t(y) * t.width + size_t(wx);
      float* dp = t.depth + base;
      uint32_t* ip = t.ids + base;
      const __m128 d = _mm_loadu_ps(dp);
      const __m128i pass = _mm_and_si128(inside, _mm_castps_si128(_mm_cmplt_ps(z, d)));
      const __m128 pass_f = _mm_castsi128_ps(pass);
      _mm_storeu_ps(dp, _mm_or_ps(_mm_and_ps(pass_f, z), _mm_andnot_ps(pass_f, d)));
      const __m128i old = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ip));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(ip),
                       _mm_or_si128(_mm_and_si128(pass, id), _mm_andnot_si128(pass, old)));
      if (wx + 4 > x1 || wx == last) break;
    }
    for (int i = 0; i < 3; ++i) e[i] = _mm_add_epi32(e[i], row_step[i]);
  }
}
#endif

template <int S>
void raster_triangle(const TriSetup& tri, const SampleGrid& g, const Target& t) {
  const int x0 = std::max<int>(tri.px0, t.x0), x1 = std::min<int>(tri.px1, t.x1);
  const int y0 = std::max<int>(tri.py0, t.y0), y1 = std::min<int>(tri.py1, t.y1);
  if (x0 > x1 || y0 > y1) return;
  const int32_t ex =
      std::max({tri.x[0], tri.x[1], tri.x[2]}) - std::min({tri.x[0], tri.x[1], tri.x[2]});
  const int32_t ey =
      std::max({tri.y[0], tri.y[1], tri.y[2]}) - std::min({tri.y[0], tri.y[1], tri.y[2]});
  if (ex <= kSmallExtent && ey <= kSmallExtent) {
#if defined(__SSE2__)
    if constexpr (S == 1) {
      if (t.x1 - t.x0 >= 3) {
        scan_small_sse(tri, g, t, x0, y0, x1, y1);
        return;
      }
    }
#endif
    scan_small<S>(tri, g, t, x0, y0, x1, y1);
    return;
  }
  Prepared<S> p;
  prepare(tri, g, p);
  const BlockBounds coarse = block_bounds(p.e, g, kCoarseBlock);
  const BlockBounds fine = block_bounds(p.e, g, kFineBlock);
  for (int by = y0 & ~(kCoarseBlock - 1); by <= y1; by += kCoarseBlock) {
    const int cy0 = std::max(by, y0), cy1 = std::min(by + kCoarseBlock - 1, y1);
    for (int bx = x0 & ~(kCoarseBlock - 1); bx <= x1; bx += kCoarseBlock) {
      const int cx0 = std::max(bx, x0), cx1 = std::min(bx + kCoarseBlock - 1, x1);
      const BlockCover c = classify_block(p.e, coarse, bx, by);
      if (c == BlockCover::none) continue;
      if (c == BlockCover::full) {
        fill(p, g, t, cx0, cy0, cx1, cy1);
        continue;
      }
      for (int sy = cy0 & ~(kFineBlock - 1); sy <= cy1; sy += kFineBlock) {
        const int fy0 = std::max(sy, cy0), fy1 = std::min(sy + kFineBlock - 1, cy1);
        for (int sx = cx0 & ~(kFineBlock - 1); sx <= cx1; sx += kFineBlock) {
          const int fx0 = std::max(sx, cx0), fx1 = std::min(sx + kFineBlock - 1, cx1);
          const BlockCover f = classify_block(p.e, fine, sx, sy);
          if (f == BlockCover::full) {
            fill(p, g, t, fx0, fy0, fx1, fy1);
          } else if (f == BlockCover::partial) {
            scan(p, g, t, fx0, fy0, fx1, fy1);
          }
        }
      }
    }
  }
}

template <int S>
void raster_bin(const FrameSetup& s, size_t tile, const Target& t) {
  const TriSetup* const* bin = s.bins.data() + s.tile_start[tile];
  const size_t n = s.tile_start[tile + 1] - s.tile_start[tile];
  for (size_t i = 0; i < n; ++i) raster_triangle<S>(*bin[i], s.grid, t);
}

}  // namespace

void rasterize_tile(const FrameSetup& s, int tx, int ty, VisibilityBuffer& out) {
  const size_t expected = size_t(s.width) * size_t(s.height) * size_t(s.samples);
  if (out.width != s.width || out.height != s.height || out.samples != s.samples ||
      out.ids.size() != expected || out.depth.size() != expected) {
    throw Error("raster: visibility buffer does not match the frame setup");
  }
  if (tx < 0 || ty < 0 || tx >= s.tiles_x || ty >= s.tiles_y) {
    throw Error("raster: tile (" + std::to_string(tx) + ", " + std::to_string(ty) +
                ") outside the frame");
  }
  Target t{out.ids.data(),
           out.depth.data(),
           size_t(s.width),
           tx * kTileSize,
           ty * kTileSize,
           std::min(tx * kTileSize + kTileSize, s.width) - 1,
           std::min(ty * kTileSize + kTileSize, s.height) - 1};
  const size_t row = size_t(t.x1 - t.x0 + 1) * size_t(s.samples);
  for (int y = t.y0; y <= t.y1; ++y) {
    const size_t base = out.index(t.x0, y, 0);
    std::fill_n(t.ids + base, row, kEmptySample);
    std::fill_n(t.depth + base, row, 1.0f);
  }
  const size_t tile = size_t(ty) * size_t(s.tiles_x) + size_t(tx);
  switch (s.samples) {
    case 1:
      raster_bin<1>(s, tile, t);
      break;
    case 4:
      raster_bin<4>(s, tile, t);
      break;
    default:
      raster_bin<16>(s, tile, t);
      break;
  }
}

}  // namespace glint::raster
