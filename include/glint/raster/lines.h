// Edge lines: antialiased segments of a given width, depth-tested against the visibility
// buffer and composited over a scene-linear RGBA image. Answers "how much of each pixel does
// a visible line cover"; does not choose edges (geom/edges.h does), knows no colour space
// (lines are drawn in scene-linear light, before the view transform) and never shades.
//
// Conventions are the rasterizer's (raster.h, src/raster/frame_setup.h): buffer space in
// pixels, x right, y DOWN, row 0 at the top; pixel (px, py) spans [px, px + 1) × [py, py + 1)
// and its centre is (px + 0.5, py + 0.5); depth is GL window depth in [0, 1], 0 near.
//
// A post pass draws an object's classified edges (geom::classify_edges) from the clip-space
// vertices the rasterizer drew: segment ends project_segment(clip[first_vertex + edge.v0],
// clip[first_vertex + edge.v1]), faces first_triangle + edge.face0 / face1 (kEmptySample for
// kNoFace), in edge order, one draw_lines call per style, after the shading pass has filled
// the image and before the colour pipeline.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "glint/core/image.h"
#include "glint/core/line_width.h"  // kMaxLineWidth
#include "glint/core/math.h"
#include "glint/raster/visibility.h"

namespace glint::raster {

// Depth bias, in window depth units, added to the surface's depth before the test
// "line depth <= surface depth + bias". The constant part absorbs float rounding between the
// rasterizer's depth plane (from snapped vertices) and the line's own interpolation: 1e-5 is
// ~170 float ulps at depth 1; at eye distance d it is 1e-5·d²/near scene units (window depth
// changes by near/d² per unit there): 0.0025 at d = 5, near = 0.1; 0.004 at the bench
// scene's d = 19.6, near = 1.
inline constexpr float kLineDepthBias = 1e-5f;
// The slope part: the surface's depth is read at the samples of the pixel that holds the
// line's centre point, which is less than one pixel away in x and in y, so the surface plane
// there differs from its value under the line by less than |dz/dx| + |dz/dy| <= 2·(largest
// per-pixel depth slope). With this factor a line lying on a surface is never eaten by it,
// however grazing the surface (glPolygonOffset's slope factor, derived instead of tuned).
inline constexpr float kLineSlopeBias = 2.0f;

// A segment end in buffer space with window depth.
struct LinePoint {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

struct LineSegment {
  LinePoint a, b;
  // Visibility-buffer triangle ids (without kBackFacingBit) of the faces the segment lies on,
  // kEmptySample where there is none (a boundary edge has one face). A sample showing one of
  // them never hides the segment: the edge is part of that surface.
  uint32_t faces[2] = {kEmptySample, kEmptySample};
};

enum class LineCap {
  round,  // a capsule: half a width past each end; chained edges join without notches
  butt,   // ends exactly at a and b: coverage integrates to length × width
};

struct LineStyle {
  float width = 1.0f;  // in pixels, fractional allowed; clamped to (0, kMaxLineWidth]
  vec3 color{0.0f};    // scene-linear RGB
  LineCap cap = LineCap::round;
};

// Coverage in [0, 1] of the pixel whose centre is (cx, cy) by segment a-b of the given width,
// ignoring depth: the exact area of the pixel inside the line's infinite band (the pixel square
// projected onto the line's normal, a trapezoid, against [-w/2, w/2]) times the pixel's extent
// along the segment ([u - ½, u + ½] against [0, L]); a round cap adds the disc of radius w/2 at
// each end, with the band profile across the direction from the end, combined by max. Since
// exact band areas tile the plane, coverage sums to L·w up to the two ends at any angle (butt).
// A zero-length segment is its round cap (nothing for butt).
float segment_coverage(const LinePoint& a, const LinePoint& b, float width, LineCap cap, float cx,
                       float cy);

// Clips clip-space segment a-b (GL convention, as RasterInput::clip) against the near and far
// planes and w > 0 in homogeneous space, then projects it with the rasterizer's viewport
// transform (without snapping). Returns false when nothing is left. Window depth is affine
// along the projected segment, so draw_lines may interpolate it linearly. Does not clip to
// the image: draw_lines does, in 2-D, so a segment may extend past the image.
bool project_segment(const vec4& a, const vec4& b, int width, int height, LinePoint& out_a,
                     LinePoint& out_b);

// Coverage of every pixel (row-major, width × height of `visibility`) by the visible parts of
// `segments`: per pixel the max over segments of segment_coverage × visibility, where the
// visibility of a segment at a pixel is decided at its centre point P (the closest point of
// the segment to the pixel centre): the fraction of the samples of the pixel holding P that
// show one of the segment's faces, or whose depth satisfies
//   z(P) <= sample depth + kLineDepthBias + kLineSlopeBias · slope,
// slope = the larger over x and y of the smaller of the forward and backward depth
// differences to the neighbouring pixels' same sample (the side without a depth jump; empty
// samples are skipped). Deciding at P, not at each covered pixel, keeps a line's whole width
// visible or hidden together: a silhouette line is not cut in half by the surface it bounds,
// and a line behind an occluder stays hidden across its width. Segments are clipped to the
// image grown by the line's half width; widths beyond kMaxLineWidth are clamped, non-finite
// segments skipped. Tile-parallel in oneTBB's current arena; each tile task reads the
// segments binned to it in segment order and writes only its pixels, so the result does not
// depend on the number of threads. `coverage` is resized and overwritten. Throws glint::Error
// when the visibility buffer's arrays do not match its size.
void line_coverage(std::span<const LineSegment> segments, const LineStyle& style,
                   const VisibilityBuffer& visibility, std::vector<float>& coverage);

// Composites `color` with per-pixel `coverage` over the image's first four channels, which must
// be R, G, B, A (debug layers after them are left alone): rgb = color·c + rgb·(1 - c),
// a = c + a·(1 - c). Throws glint::Error when the sizes or channels do not match.
void composite_coverage(std::span<const float> coverage, const vec3& color, FloatImage& image);

// line_coverage, then composite_coverage with style.color (the same bits; done tile by tile,
// without frame-sized buffers, and throws the same way). Lines of several styles are drawn
// by several calls, later calls over earlier ones (e.g. creases, then silhouettes over them).
void draw_lines(std::span<const LineSegment> segments, const LineStyle& style,
                const VisibilityBuffer& visibility, FloatImage& image);

}  // namespace glint::raster
