// Results are bit-identical at any thread count.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "glint/core/parallel.h"
#include "unit/raster/raster_test_util.h"

namespace glint::raster {
namespace {

using test::Mesh;

// A few thousand random triangles: small and large, both windings, some crossing the near
// plane or far outside the screen, in draws with all three culling modes.
Mesh random_scene(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), z(-1.1f, 1.0f), small(-0.05f, 0.05f);
  Mesh m;
  for (int i = 0; i < 4000; ++i) {
    const float wc = 0.5f + 2.0f * std::abs(u(rng));
    vec4 c(u(rng) * wc, u(rng) * wc, z(rng) * wc, wc);
    const bool big = i % 50 == 0;
    for (int k = 0; k < 3; ++k) {
      vec4 p = c;
      if (big) {
        p = vec4(u(rng) * 30.0f, u(rng) * 30.0f, z(rng) * 1.5f, u(rng) + 0.3f);  // w may be < 0
      } else {
        p.x += small(rng) * wc, p.y += small(rng) * wc, p.z += small(rng) * wc;
      }
      m.clip.push_back(p);
    }
    const uint32_t b = uint32_t(3 * i);
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  }
  m.draws = {DrawCall{0, 1500, Cull::none}, DrawCall{1500, 1000, Cull::back},
             DrawCall{2500, 1500, Cull::front}};
  return m;
}

TEST(Threads, IdenticalAtOneTwoAndEightThreads) {
  const Mesh m = random_scene(11);
  for (int n : {1, 4, 16}) {
    const RasterInput in = m.input(300, 200, n);
    VisibilityBuffer ref;
    size_t ref_count = 0;
    for (int threads : {1, 2, 8}) {
      par::task_arena arena(threads);
      VisibilityBuffer v;
      size_t count = 0;
      arena.execute([&] {
        v = test::render(in);
        count = setup_triangle_count(*setup(in));
      });
      if (threads == 1) {
        ref = std::move(v);
        ref_count = count;
        size_t drawn = 0;
        for (uint32_t id : ref.ids) drawn += id != kEmptySample;
        EXPECT_GT(drawn, ref.ids.size() / 4);
        continue;
      }
      EXPECT_EQ(count, ref_count);
      EXPECT_EQ(v.ids, ref.ids) << threads << " threads, " << n << " samples";
      EXPECT_EQ(std::memcmp(v.depth.data(), ref.depth.data(), v.depth.size() * sizeof(float)), 0)
          << threads << " threads, " << n << " samples";
    }
  }
}

// rasterize_tile resets its tile, so re-rasterizing into a used buffer gives the same result;
// a buffer of the wrong shape is refused.
TEST(Threads, RasterizeTileIsIdempotent) {
  const Mesh m = random_scene(5);
  const RasterInput in = m.input(130, 70, 1);
  const VisibilityBuffer a = test::render(in);
  const FrameSetupPtr s = setup(in);
  VisibilityBuffer b = a;
  for (int ty = 0; ty < tile_count_y(*s); ++ty) {
    for (int tx = 0; tx < tile_count_x(*s); ++tx) rasterize_tile(*s, tx, ty, b);
  }
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_EQ(a.depth, b.depth);
  VisibilityBuffer wrong = make_visibility(130, 70, 4);
  EXPECT_ANY_THROW(rasterize_tile(*s, 0, 0, wrong));
  EXPECT_ANY_THROW(setup(m.input(0, 70, 1)));
  EXPECT_ANY_THROW(setup(m.input(kMaxFramebufferDim + 1, 70, 1)));
  EXPECT_ANY_THROW(setup(m.input(130, 70, 8)));
}

}  // namespace
}  // namespace glint::raster
