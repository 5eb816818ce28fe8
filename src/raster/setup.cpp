// setup(): vertex projection, clipping, triangle setup and binning (llvmpipe's lp_setup and
// lp_scene). The tile rasterizer is in rasterize_tile.cpp.
#include "glint/raster/raster.h"

#include <algorithm>
#include <cmath>
#include <string>

#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

#include "core/fma.h"
#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "raster/clip.h"
#include "raster/frame_setup.h"

namespace glint::raster {

void FrameSetupDeleter::operator()(FrameSetup* p) const {
  delete p;
}

int tile_count_x(const FrameSetup& s) {
  return s.tiles_x;
}
int tile_count_y(const FrameSetup& s) {
  return s.tiles_y;
}
size_t setup_memory_bytes(const FrameSetup& s) {
  size_t spill = 0;
  for (const auto& v : s.spill) spill += v.capacity() * sizeof(TriSetup);
  return s.vertices.size() * sizeof(WinVertex) + s.records.size() * sizeof(TriSetup) + spill +
         s.bins.size() * sizeof(const TriSetup*) + s.tile_start.size() * sizeof(uint32_t);
}

size_t setup_triangle_count(const FrameSetup& s) {
  return s.triangle_count;
}

namespace {

// Input triangles per chunk: the unit of parallel setup. Fixed by the input alone (never by
// the thread count), so the bins come out identical however the chunks are scheduled.
constexpr size_t kMinChunkTriangles = 4096;
constexpr size_t kMaxChunks = 256;
// Bound on chunks × tiles for the per-chunk tile counters (4 bytes each: 64 MiB at most).
constexpr size_t kMaxChunkTileCounters = size_t(1) << 24;

// Frustum half-spaces for trivial rejection, as outcode bits above the clip planes'.
constexpr uint32_t kOutLeft = 1u << 8, kOutRight = 1u << 9, kOutBottom = 1u << 10,
                   kOutTop = 1u << 11, kOutNear = 1u << 12, kOutFar = 1u << 13;
constexpr uint32_t kOutFrustum = 0x3fu << 8;

constexpr float kGuardBand = float(kGuardBandNdc);

int32_t round_to_int(float v) {
#if defined(__SSE__) || defined(_M_X64)
  return _mm_cvtss_si32(_mm_set_ss(v));  // round to nearest even, like lrint, but inline
#else
  return int32_t(std::lrint(v));
#endif
}

// Viewport transform and snap. Callers guarantee w > 0 and |x|, |y| <= kGuardBandNdc·w.
// Buffer y is height - window y, subtracted after snapping so that it stays exact.
//
// The float operations are Gallium's draw module's, so that OpenGL on llvmpipe snaps every
// vertex to the same sub-pixel position and both renderers resolve edge ties alike: multiply
// by 1/w, then scale and translate. A vertex from the vertex shader goes through draw_llvm.c's
// generate_viewport, whose scale-and-translate is llvm.fmuladd, fused on any x86-64 CPU with
// FMA (`fused`); a vertex made by clipping goes through draw_pipe_clip.c's C code, unfused.
// Fusing moved a snapped vertex often enough to flip 19 pixels of the 1M-triangle bench_flat.
WinVertex to_window(const vec4& v, float width, float height, int32_t height_fixed, bool fused) {
  const float inv_w = 1.0f / v.w;
  const float half_w = 0.5f * width, half_h = 0.5f * height;
  const float xn = v.x * inv_w, yn = v.y * inv_w;
  const float xw = fused ? std::fma(xn, half_w, half_w) : xn * half_w + half_w;
  const float yw = fused ? std::fma(yn, half_h, half_h) : yn * half_h + half_h;
  WinVertex r;
  r.x = round_to_int(xw * float(kSubpixelScale));
  r.y = height_fixed - round_to_int(yw * float(kSubpixelScale));
  r.z = v.z * inv_w * 0.5f + 0.5f;
  r.outcode = 0;
  return r;
}

uint32_t full_outcode(const vec4& v) {
  uint32_t c = clip_outcode(v, kGuardBand);
  if (v.x < -v.w) c |= kOutLeft;
  if (v.x > v.w) c |= kOutRight;
  if (v.y < -v.w) c |= kOutBottom;
  if (v.y > v.w) c |= kOutTop;
  if (v.z < -v.w) c |= kOutNear;
  if (v.z > v.w) c |= kOutFar;
  return c;
}

struct SetupContext {
  const FrameSetup& frame;
  float width, height;
  int32_t height_fixed;
};

// Outcodes of clip vertices [begin, end), and window positions of those needing no clipping:
// the vertex pass, built for FMA CPUs too (core/fma.h).
GLINT_FMA_CLONES void window_vertices(const vec4* clip, size_t begin, size_t end,
                                      const SetupContext& ctx, WinVertex* out) {
  for (size_t i = begin; i != end; ++i) {
    const vec4& v = clip[i];
    const uint32_t oc = full_outcode(v);
    if (oc & kClipAll) {
      out[i] = WinVertex{0, 0, 0.0f, oc};
    } else {
      out[i] = to_window(v, ctx.width, ctx.height, ctx.height_fixed, true);
      out[i].outcode = oc;
    }
  }
}

// Calls f(tile index) for every tile whose samples the triangle may cover. A triangle spanning
// several tiles in both directions is tested against each tile's corners, so a long diagonal
// sliver is not binned into the empty tiles of its bounding box.
template <class F>
void for_each_tile(const TriSetup& t, const FrameSetup& s, F&& f) {
  const int tx0 = t.px0 / kTileSize, tx1 = t.px1 / kTileSize;
  const int ty0 = t.py0 / kTileSize, ty1 = t.py1 / kTileSize;
  if (tx0 == tx1 || ty0 == ty1) {
    for (int ty = ty0; ty <= ty1; ++ty) {
      for (int tx = tx0; tx <= tx1; ++tx) f(size_t(ty) * size_t(s.tiles_x) + size_t(tx));
    }
    return;
  }
  const Edges e = make_edges(t);
  const BlockBounds bb = block_bounds(e, s.grid, kTileSize);
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      if (classify_block(e, bb, tx * kTileSize, ty * kTileSize) != BlockCover::none) {
        f(size_t(ty) * size_t(s.tiles_x) + size_t(tx));
      }
    }
  }
}

// Appends triangle records to chunk c: into its slice of FrameSetup::records while that lasts,
// then into FrameSetup::spill[c]; counts each record's tiles in the chunk's row of counters.
class ChunkWriter {
 public:
  ChunkWriter(const FrameSetup& frame, TriSetup* slice, size_t capacity,
              std::vector<TriSetup>& spill, uint32_t* tile_counts)
      : m_frame(frame),
        m_slice(slice),
        m_capacity(capacity),
        m_spill(spill),
        m_counts(tile_counts) {}

  void push(const TriSetup& t) {
    for_each_tile(t, m_frame, [&](size_t tile) { ++m_counts[tile]; });
    if (m_size < m_capacity) {
      m_slice[m_size++] = t;
      return;
    }
    if (m_spill.empty()) m_spill.assign(m_slice, m_slice + m_size);
    m_spill.push_back(t);
  }
  std::span<const TriSetup> records() const {
    if (!m_spill.empty()) return m_spill;
    return {m_slice, m_size};
  }

 private:
  const FrameSetup& m_frame;
  TriSetup* m_slice;
  size_t m_capacity;
  size_t m_size = 0;
  std::vector<TriSetup>& m_spill;
  uint32_t* m_counts;
};

// Culls, orients, bounds and plane-fits one snapped triangle; appends it unless it is culled,
// degenerate or covers no sample position of the framebuffer.
void setup_triangle(WinVertex a, WinVertex b, WinVertex c, uint32_t id, Cull cull,
                    const SetupContext& ctx, ChunkWriter& out) {
  const int64_t cross =
      (int64_t(b.x) - a.x) * (int64_t(c.y) - a.y) - (int64_t(c.x) - a.x) * (int64_t(b.y) - a.y);
  if (cross == 0) return;
  // y points down here, so a positive cross product is clockwise on screen, which is clockwise
  // in GL window space too: GL's back face (glFrontFace(GL_CCW)).
  const bool back = cross > 0;
  if ((cull == Cull::back && back) || (cull == Cull::front && !back)) return;
  if (!back) std::swap(b, c);

  const SampleGrid& g = ctx.frame.grid;
  const int32_t xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
  const int32_t ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
  // Pixels whose samples can lie in [xmin, xmax]: ceil((xmin - ox_max) / 256) and
  // floor((xmax - ox_min) / 256), with >> as floor division.
  const int32_t px0 = std::max((xmin - g.ox_max + kSubpixelScale - 1) >> kSubpixelBits, 0);
  const int32_t px1 = std::min((xmax - g.ox_min) >> kSubpixelBits, ctx.frame.width - 1);
  const int32_t py0 = std::max((ymin - g.oy_max + kSubpixelScale - 1) >> kSubpixelBits, 0);
  const int32_t py1 = std::min((ymax - g.oy_min) >> kSubpixelBits, ctx.frame.height - 1);
  if (px0 > px1 || py0 > py1) return;

  // Depth plane through the snapped vertices, relative to vertex 0 (double: the products
  // reach 2^49, beyond float's exact range).
  const double dx1 = double(b.x) - a.x, dy1 = double(b.y) - a.y;
  const double dx2 = double(c.x) - a.x, dy2 = double(c.y) - a.y;
  const double dz1 = double(b.z) - a.z, dz2 = double(c.z) - a.z;
  const double inv = 1.0 / (dx1 * dy2 - dx2 * dy1);

  TriSetup t;
  t.x[0] = a.x, t.x[1] = b.x, t.x[2] = c.x;
  t.y[0] = a.y, t.y[1] = b.y, t.y[2] = c.y;
  t.z0 = a.z;
  t.dzdx = float((dz1 * dy2 - dz2 * dy1) * inv);
  t.dzdy = float((dx1 * dz2 - dx2 * dz1) * inv);
  t.id = id | (back ? kBackFacingBit : 0u);
  t.px0 = uint16_t(px0), t.py0 = uint16_t(py0), t.px1 = uint16_t(px1), t.py1 = uint16_t(py1);
  out.push(t);
}

SampleGrid make_grid(int samples) {
  SampleGrid g;
  const std::span<const vec2> offsets = sample_offsets(samples);
  g.count = int(offsets.size());
  g.ox_min = g.oy_min = kSubpixelScale;
  g.ox_max = g.oy_max = -1;
  for (int i = 0; i < g.count; ++i) {
    // Offsets are multiples of 1/256 (sample_pattern.h), so this is exact.
    g.ox[i] = int32_t(offsets[size_t(i)].x * float(kSubpixelScale));
    g.oy[i] = int32_t(offsets[size_t(i)].y * float(kSubpixelScale));
    g.ox_min = std::min(g.ox_min, g.ox[i]), g.ox_max = std::max(g.ox_max, g.ox[i]);
    g.oy_min = std::min(g.oy_min, g.oy[i]), g.oy_max = std::max(g.oy_max, g.oy[i]);
  }
  return g;
}

}  // namespace

FrameSetupPtr setup(const RasterInput& in, FrameSetupPtr reuse) {
  if (in.width < 1 || in.height < 1 || in.width > kMaxFramebufferDim ||
      in.height > kMaxFramebufferDim) {
    throw Error("raster: framebuffer " + std::to_string(in.width) + "x" +
                std::to_string(in.height) + " outside 1.." + std::to_string(kMaxFramebufferDim));
  }
  if (!is_supported_sample_count(in.samples)) {
    throw Error("raster: unsupported sample count " + std::to_string(in.samples));
  }
  FrameSetupPtr fp = reuse ? std::move(reuse) : FrameSetupPtr(new FrameSetup);
  FrameSetup& s = *fp;
  s.width = in.width;
  s.height = in.height;
  s.samples = in.samples;
  s.tiles_x = (in.width + kTileSize - 1) / kTileSize;
  s.tiles_y = (in.height + kTileSize - 1) / kTileSize;
  s.grid = make_grid(in.samples);
  const size_t tiles = size_t(s.tiles_x) * size_t(s.tiles_y);
  const SetupContext ctx{s, float(in.width), float(in.height), int32_t(in.height) * kSubpixelScale};

  // Vertex pass: outcodes for every vertex, window positions for those needing no clipping.
  HugeBuffer<WinVertex>& verts = s.vertices;
  verts.resize(in.clip.size());
  par::parallel_for(par::blocked_range<size_t>(0, in.clip.size(), 8192),
                    [&](const par::blocked_range<size_t>& r) {
                      window_vertices(in.clip.data(), r.begin(), r.end(), ctx, verts.data());
                    });

  // The drawn triangles as one sequence: draw d covers [draw_start[d], draw_start[d + 1]).
  const size_t available = in.indices.size() / 3;
  std::vector<size_t> draw_start(in.draws.size() + 1, 0);
  for (size_t d = 0; d < in.draws.size(); ++d) {
    const DrawCall& dc = in.draws[d];
    const size_t first = std::min<size_t>(dc.first_triangle, available);
    const size_t count = std::min<size_t>(dc.triangle_count, available - first);
    draw_start[d + 1] = draw_start[d] + count;
  }
  const size_t total = draw_start.back();
  size_t chunk_size = std::max(kMinChunkTriangles, (total + kMaxChunks - 1) / kMaxChunks);
  chunk_size =
      std::max(chunk_size, (total * tiles + kMaxChunkTileCounters - 1) / kMaxChunkTileCounters);
  const size_t chunk_count = (total + chunk_size - 1) / chunk_size;
  s.records.resize(total);
  s.spill.resize(chunk_count);
  for (auto& sp : s.spill) sp.clear();  // a reused setup keeps last frame's vectors
  s.chunks.resize(chunk_count);
  // counts[c * tiles + t]: entries chunk c adds to tile t; later its first slot in `bins`.
  std::vector<uint32_t> counts(chunk_count * tiles, 0);

  par::parallel_for(size_t(0), chunk_count, [&](size_t c) {
    const size_t q0 = c * chunk_size, q1 = std::min(total, q0 + chunk_size);
    ChunkWriter tris(s, s.records.data() + q0, q1 - q0, s.spill[c], counts.data() + c * tiles);
    size_t d =
        size_t(std::upper_bound(draw_start.begin(), draw_start.end(), q0) - draw_start.begin()) - 1;
    for (size_t q = q0; q < q1; ++q) {
      while (q >= draw_start[d + 1]) ++d;
      const DrawCall& dc = in.draws[d];
      const uint32_t id = uint32_t(dc.first_triangle + (q - draw_start[d]));
      const uint32_t i0 = in.indices[3 * size_t(id)], i1 = in.indices[3 * size_t(id) + 1],
                     i2 = in.indices[3 * size_t(id) + 2];
      if (std::max({i0, i1, i2}) >= verts.size()) continue;
      const WinVertex &a = verts[i0], &b = verts[i1], &v2 = verts[i2];
      if (a.outcode & b.outcode & v2.outcode & kOutFrustum) continue;
      const uint32_t clip = (a.outcode | b.outcode | v2.outcode) & kClipAll;
      if (!clip) {
        setup_triangle(a, b, v2, id, dc.cull, ctx, tris);
        continue;
      }
      // Rare path: clip in homogeneous space, then fan the polygon. Every piece keeps the
      // original id (shading recomputes barycentrics from the original clip-space vertices).
      const vec4 tri[3] = {in.clip[i0], in.clip[i1], in.clip[i2]};
      vec4 poly[kMaxClipVertices];
      const int n = clip_triangle(tri, clip, kGuardBand, poly);
      WinVertex w[kMaxClipVertices];
      bool ok = n >= 3;
      for (int i = 0; i < n && ok; ++i) {
        ok = poly[i].w > 0.0f;
        // A polygon vertex that is an input vertex keeps the vertex shader's rounding.
        const bool original = poly[i] == tri[0] || poly[i] == tri[1] || poly[i] == tri[2];
        if (ok) w[i] = to_window(poly[i], ctx.width, ctx.height, ctx.height_fixed, original);
      }
      if (!ok) continue;
      for (int i = 1; i + 1 < n; ++i) setup_triangle(w[0], w[i], w[i + 1], id, dc.cull, ctx, tris);
    }
    s.chunks[c] = tris.records();
  });

  // Bin layout: tile-major, and inside a tile chunk-major, i.e. submission order.
  s.tile_start.assign(tiles + 1, 0);
  uint64_t running = 0;
  for (size_t t = 0; t < tiles; ++t) {
    s.tile_start[t] = uint32_t(running);
    for (size_t c = 0; c < chunk_count; ++c) {
      const uint32_t n = counts[c * tiles + t];
      counts[c * tiles + t] = uint32_t(running);
      running += n;
    }
    // Bin offsets are 32-bit: 4G (triangle, tile) pairs is ~60× the target scene's 1M.
    if (running > UINT32_MAX) throw Error("raster: more than 2^32 binned triangles in a frame");
  }
  s.tile_start[tiles] = uint32_t(running);
  s.bins.resize(running);
  par::parallel_for(size_t(0), chunk_count, [&](size_t c) {
    uint32_t* next = counts.data() + c * tiles;
    for (const TriSetup& t : s.chunks[c]) {
      for_each_tile(t, s, [&](size_t tile) { s.bins[next[tile]++] = &t; });
    }
  });
  s.triangle_count = 0;
  for (const auto& ch : s.chunks) s.triangle_count += ch.size();
  return fp;
}

}  // namespace glint::raster
