// Edge lines (lines.h): a segment's coverage from its distance to the pixel in the segment's
// own frame, its visibility from the visibility buffer at its centre point, binned to tiles in
// segment order and evaluated tile by tile.
#include "glint/raster/lines.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "glint/core/error.h"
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

// Overlap of the pixel's extent [d - ½, d + ½] with [lo, hi].
inline float overlap(float d, float lo, float hi) {
  return std::max(0.0f, std::min(hi, d + 0.5f) - std::max(lo, d - 0.5f));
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
    const float bias = kLineDepthBias + kLineSlopeBias * depth_slope(vis, x, y, s, zs);
    pass += z <= zs + bias;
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

void line_coverage(std::span<const LineSegment> segments, const LineStyle& style,
                   const VisibilityBuffer& vis, std::vector<float>& coverage) {
  const int W = vis.width, H = vis.height;
  coverage.assign(size_t(std::max(W, 0)) * size_t(std::max(H, 0)), 0.0f);
  const float r = 0.5f * clamp_width(style.width);
  if (W <= 0 || H <= 0 || r <= 0.0f) return;
  // Pixels whose centre is more than r + ½√2 from a segment see none of it: grow by r + 1.
  const float grow = r + 1.0f;

  std::vector<Prepared> prepared;
  prepared.reserve(segments.size());
  for (const LineSegment& s : segments) {
    LinePoint a = s.a, b = s.b;
    if (!finite(a) || !finite(b)) continue;
    if (!clip_2d(a, b, -grow, -grow, float(W) + grow, float(H) + grow)) continue;
    Prepared p = prepare(a, b);
    if (style.cap == LineCap::butt && p.length == 0.0f) continue;
    p.faces[0] = s.faces[0], p.faces[1] = s.faces[1];
    prepared.push_back(p);
  }

  // Bins: tile-major, in segment order inside a tile.
  const int tiles_x = (W + kTileSize - 1) / kTileSize, tiles_y = (H + kTileSize - 1) / kTileSize;
  const size_t tiles = size_t(tiles_x) * size_t(tiles_y);
  struct Box {
    int x0, y0, x1, y1;  // inclusive pixels
  };
  std::vector<Box> boxes(prepared.size());
  std::vector<uint32_t> start(tiles + 1, 0);
  for (size_t i = 0; i < prepared.size(); ++i) {
    const Prepared& p = prepared[i];
    Box& bx = boxes[i];
    bx.x0 = std::max(0, int(std::floor(std::min(p.ax, p.bx) - grow)));
    bx.x1 = std::min(W - 1, int(std::floor(std::max(p.ax, p.bx) + grow)));
    bx.y0 = std::max(0, int(std::floor(std::min(p.ay, p.by) - grow)));
    bx.y1 = std::min(H - 1, int(std::floor(std::max(p.ay, p.by) + grow)));
    if (bx.x0 > bx.x1 || bx.y0 > bx.y1) continue;
    for (int ty = bx.y0 / kTileSize; ty <= bx.y1 / kTileSize; ++ty)
      for (int tx = bx.x0 / kTileSize; tx <= bx.x1 / kTileSize; ++tx)
        ++start[size_t(ty) * size_t(tiles_x) + size_t(tx) + 1];
  }
  for (size_t t = 0; t < tiles; ++t) start[t + 1] += start[t];
  std::vector<uint32_t> bins(start[tiles]);
  {
    std::vector<uint32_t> next(start.begin(), start.end() - 1);
    for (size_t i = 0; i < prepared.size(); ++i) {
      const Box& bx = boxes[i];
      if (bx.x0 > bx.x1 || bx.y0 > bx.y1) continue;
      for (int ty = bx.y0 / kTileSize; ty <= bx.y1 / kTileSize; ++ty)
        for (int tx = bx.x0 / kTileSize; tx <= bx.x1 / kTileSize; ++tx)
          bins[next[size_t(ty) * size_t(tiles_x) + size_t(tx)]++] = uint32_t(i);
    }
  }

  tbb::parallel_for(size_t(0), tiles, [&](size_t tile) {
    const int tx = int(tile % size_t(tiles_x)), ty = int(tile / size_t(tiles_x));
    const int X0 = tx * kTileSize, Y0 = ty * kTileSize;
    const int X1 = std::min(W, X0 + kTileSize) - 1, Y1 = std::min(H, Y0 + kTileSize) - 1;
    for (uint32_t k = start[tile]; k < start[tile + 1]; ++k) {
      const Prepared& p = prepared[bins[k]];
      const Box& bx = boxes[bins[k]];
      const int x0 = std::max(X0, bx.x0), x1 = std::min(X1, bx.x1);
      const int y0 = std::max(Y0, bx.y0), y1 = std::min(Y1, bx.y1);
      for (int y = y0; y <= y1; ++y) {
        const float cy = float(y) + 0.5f;
        // Row span of the band |(q - a)·n| <= grow, where the segment is not near horizontal.
        int rx0 = x0, rx1 = x1;
        if (std::abs(p.ty) > 1e-3f) {
          const float xc = p.ax + (cy - p.ay) * p.tx / p.ty;
          const float half = grow / std::abs(p.ty);
          rx0 = std::max(x0, int(std::floor(xc - half - 0.5f)));
          rx1 = std::min(x1, int(std::ceil(xc + half - 0.5f)));
        }
        float* row = coverage.data() + size_t(y) * size_t(W);
        for (int x = rx0; x <= rx1; ++x) {
          const float cx = float(x) + 0.5f;
          float u;
          const float g = coverage_at(p, r, style.cap, cx, cy, u);
          if (g <= row[x]) continue;  // cannot raise the max
          const float t = std::clamp(u, 0.0f, p.length);
          const float f = p.length > 0.0f ? t / p.length : 0.0f;
          const float c =
              g * visible_fraction(vis, p, p.ax + t * p.tx, p.ay + t * p.ty, p.az + f * p.dz);
          row[x] = std::max(row[x], c);
        }
      }
    }
  });
}

void composite_coverage(std::span<const float> coverage, const vec3& color, FloatImage& image) {
  const size_t n = size_t(image.width) * size_t(image.height);
  const int ch = image.channels();
  if (coverage.size() != n || ch < 4 || image.channel_names[0] != "R" ||
      image.channel_names[1] != "G" || image.channel_names[2] != "B" ||
      image.channel_names[3] != "A" || image.pixels.size() != n * size_t(ch)) {
    throw Error("raster: line coverage of " + std::to_string(coverage.size()) +
                " pixels does not match an RGBA image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height));
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<size_t>& b) {
                      for (size_t i = b.begin(); i != b.end(); ++i) {
                        const float c = coverage[i];
                        if (c <= 0.0f) continue;  // leaves the pixel's bits alone
                        float* px = image.pixels.data() + i * size_t(ch);
                        for (int k = 0; k < 3; ++k) px[k] = color[k] * c + px[k] * (1.0f - c);
                        px[3] = c + px[3] * (1.0f - c);
                      }
                    });
}

void draw_lines(std::span<const LineSegment> segments, const LineStyle& style,
                const VisibilityBuffer& visibility, FloatImage& image) {
  std::vector<float> coverage;
  line_coverage(segments, style, visibility, coverage);
  composite_coverage(coverage, style.color, image);
}

}  // namespace glint::raster
