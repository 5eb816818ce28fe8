// Face culling and the back-facing bit, for both windings (GL: front = counter-clockwise in
// window space, y up).
#include <gtest/gtest.h>

#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::Mesh;

TEST(Cull, ModesAgainstBothWindings) {
  // Counter-clockwise in NDC, hence in GL window space: a front face.
  const vec4 a(-0.5f, -0.5f, 0, 1), b(0.5f, -0.5f, 0, 1), c(0.0f, 0.5f, 0, 1);
  struct Case {
    bool ccw;
    Cull cull;
    bool drawn;
  };
  for (const Case& k : {Case{true, Cull::none, true}, Case{true, Cull::back, true},
                        Case{true, Cull::front, false}, Case{false, Cull::none, true},
                        Case{false, Cull::back, false}, Case{false, Cull::front, true}}) {
    Mesh m;
    m.add_triangle(a, k.ccw ? b : c, k.ccw ? c : b, k.cull);
    const VisibilityBuffer v = test::render(m.input(32, 32, 1));
    const uint32_t id = v.ids[v.index(16, 16, 0)];
    if (!k.drawn) {
      EXPECT_EQ(id, kEmptySample) << k.ccw << int(k.cull);
      continue;
    }
    EXPECT_EQ(id, k.ccw ? 0u : kBackFacingBit) << k.ccw << int(k.cull);
  }
}

// The culling mode belongs to the draw call: the same triangles in two draws cull differently,
// and ids stay their index into `indices`.
TEST(Cull, PerDrawCall) {
  Mesh m;
  const uint32_t a = m.add_vertex(vec4(-1, -1, 0, 1)), b = m.add_vertex(vec4(1, -1, 0, 1));
  const uint32_t c = m.add_vertex(vec4(1, 1, 0, 1)), d = m.add_vertex(vec4(-1, 1, 0, 1));
  m.indices = {a, c, b, a, d, c,   // clockwise (back faces)
               a, b, c, a, c, d};  // counter-clockwise, slightly in front
  for (vec4& p : m.clip) p.z = 0.0f;
  m.draws = {DrawCall{0, 2, Cull::back}, DrawCall{2, 2, Cull::front}};
  EXPECT_EQ(setup_triangle_count(*setup(m.input(16, 16, 1))), 0u);
  m.draws = {DrawCall{0, 2, Cull::front}, DrawCall{2, 2, Cull::none}};
  const VisibilityBuffer v = test::render(m.input(16, 16, 1));
  // Equal depth: the first draw (back faces) wins everywhere.
  for (uint32_t id : v.ids) {
    EXPECT_NE(id & kBackFacingBit, 0u);
    EXPECT_LT(id & kTriangleIdMask, 2u);
  }
}

}  // namespace
}  // namespace glint::raster
