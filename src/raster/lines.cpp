// Edge lines (lines.h): a segment's coverage from its distance to the pixel in the segment's
// own frame, its visibility from the visibility buffer at its centre point, binned to tiles in
// segment order and evaluated tile by tile.
#include "glint/raster/lines.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/raster/raster.h"

namespace glint::raster {
namespace {

// A segment prepared once: its frame (unit direction t, unit normal n), length and depth.
struct Prepared {
  float ax, ay, az;  // end a
  float bx, by;      // end b
  float tx, ty;      // unit direction a -> b ((1, 0) for a point)
  float length;
  float dz;  // b.z - a.z
  uint32_t faces[2];
};

Prepared prepare(const LinePoint& a, const LinePoint& b) {
  Prepared p;
  p.ax = a.x, p.ay = a.y, p.az = a.z;
  p.bx = b.x, p.by = b.y;
  const float dx = b.x - a.x, dy = b.y - a.y;
  p.length = std::sqrt(dx * dx + dy * dy);
  if (p.length > 0.0f) {
    p.tx = dx / p.length, p.ty = dy / p.length;
  } else {
    p.tx = 1.0f, p.ty = 0.0f;
  }
  p.dz = b.z - a.z;
  p.faces[0] = p.faces[1] = kEmptySample;
  return p;
}

// Overlap of the pixel's extent [d - ½, d + ½] with [lo, hi], as 1 minus the parts cut off
// above and below, so that a pixel fully inside gets exactly 1 (min - max of the ends rounds).
inline float overlap(float d, float lo, float hi) {
  const float above = std::max(0.0f, d + 0.5f - hi), below = std::max(0.0f, lo - (d - 0.5f));
  return std::max(0.0f, 1.0f - above - below);
}

// Area of the unit pixel on the side s' <= s of a line, s measured from the pixel centre
// along a unit normal with |components| a >= b (a² + b² = 1). The square projects onto the
// normal as a trapezoid (box(a) convolved with box(b)), so this is its integral: quadratic
// on the ramps, linear on the flat top.
inline float pixel_cdf(float s, float a, float b) {
  const float outer = 0.5f * (a + b), inner = 0.5f * (a - b);
  const float t = std::abs(s);
  float below;  // area on the far side of |s|
  if (t >= outer) {
    below = 0.0f;
  } else if (t > inner) {
    const float d = outer - t;
    below = d * d / (2.0f * a * b);  // b > 0 here: inner < outer
  } else {
    below = 0.5f - t / a;
  }
  return s >= 0.0f ? 1.0f - below : below;
}

// Exact area of the unit pixel inside the band |s' - v| <= r around a line at distance v from
// the pixel centre, the line's unit normal (nx, ny).
inline float band_area(float v, float r, float nx, float ny) {
  float a = std::abs(nx), b = std::abs(ny);
  if (a < b) std::swap(a, b);
  return pixel_cdf(v + r, a, b) - pixel_cdf(v - r, a, b);
}

// Coverage and the parameter of the closest point, for the pixel centred at (cx, cy).
inline float coverage_at(const Prepared& p, float r, LineCap cap, float cx, float cy, float& u) {
  const float qx = cx - p.ax, qy = cy - p.ay;
  u = qx * p.tx + qy * p.ty;
  const float v = qy * p.tx - qx * p.ty;
  // Beyond r + ½√2 across, or that far past an end, neither band nor disc reaches the pixel.
  const float reach = r + 0.7072f;
  if (std::abs(v) >= reach || u <= -reach || u >= p.length + reach) return 0.0f;
  float c = band_area(v, r, p.ty, p.tx) * overlap(u, 0.0f, p.length);
  if (cap == LineCap::round) {
    // Each end's disc, approximated by the band of its radius across the direction from the
    // end to the pixel: the same profile as the body's, so a cap continues the line.
    auto disc = [&](float dx, float dy) {
      const float d = std::sqrt(dx * dx + dy * dy);
      if (d >= r + 1.0f) return 0.0f;
      return d > 0.0f ? band_area(d, r, dx / d, dy / d) : band_area(0.0f, r, 1.0f, 0.0f);
    };
    c = std::max({c, disc(qx, qy), disc(cx - p.bx, cy - p.by)});
  }
  return c;
}

float clamp_width(float width) {
  return width > 0.0f ? std::min(width, kMaxLineWidth) : 0.0f;  // NaN -> 0
}

// Liang–Barsky: clips a-b to [x0, x1] × [y0, y1]; false when nothing is left.
bool clip_2d(LinePoint& a, LinePoint& b, float x0, float y0, float x1, float y1) {
  const float dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  float t0 = 0.0f, t1 = 1.0f;
  const float p[4] = {-dx, dx, -dy, dy};
  const float q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0f) {
      if (q[i] < 0.0f) return false;
      continue;
    }
    const float t = q[i] / p[i];
    if (p[i] < 0.0f)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const LinePoint s = a;
  if (t0 > 0.0f) a = {s.x + t0 * dx, s.y + t0 * dy, s.z + t0 * dz};
  if (t1 < 1.0f) b = {s.x + t1 * dx, s.y + t1 * dy, s.z + t1 * dz};
  return true;
}

bool finite(const LinePoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Clips p-q to the side of a plane where the signed distance (dp at p, dq at q) is >= 0,
// computing the intersection from the inside end; false when nothing is left (or NaN).
bool clip_to_plane(vec4& p, vec4& q, float dp, float dq) {
  if (!(dp >= 0.0f) && !(dq >= 0.0f)) return false;
  if (dp < 0.0f) {
    p = q + (p - q) * (dq / (dq - dp));
  } else if (dq < 0.0f) {
    q = p + (q - p) * (dp / (dp - dq));
  }
  return true;
}

// The depth slope of sample s at pixel (x, y): per axis the smaller of the two differences to
// the neighbours that show a surface (so a depth jump on one side does not count), then the
// larger of the two axes.
float depth_slope(const VisibilityBuffer& vis, int x, int y, int s, float z) {
  auto axis = [&](int x0, int y0, int x1, int y1) {
    float best = INFINITY;
    if (x0 >= 0 && y0 >= 0) {
      const size_t i = vis.index(x0, y0, s);
      if (vis.ids[i] != kEmptySample) best = std::abs(vis.depth[i] - z);
    }
    if (x1 < vis.width && y1 < vis.height) {
      const size_t i = vis.index(x1, y1, s);
      if (vis.ids[i] != kEmptySample) best = std::min(best, std::abs(vis.depth[i] - z));
    }
    return best == INFINITY ? 0.0f : best;
  };
  return std::max(axis(x - 1, y, x + 1, y), axis(x, y - 1, x, y + 1));
}

// Fraction of the samples of the pixel holding (px, py) behind which depth z is visible.
float visible_fraction(const VisibilityBuffer& vis, const Prepared& seg, float px, float py,
                       float z) {
  const int x = std::clamp(int(std::floor(px)), 0, vis.width - 1);
  const int y = std::clamp(int(std::floor(py)), 0, vis.height - 1);
  int pass = 0;
  for (int s = 0; s < vis.samples; ++s) {
    const size_t i = vis.index(x, y, s);
    const uint32_t id = vis.ids[i];
    if (id == kEmptySample) {
      ++pass;  // depth 1 behind everything drawable
      continue;
    }
    const uint32_t tri = id & kTriangleIdMask;
    if (tri == seg.faces[0] || tri == seg.faces[1]) {
      ++pass;
      continue;
    }
    const float zs = vis.depth[i];
    // The slope is read only where the constant bias alone fails (the same answer: rounding
    // is monotonic, so z <= zs + c implies z <= zs + (c + 2·slope)).
    pass += z <= zs + kLineDepthBias ||
            z <= zs + (kLineDepthBias + kLineSlopeBias * depth_slope(vis, x, y, s, zs));
  }
  return float(pass) / float(vis.samples);
}

}  // namespace

float segment_coverage(const LinePoint& a, const LinePoint& b, float width, LineCap cap, float cx,
                       float cy) {
  const Prepared p = prepare(a, b);
  float u;
  return coverage_at(p, 0.5f * clamp_width(width), cap, cx, cy, u);
}

bool project_segment(const vec4& a, const vec4& b, int width, int height, LinePoint& out_a,
                     LinePoint& out_b) {
  vec4 p = a, q = b;
  if (!clip_to_plane(p, q, p.z + p.w, q.z + q.w)) return false;  // near: z >= -w
  if (!clip_to_plane(p, q, p.w - p.z, q.w - q.z)) return false;  // far: z <= w
  if (!(p.w > 0.0f) || !(q.w > 0.0f)) return false;
  // The rasterizer's viewport transform (setup.cpp to_window), unsnapped.
  const float hw = 0.5f * float(width), hh = 0.5f * float(height);
  auto to_window = [&](const vec4& v) {
    const float inv_w = 1.0f / v.w;
    const float xw = v.x * inv_w * hw + hw;
    const float yw = v.y * inv_w * hh + hh;
    return LinePoint{xw, float(height) - yw, v.z * inv_w * 0.5f + 0.5f};
  };
  out_a = to_window(p);
  out_b = to_window(q);
  return finite(out_a) && finite(out_b);
}

namespace {

// Segments clipped, prepared and binned to tiles: tile t draws segments
// bins[start[t] .. start[t + 1]) in segment order.
struct Binned {
  struct Box {
    int x0, y0, x1, y1;  // inclusive pixels
  };
  int width = 0, height = 0, tiles_x = 0, tiles_y = 0;
  float r = 0.0f;     // half width
  float grow = 0.0f;  // how far from a segment a pixel centre can see it
  LineCap cap = LineCap::round;
  std::vector<Prepared> segments;
  std::vector<Box> boxes;
  std::vector<uint32_t> start, bins;

  size_t tiles() const { return size_t(tiles_x) * size_t(tiles_y); }
};

Binned bin_segments(std::span<const LineSegment> segments, const LineStyle& style, int W, int H) {
  Binned b;
  b.width = W, b.height = H;
  b.tiles_x = (W + kTileSize - 1) / kTileSize, b.tiles_y = (H + kTileSize - 1) / kTileSize;
  b.r = 0.5f * clamp_width(style.width);
  b.cap = style.cap;
  b.start.assign(b.tiles() + 1, 0);
  if (b.r <= 0.0f) return b;
  // Pixels whose centre is more than r + ½√2 from a segment see none of it: grow by r + 1.
  b.grow = b.r + 1.0f;
  const float g = b.grow;
  b.segments.reserve(segments.size());
  for (const LineSegment& s : segments) {
    LinePoint pa = s.a, pb = s.b;
    if (!finite(pa) || !finite(pb)) continue;
    if (!clip_2d(pa, pb, -g, -g, float(W) + g, float(H) + g)) continue;
    Prepared p = prepare(pa, pb);
    if (style.cap == LineCap::butt && p.length == 0.0f) continue;
    p.faces[0] = s.faces[0], p.faces[1] = s.faces[1];
    Binned::Box bx;
    bx.x0 = std::max(0, int(std::floor(std::min(p.ax, p.bx) - g)));
    bx.x1 = std::min(W - 1, int(std::floor(std::max(p.ax, p.bx) + g)));
    bx.y0 = std::max(0, int(std::floor(std::min(p.ay, p.by) - g)));
    bx.y1 = std::min(H - 1, int(std::floor(std::max(p.ay, p.by) + g)));
    if (bx.x0 > bx.x1 || bx.y0 > bx.y1) continue;
    b.segments.push_back(p);
    b.boxes.push_back(bx);
  }
  auto for_each_tile = [&](const Binned::Box& bx, auto&& f) {
    for (int ty = bx.y0 / kTileSize; ty <= bx.y1 / kTileSize; ++ty)
      for (int tx = bx.x0 / kTileSize; tx <= bx.x1 / kTileSize; ++tx)
        f(size_t(ty) * size_t(b.tiles_x) + size_t(tx));
  };
  for (const Binned::Box& bx : b.boxes) for_each_tile(bx, [&](size_t t) { ++b.start[t + 1]; });
  for (size_t t = 0; t < b.tiles(); ++t) b.start[t + 1] += b.start[t];
  b.bins.resize(b.start[b.tiles()]);
  std::vector<uint32_t> next(b.start.begin(), b.start.end() - 1);
  for (size_t i = 0; i < b.boxes.size(); ++i)
    for_each_tile(b.boxes[i], [&](size_t t) { b.bins[next[t]++] = uint32_t(i); });
  return b;
}

// Max-combines the coverage of tile `tile`'s segments into out[(y - oy) * stride + (x - ox)].
void cover_tile(const Binned& b, size_t tile, const VisibilityBuffer& vis, float* out,
                size_t stride, int ox, int oy) {
  const int tx = int(tile % size_t(b.tiles_x)), ty = int(tile / size_t(b.tiles_x));
  const int X0 = tx * kTileSize, Y0 = ty * kTileSize;
  const int X1 = std::min(b.width, X0 + kTileSize) - 1, Y1 = std::min(b.height, Y0 + kTileSize) - 1;
  for (uint32_t k = b.start[tile]; k < b.start[tile + 1]; ++k) {
    const Prepared& p = b.segments[b.bins[k]];
    const Binned::Box& bx = b.boxes[b.bins[k]];
    const int x0 = std::max(X0, bx.x0), x1 = std::min(X1, bx.x1);
    const int y0 = std::max(Y0, bx.y0), y1 = std::min(Y1, bx.y1);
    for (int y = y0; y <= y1; ++y) {
      const float cy = float(y) + 0.5f;
      // Row span of the band |(q - a)·n| <= grow, where the segment is not near horizontal.
      int rx0 = x0, rx1 = x1;
      if (std::abs(p.ty) > 1e-3f) {
        const float xc = p.ax + (cy - p.ay) * p.tx / p.ty;
        const float half = b.grow / std::abs(p.ty);
        rx0 = std::max(x0, int(std::floor(xc - half - 0.5f)));
        rx1 = std::min(x1, int(std::ceil(xc + half - 0.5f)));
      }
      float* row = out + size_t(y - oy) * stride;  // pixel x at row[x - ox]
      for (int x = rx0; x <= rx1; ++x) {
        const float cx = float(x) + 0.5f;
        float u;
        const float g = coverage_at(p, b.r, b.cap, cx, cy, u);
        float& dst = row[x - ox];
        if (g <= dst) continue;  // cannot raise the max
        const float t = std::clamp(u, 0.0f, p.length);
        const float f = p.length > 0.0f ? t / p.length : 0.0f;
        const float c =
            g * visible_fraction(vis, p, p.ax + t * p.tx, p.ay + t * p.ty, p.az + f * p.dz);
        dst = std::max(dst, c);
      }
    }
  }
}

// The one compositing formula of composite_coverage and draw_lines.
inline void blend(float* px, const vec3& color, float c) {
  for (int k = 0; k < 3; ++k) px[k] = color[k] * c + px[k] * (1.0f - c);
  px[3] = c + px[3] * (1.0f - c);
}

void check_visibility(const VisibilityBuffer& vis) {
  const size_t n = size_t(std::max(vis.width, 0)) * size_t(std::max(vis.height, 0)) *
                   size_t(std::max(vis.samples, 0));
  if (vis.samples < 1 || vis.ids.size() != n || vis.depth.size() != n)
    throw Error("raster: visibility buffer arrays do not match its size");
}

void check_rgba(const FloatImage& image, size_t expected_pixels, const char* what) {
  const size_t n = size_t(image.width) * size_t(image.height);
  const int ch = image.channels();
  if (expected_pixels != n || ch < 4 || image.channel_names[0] != "R" ||
      image.channel_names[1] != "G" || image.channel_names[2] != "B" ||
      image.channel_names[3] != "A" || image.pixels.size() != n * size_t(ch)) {
    throw Error(std::string("raster: ") + what + " of " + std::to_string(expected_pixels) +
                " pixels does not match an RGBA image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height));
  }
}

}  // namespace

void line_coverage(std::span<const LineSegment> segments, const LineStyle& style,
                   const VisibilityBuffer& vis, std::vector<float>& coverage) {
  check_visibility(vis);
  const int W = std::max(vis.width, 0), H = std::max(vis.height, 0);
  coverage.assign(size_t(W) * size_t(H), 0.0f);
  if (W == 0 || H == 0) return;
  const Binned b = bin_segments(segments, style, W, H);
  par::parallel_for(size_t(0), b.tiles(), [&](size_t tile) {
    if (b.start[tile] != b.start[tile + 1])
      cover_tile(b, tile, vis, coverage.data(), size_t(W), 0, 0);
  });
}

void composite_coverage(std::span<const float> coverage, const vec3& color, FloatImage& image) {
  check_rgba(image, coverage.size(), "line coverage");
  const size_t ch = size_t(image.channels());
  par::parallel_for(par::blocked_range<size_t>(0, coverage.size(), 4096),
                    [&](const par::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        if (coverage[i] > 0.0f)  // leaves the pixel's bits alone
                          blend(image.pixels.data() + i * ch, color, coverage[i]);
                    });
}

void draw_lines(std::span<const LineSegment> segments, const LineStyle& style,
                const VisibilityBuffer& vis, FloatImage& image) {
  check_visibility(vis);
  const int W = std::max(vis.width, 0), H = std::max(vis.height, 0);
  check_rgba(image, size_t(W) * size_t(H), "visibility");
  if (W == 0 || H == 0) return;
  // Tile by tile, coverage in a tile-sized buffer and compositing straight after: no
  // frame-sized pass for the (few) tiles that lines touch.
  const Binned b = bin_segments(segments, style, W, H);
  par::parallel_for(size_t(0), b.tiles(), [&](size_t tile) {
    if (b.start[tile] == b.start[tile + 1]) return;
    float local[kTileSize * kTileSize] = {};
    const int X0 = int(tile % size_t(b.tiles_x)) * kTileSize;
    const int Y0 = int(tile / size_t(b.tiles_x)) * kTileSize;
    cover_tile(b, tile, vis, local, kTileSize, X0, Y0);
    for (int y = Y0; y < std::min(H, Y0 + kTileSize); ++y)
      for (int x = X0; x < std::min(W, X0 + kTileSize); ++x) {
        const float c = local[(y - Y0) * kTileSize + (x - X0)];
        if (c > 0.0f) blend(image.pixel(x, y), style.color, c);
      }
  });
}

}  // namespace glint::raster
