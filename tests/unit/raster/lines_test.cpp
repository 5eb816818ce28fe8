// Edge lines: coverage against hand-computed areas, depth tests against hand-built visibility
// buffers, clipping, and thread identity.
#include "glint/raster/lines.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/geom/adjacency.h"
#include "glint/geom/edges.h"
#include "glint/geom/primitives.h"
#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::at_pixel;

const vec3 kRed{1.0f, 0.0f, 0.0f};
const vec4 kBackground{0.05f, 0.05f, 0.05f, 1.0f};
const vec4 kSurface{0.2f, 0.3f, 0.4f, 1.0f};

// A w×h visibility buffer with the axis-aligned square [x0, x1) × [y0, y1) as two triangles;
// `z(x)` gives the window depth at the square's left (x0) and right (x1) edges.
struct Square {
  VisibilityBuffer vis;
  uint32_t ids[2];
};
Square square(int w, int h, int samples, float x0, float y0, float x1, float y1, float z_left,
              float z_right) {
  test::Mesh m;
  const uint32_t a = m.add_vertex(at_pixel(x0, y0, z_left, w, h));
  const uint32_t b = m.add_vertex(at_pixel(x1, y0, z_right, w, h));
  const uint32_t c = m.add_vertex(at_pixel(x1, y1, z_right, w, h));
  const uint32_t d = m.add_vertex(at_pixel(x0, y1, z_left, w, h));
  Square s;
  s.ids[0] = m.add_triangle(a, b, c);
  s.ids[1] = m.add_triangle(a, c, d);
  s.vis = test::render(m.input(w, h, samples));
  return s;
}

// An RGBA image: kSurface where sample 0 of the visibility shows a triangle, else kBackground.
FloatImage shaded(const VisibilityBuffer& v) {
  FloatImage img;
  img.width = v.width;
  img.height = v.height;
  img.channel_names = {"R", "G", "B", "A"};
  img.pixels.resize(size_t(v.width) * size_t(v.height) * 4);
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      const vec4 c = v.ids[v.index(x, y, 0)] == kEmptySample ? kBackground : kSurface;
      std::memcpy(img.pixel(x, y), &c[0], sizeof c);
    }
  return img;
}

vec4 pixel(const FloatImage& img, int x, int y) {
  const float* p = img.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

LineSegment seg(float ax, float ay, float az, float bx, float by, float bz) {
  LineSegment s;
  s.a = {ax, ay, az};
  s.b = {bx, by, bz};
  return s;
}

TEST(Lines, CoverageIsTheAreaOfTheBandInThePixel) {
  // Horizontal, width 1 on the row centre: a full pixel, nothing in the next row.
  const LinePoint a{10.0f, 20.5f, 0.0f}, b{30.0f, 20.5f, 0.0f};
  EXPECT_EQ(segment_coverage(a, b, 1.0f, LineCap::butt, 15.5f, 20.5f), 1.0f);
  EXPECT_EQ(segment_coverage(a, b, 1.0f, LineCap::butt, 15.5f, 21.5f), 0.0f);
  // Width 0.5 at y = 20.125 covers y in [19.875, 20.375]: 0.125 of row 19, 0.375 of row 20.
  const LinePoint c{10.0f, 20.125f, 0.0f}, d{30.0f, 20.125f, 0.0f};
  EXPECT_EQ(segment_coverage(c, d, 0.5f, LineCap::butt, 15.5f, 19.5f), 0.125f);
  EXPECT_EQ(segment_coverage(c, d, 0.5f, LineCap::butt, 15.5f, 20.5f), 0.375f);
  // A butt end at x = 10 cuts the pixel [9.75, 10.75] ... pixel centre 10.25: 0.75 of it.
  EXPECT_EQ(segment_coverage(a, b, 1.0f, LineCap::butt, 10.25f, 20.5f), 0.75f);
}

TEST(Lines, RoundCapIsTheDiscAtTheEnd) {
  // Width 2 (radius 1) ending at the pixel centre (10.5, 10.5), going right.
  const LinePoint a{10.5f, 10.5f, 0.0f}, b{40.5f, 10.5f, 0.0f};
  // The end pixel: butt keeps half of it (u in [-½, ½] against [0, L]); round fills it.
  EXPECT_EQ(segment_coverage(a, b, 2.0f, LineCap::butt, 10.5f, 10.5f), 0.5f);
  EXPECT_EQ(segment_coverage(a, b, 2.0f, LineCap::round, 10.5f, 10.5f), 1.0f);
  // One pixel left of the end: distance 1, [0.5, 1.5] against [-1, 1] = 0.5 (butt: 0).
  EXPECT_EQ(segment_coverage(a, b, 2.0f, LineCap::butt, 9.5f, 10.5f), 0.0f);
  EXPECT_EQ(segment_coverage(a, b, 2.0f, LineCap::round, 9.5f, 10.5f), 0.5f);
  // Diagonally: distance √2, 1 - (√2 - ½) = 1.5 - √2.
  EXPECT_NEAR(segment_coverage(a, b, 2.0f, LineCap::round, 9.5f, 11.5f), 1.5f - std::sqrt(2.0f),
              1e-6f);
  // Two pixels left: distance 2 >= r + ½: nothing.
  EXPECT_EQ(segment_coverage(a, b, 2.0f, LineCap::round, 8.5f, 10.5f), 0.0f);
  // A point is its disc.
  EXPECT_EQ(segment_coverage(a, a, 2.0f, LineCap::round, 10.5f, 10.5f), 1.0f);
  EXPECT_EQ(segment_coverage(a, a, 2.0f, LineCap::butt, 10.5f, 10.5f), 0.0f);
}

double sum(const std::vector<float>& c) {
  return std::accumulate(c.begin(), c.end(), 0.0);
}

TEST(Lines, HorizontalCoverageSumsToLengthTimesWidth) {
  // Over an empty buffer (depth 1 everywhere: nothing hides the line), across a tile seam.
  const VisibilityBuffer empty = make_visibility(128, 64, 1);
  std::vector<float> cov;
  LineStyle style;
  style.cap = LineCap::butt;
  const LineSegment one_px[] = {seg(10.3f, 20.5f, 0.5f, 100.8f, 20.5f, 0.5f)};
  line_coverage(one_px, style, empty, cov);
  EXPECT_NEAR(sum(cov), 90.5 * 1.0, 1e-3);
  // Every column fully inside the segment holds exactly the width.
  for (int x = 11; x <= 99; ++x) EXPECT_EQ(cov[size_t(20) * 128 + size_t(x)], 1.0f) << x;
  style.width = 0.5f;
  const LineSegment half_px[] = {seg(10.3f, 20.125f, 0.5f, 100.8f, 20.125f, 0.5f)};
  line_coverage(half_px, style, empty, cov);
  EXPECT_NEAR(sum(cov), 90.5 * 0.5, 1e-3);
  // Fractional and straddling two rows: 2.75 px wide centred on y = 40.
  style.width = 2.75f;
  const LineSegment wide[] = {seg(3.0f, 40.0f, 0.5f, 120.0f, 40.0f, 0.5f)};
  line_coverage(wide, style, empty, cov);
  EXPECT_NEAR(sum(cov), 117.0 * 2.75, 1e-3);
}

TEST(Lines, SlantedCoverageSumsToLengthTimesWidth) {
  // Band areas are exact at any angle and tile the plane, so only the two butt ends (the
  // pixel's extent along the segment is the approximated part) can miss L·w: measured at most
  // 0.08 px² over these widths and angles (45° included, where a segment-aligned pixel box
  // was off by 12%).
  const VisibilityBuffer empty = make_visibility(256, 256, 1);
  std::vector<float> cov;
  LineStyle style;
  style.cap = LineCap::butt;
  const float length = 150.0f;
  for (float width : {0.5f, 1.0f, 1.5f, 3.0f}) {
    for (float angle : {0.087f, 0.3f, 0.5f, 0.7853982f, 1.2f, 2.5f}) {
      style.width = width;
      const float x0 = std::cos(angle) < 0.0f ? 200.3f : 60.3f, y0 = 50.7f;
      const LineSegment s[] = {
          seg(x0, y0, 0.5f, x0 + length * std::cos(angle), y0 + length * std::sin(angle), 0.5f)};
      line_coverage(s, style, empty, cov);
      EXPECT_NEAR(sum(cov), double(length) * width, 0.1) << width << " " << angle;
    }
  }
}

TEST(Lines, ALineBehindAnOccluderIsHidden) {
  // The square [16, 48)² at depth 0.25; a 3 px line across it at depth 0.75. Inside the square
  // the pixels keep the surface exactly; outside it the line's 3 core rows are the line colour
  // exactly (rows 31 and 33 are 1 px from the centre: [0.5, 1.5] inside [-1.5, 1.5]).
  const Square sq = square(64, 64, 1, 16, 16, 48, 48, 0.25f, 0.25f);
  FloatImage img = shaded(sq.vis);
  LineStyle style;
  style.width = 3.0f;
  style.color = kRed;
  style.cap = LineCap::butt;  // so that rows 30 and 34 are untouched up to the ends
  const LineSegment s[] = {seg(4.0f, 32.5f, 0.75f, 60.0f, 32.5f, 0.75f)};
  draw_lines(s, style, sq.vis, img);
  for (int y = 31; y <= 33; ++y) {
    for (int x = 4; x < 16; ++x) EXPECT_EQ(pixel(img, x, y), vec4(kRed, 1.0f)) << x << "," << y;
    for (int x = 16; x < 48; ++x) EXPECT_EQ(pixel(img, x, y), kSurface) << x << "," << y;
    for (int x = 48; x < 60; ++x) EXPECT_EQ(pixel(img, x, y), vec4(kRed, 1.0f)) << x << "," << y;
  }
  for (int x = 0; x < 64; ++x) {
    EXPECT_EQ(pixel(img, x, 30), x >= 16 && x < 48 ? kSurface : kBackground);
    EXPECT_EQ(pixel(img, x, 34), x >= 16 && x < 48 ? kSurface : kBackground);
  }
  // Lying on the square's own faces would make it visible, whatever its depth says.
  LineSegment own = s[0];
  own.faces[0] = sq.ids[0];
  own.faces[1] = sq.ids[1];
  FloatImage img2 = shaded(sq.vis);
  draw_lines({&own, 1}, style, sq.vis, img2);
  for (int x = 4; x < 60; ++x) EXPECT_EQ(pixel(img2, x, 32), vec4(kRed, 1.0f)) << x;
}

TEST(Lines, ASilhouetteLineIsDrawnAtFullCoverage) {
  // A 2 px line along the square's left edge x = 16, at the square's depth: column 15 sees
  // background, column 16 the square; both are 0.5 px from the centre line, so both are
  // covered in full, and the visibility at the centre point (x = 16, in pixel 16, on the
  // square) passes by the constant bias. The whole width is the line colour exactly.
  const Square sq = square(64, 64, 1, 16, 16, 48, 48, 0.25f, 0.25f);
  FloatImage img = shaded(sq.vis);
  LineStyle style;
  style.width = 2.0f;
  style.color = kRed;
  style.cap = LineCap::butt;
  const LineSegment s[] = {seg(16.0f, 16.0f, 0.25f, 16.0f, 48.0f, 0.25f)};
  draw_lines(s, style, sq.vis, img);
  for (int y = 16; y < 48; ++y) {
    EXPECT_EQ(pixel(img, 14, y), kBackground) << y;
    EXPECT_EQ(pixel(img, 15, y), vec4(kRed, 1.0f)) << y;
    EXPECT_EQ(pixel(img, 16, y), vec4(kRed, 1.0f)) << y;
    EXPECT_EQ(pixel(img, 17, y), kSurface) << y;
  }
  EXPECT_EQ(pixel(img, 15, 15), kBackground);  // butt ends at y = 16
  EXPECT_EQ(pixel(img, 16, 48), kBackground);  // the square is [16, 48)
}

TEST(Lines, ASilhouetteOfAGrazingSurfaceIsNotEaten) {
  // The square now rises toward the eye from its left edge: depth 0.5 at x = 16 down to
  // 0.5 - 0.004·32 = 0.372 at x = 48. The line on the left edge has depth 0.5; the sample
  // under its centre point (pixel 16, centre 16.5) is at 0.498, in front of the line. The
  // slope bias saves it: the depth slope there is 0.004 per pixel (the right neighbour; the
  // left one is empty), bias = 1e-5 + 2·0.004 > 0.002. A line 0.05 behind the surface in the
  // middle is still hidden (0.05 > 0.008).
  const Square sq = square(64, 64, 1, 16, 16, 48, 48, 0.5f, 0.372f);
  FloatImage img = shaded(sq.vis);
  LineStyle style;
  style.width = 2.0f;
  style.color = kRed;
  style.cap = LineCap::butt;
  const LineSegment edge[] = {seg(16.0f, 16.0f, 0.5f, 16.0f, 48.0f, 0.5f)};
  draw_lines(edge, style, sq.vis, img);
  for (int y = 16; y < 48; ++y) {
    EXPECT_EQ(pixel(img, 15, y), vec4(kRed, 1.0f)) << y;
    EXPECT_EQ(pixel(img, 16, y), vec4(kRed, 1.0f)) << y;
  }
  // Depth at x = 32 is 0.5 - 0.004·16 = 0.436; the line is at 0.486.
  const LineSegment behind[] = {seg(32.0f, 20.0f, 0.486f, 32.0f, 44.0f, 0.486f)};
  FloatImage img2 = shaded(sq.vis);
  draw_lines(behind, style, sq.vis, img2);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) EXPECT_EQ(pixel(img2, x, y), pixel(shaded(sq.vis), x, y));
}

TEST(Lines, PartlyHiddenSamplesGiveFractionalVisibility) {
  // 4 samples per pixel; the occluder's edge at x = 32.5 splits pixel 32 in two halves of the
  // rotated-grid samples. A line behind it whose centre passes through pixel 32 is visible in
  // the fraction of samples not covered.
  const Square sq = square(64, 64, 4, 32.5f, 0, 64, 64, 0.25f, 0.25f);
  std::vector<float> cov;
  LineStyle style;
  const LineSegment s[] = {seg(20.0f, 10.5f, 0.75f, 40.0f, 10.5f, 0.75f)};
  line_coverage(s, style, sq.vis, cov);
  int covered = 0;
  for (int k = 0; k < 4; ++k) covered += sq.vis.ids[sq.vis.index(32, 10, k)] != kEmptySample;
  ASSERT_GT(covered, 0);
  ASSERT_LT(covered, 4);
  EXPECT_EQ(cov[size_t(10) * 64 + 32], float(4 - covered) / 4.0f);
  EXPECT_EQ(cov[size_t(10) * 64 + 31], 1.0f);
  EXPECT_EQ(cov[size_t(10) * 64 + 33], 0.0f);
}

TEST(Lines, SegmentsFarOutsideTheImageAreClipped) {
  const VisibilityBuffer empty = make_visibility(64, 64, 1);
  std::vector<float> cov;
  LineStyle style;
  const LineSegment s[] = {seg(-1e6f, 30.5f, 0.5f, 1e6f, 30.5f, 0.5f)};
  line_coverage(s, style, empty, cov);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) EXPECT_EQ(cov[size_t(y) * 64 + size_t(x)], y == 30 ? 1.0f : 0.0f);
  // Non-finite ends and zero widths draw nothing.
  const LineSegment bad[] = {seg(NAN, 1, 0.5f, 10, 10, 0.5f), seg(1, 1, 0.5f, INFINITY, 10, 0.5f)};
  line_coverage(bad, style, empty, cov);
  EXPECT_EQ(sum(cov), 0.0);
  style.width = 0.0f;
  line_coverage(s, style, empty, cov);
  EXPECT_EQ(sum(cov), 0.0);
}

TEST(Lines, ProjectSegmentClipsAtTheNearPlane) {
  // 64×32. (0, 0, 0, 1) is the centre at depth 0.5; (0, 0, -3, 1) is in front of the near plane
  // (z + w = -2): the segment is cut a third of the way, at z = -w, window depth 0.
  LinePoint a, b;
  ASSERT_TRUE(project_segment({0, 0, 0, 1}, {0, 0, -3, 1}, 64, 32, a, b));
  EXPECT_EQ(a.x, 32.0f);
  EXPECT_EQ(a.y, 16.0f);
  EXPECT_EQ(a.z, 0.5f);
  EXPECT_EQ(b.x, 32.0f);
  EXPECT_EQ(b.y, 16.0f);
  EXPECT_NEAR(b.z, 0.0f, 1e-7f);
  // Perspective divide: (1, 0.5, 0.5, 2) -> NDC (0.5, 0.25, 0.25) -> window (48, 20), buffer
  // y = 32 - 20 = 12, depth 0.625.
  ASSERT_TRUE(project_segment({1, 0.5f, 0.5f, 2}, {0, 0, 0, 1}, 64, 32, a, b));
  EXPECT_EQ(a.x, 48.0f);
  EXPECT_EQ(a.y, 12.0f);
  EXPECT_EQ(a.z, 0.625f);
  // Wholly in front of the near plane, wholly beyond far, or behind the eye: nothing.
  EXPECT_FALSE(project_segment({0, 0, -2, 1}, {0, 0, -3, 1}, 64, 32, a, b));
  EXPECT_FALSE(project_segment({0, 0, 2, 1}, {0, 0, 3, 1}, 64, 32, a, b));
  EXPECT_FALSE(project_segment({0, 0, 0.5f, -1}, {0, 0, 0.2f, -2}, 64, 32, a, b));
}

TEST(Lines, CompositeLeavesUncoveredPixelsAndChecksTheImage) {
  const Square sq = square(16, 16, 1, 4, 4, 12, 12, 0.5f, 0.5f);
  FloatImage img = shaded(sq.vis);
  std::vector<float> cov(256, 0.0f);
  cov[5] = 0.25f;
  composite_coverage(cov, kRed, img);
  EXPECT_EQ(pixel(img, 5, 0), vec4(0.25f + 0.05f * 0.75f, 0.05f * 0.75f, 0.05f * 0.75f, 1.0f));
  EXPECT_EQ(pixel(img, 6, 0), kBackground);
  std::vector<float> short_cov(255, 0.0f);
  EXPECT_THROW(composite_coverage(short_cov, kRed, img), Error);
  img.channel_names = {"R", "G", "B", "Z"};
  EXPECT_THROW(composite_coverage(cov, kRed, img), Error);
  EXPECT_THROW(draw_lines({}, LineStyle{}, sq.vis, img), Error);
  VisibilityBuffer torn = sq.vis;
  torn.depth.resize(10);
  EXPECT_THROW(line_coverage({}, LineStyle{}, torn, cov), Error);
}

TEST(Lines, SameBitsAtOneAndFourThreads) {
  // Three overlapping squares at different depths and 400 pseudo-random segments of all
  // directions, lengths and depths over several tiles.
  test::Mesh m;
  const int w = 200, h = 150;
  m.add_triangle(at_pixel(10, 10, 0.3f, w, h), at_pixel(180, 30, 0.6f, w, h),
                 at_pixel(40, 140, 0.45f, w, h));
  m.add_triangle(at_pixel(100, 5, 0.2f, w, h), at_pixel(195, 145, 0.7f, w, h),
                 at_pixel(60, 120, 0.5f, w, h));
  const VisibilityBuffer vis = test::render(m.input(w, h, 4));
  std::vector<LineSegment> segs;
  uint32_t state = 12345;
  auto rnd = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  for (int i = 0; i < 400; ++i) {
    const float x = rnd() * 220 - 10, y = rnd() * 170 - 10;
    const float len = rnd() * 80, ang = rnd() * 6.2831853f;
    segs.push_back(seg(x, y, rnd(), x + len * std::cos(ang), y + len * std::sin(ang), rnd()));
    if (i % 3 == 0) segs.back().faces[0] = uint32_t(i % 2);
  }
  LineStyle style;
  style.width = 1.7f;
  style.color = kRed;
  std::vector<float> one, four;
  par::task_arena(1).execute([&] { line_coverage(segs, style, vis, one); });
  par::task_arena(4).execute([&] { line_coverage(segs, style, vis, four); });
  ASSERT_EQ(one.size(), four.size());
  EXPECT_EQ(std::memcmp(one.data(), four.data(), one.size() * sizeof(float)), 0);
  EXPECT_GT(sum(one), 1000.0);  // lines were drawn, not an empty answer
}

TEST(Lines, IcosphereSilhouetteEndToEnd) {
  // The conventions a post pass follows, end to end: an icosphere (level 3) at the origin, eye
  // at (0, 0, 5), 45° perspective, 128², back faces culled. Edges are classified in object
  // space (the model is the identity), projected from the same clip-space vertices the
  // rasterizer drew, with their faces' triangle ids. Every silhouette segment is then drawn in
  // full at its midpoint (width 3: the pixel holding the midpoint is within ½√2 of the line,
  // inside its core), and the edges between two back faces, hidden behind the front, leave
  // no trace inside the outline (projected radius 31.5 px; checked inside 28 px).
  const int w = 128, h = 128;
  const geom::Mesh mesh = geom::icosphere(3);
  const geom::Adjacency adj = geom::build_adjacency(mesh);
  const mat4 mvp = glm::perspective(glm::radians(45.0f), 1.0f, 1.0f, 100.0f) *
                   glm::lookAt(vec3(0, 0, 5), vec3(0), vec3(0, 1, 0));
  test::Mesh m;
  for (const vec3& p : mesh.positions) m.add_vertex(mvp * vec4(p, 1.0f));
  m.indices = mesh.indices;
  m.draws = {DrawCall{0, uint32_t(mesh.triangle_count()), Cull::back}};
  const VisibilityBuffer vis = test::render(m.input(w, h, 1));

  geom::EdgeQuery q;
  q.view.eye = vec3(0, 0, 5);
  q.crease_angle_deg = 0.0f;  // every non-flat edge: all of them
  const std::vector<geom::ClassifiedEdge> edges = geom::classify_edges(mesh, adj, q);
  // With the faces' ids, and without them (the slope bias alone must hold the rim).
  for (const bool with_faces : {true, false}) {
    std::vector<LineSegment> silhouettes, back;
    for (const geom::ClassifiedEdge& c : edges) {
      const geom::Edge& e = adj.edges[c.edge];
      LineSegment s;
      ASSERT_TRUE(project_segment(m.clip[e.v0], m.clip[e.v1], w, h, s.a, s.b));
      if (with_faces) {
        s.faces[0] = e.face0;  // one object at triangle 0: mesh face = frame triangle id
        s.faces[1] = e.face1;
      }
      const vec3 p = mesh.positions[e.v0];
      const bool front0 = glm::dot(q.view.eye - p, mesh.face_normals[e.face0]) > 0.0f;
      const bool front1 = glm::dot(q.view.eye - p, mesh.face_normals[e.face1]) > 0.0f;
      if (c.kinds & geom::kEdgeSilhouette)
        silhouettes.push_back(s);
      else if (!front0 && !front1)
        back.push_back(s);
    }
    ASSERT_GT(silhouettes.size(), 40u);
    ASSERT_GT(back.size(), 1000u);
    LineStyle style;
    style.width = 3.0f;
    std::vector<float> cov;
    line_coverage(silhouettes, style, vis, cov);
    for (const LineSegment& s : silhouettes) {
      const int x = int(std::floor(0.5f * (s.a.x + s.b.x)));
      const int y = int(std::floor(0.5f * (s.a.y + s.b.y)));
      EXPECT_EQ(cov[size_t(y) * w + size_t(x)], 1.0f) << x << "," << y << " " << with_faces;
    }
    line_coverage(back, style, vis, cov);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (std::hypot(x + 0.5f - 64.0f, y + 0.5f - 64.0f) < 28.0f) {
          EXPECT_EQ(cov[size_t(y) * w + size_t(x)], 0.0f) << x << "," << y << " " << with_faces;
        }
      }
  }
}

}  // namespace
}  // namespace glint::raster
