// Multi-sample coverage of an edge against the exact covered area.
#include <cmath>

#include <gtest/gtest.h>

#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::Mesh;

// Area of pixel [x, x+1] × [y, y+1] on the side a·px + b·py + c > 0 of a line (Sutherland–
// Hodgman on the square, then the shoelace formula).
double covered_area(double x, double y, double a, double b, double c) {
  const double sq[4][2] = {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}};
  double poly[8][2];
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    const double* p = sq[i];
    const double* q = sq[(i + 1) % 4];
    const double dp = a * p[0] + b * p[1] + c, dq = a * q[0] + b * q[1] + c;
    if (dp > 0) poly[n][0] = p[0], poly[n][1] = p[1], ++n;
    if ((dp > 0) != (dq > 0)) {
      const double t = dp / (dp - dq);
      poly[n][0] = p[0] + t * (q[0] - p[0]), poly[n][1] = p[1] + t * (q[1] - p[1]), ++n;
    }
  }
  double area = 0;
  for (int i = 0; i < n; ++i) {
    const double* p = poly[i];
    const double* q = poly[(i + 1) % n];
    area += p[0] * q[1] - q[0] * p[1];
  }
  return std::abs(area) / 2;
}

class AaTest : public testing::TestWithParam<int> {};

// Over the pixels a long edge crosses, the coverage fraction averages to the analytic area
// within 1/samples, for edges at several angles; away from the edge coverage is all or none.
TEST_P(AaTest, EdgeCoverageMatchesArea) {
  const int n = GetParam(), w = 128, h = 128;
  for (double angle : {0.1, 0.37, 0.78, 1.2, 1.5}) {
    // Half-plane through (64.3, 61.7): direction (cos, sin); inside to the direction's right.
    const double dx = std::cos(angle), dy = std::sin(angle), px = 64.3, py = 61.7;
    const double a = -dy, b = dx, c = -(a * px + b * py);  // > 0 on the inside
    auto at = [&](double x, double y) {
      return vec4(float(2 * x / w - 1), float(1 - 2 * y / h), 0.0f, 1.0f);
    };
    Mesh m;  // a triangle far larger than the frame with this edge; the winding is either way
    const double L = 400;
    m.add_triangle(at(px - L * dx, py - L * dy), at(px + L * dx, py + L * dy),
                   at(px + a * L, py + b * L));
    const VisibilityBuffer v = test::render(m.input(w, h, n));
    double err_sum = 0, abs_err_sum = 0;
    int edge_pixels = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        int cov = 0;
        for (int s = 0; s < n; ++s) cov += v.ids[v.index(x, y, s)] != kEmptySample;
        const double area = covered_area(x, y, a, b, c);
        const double frac = double(cov) / n;
        if (area > 0 && area < 1) {
          err_sum += frac - area;
          abs_err_sum += std::abs(frac - area);
          ++edge_pixels;
        } else {
          ASSERT_EQ(frac, area) << x << "," << y << " angle " << angle;
        }
      }
    }
    ASSERT_GT(edge_pixels, 100);
    EXPECT_LT(std::abs(err_sum / edge_pixels), 1.0 / n) << "angle " << angle;
    // Per pixel the pattern can be off by more, but on average by well under a sample.
    EXPECT_LT(abs_err_sum / edge_pixels, 1.0 / n) << "angle " << angle;
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, AaTest, testing::Values(4, 16));

}  // namespace
}  // namespace glint::raster
