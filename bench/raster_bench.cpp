// Rasterizer kernels on the target load: 49 icospheres of 20480 triangles each (1,003,520
// triangles, ~1-20 pixels apiece, no culling) at 1920×1080, one sample per pixel. Measures
// setup + binning and tile rasterization separately, at 1 and 2 threads.
//
//   raster_bench --benchmark_filter=. --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "glint/core/parallel.h"
#include "glint/raster/raster.h"

namespace {

using glint::vec3;
using glint::vec4;
namespace par = glint::par;
namespace raster = glint::raster;

struct Icosphere {
  std::vector<vec3> positions;
  std::vector<uint32_t> indices;
};

Icosphere make_icosphere(int levels) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  Icosphere m;
  m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (vec3& p : m.positions) p = glm::normalize(p);
  m.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
               4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
               6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, fresh] = mid.try_emplace({key.first, key.second}, 0);
      if (fresh) {
        it->second = uint32_t(m.positions.size());
        m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
      }
      return it->second;
    };
    std::vector<uint32_t> next;
    for (size_t i = 0; i < m.indices.size(); i += 3) {
      const uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
      const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.indices = std::move(next);
  }
  return m;
}

// The 7×7 grid of spheres seen by a perspective camera, already in clip space.
struct Scene {
  std::vector<vec4> clip;
  std::vector<uint32_t> indices;
  std::vector<raster::DrawCall> draws;
  raster::RasterInput input;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene r;
    const Icosphere ico = make_icosphere(5);  // 20480 triangles
    const glint::mat4 proj = glm::perspective(glm::radians(45.0f), 1920.0f / 1080.0f, 0.1f, 100.0f);
    const glint::mat4 view = glm::lookAt(vec3(0, 0, 15), vec3(0), vec3(0, 1, 0));
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 7; ++i) {
        const vec3 centre(float(i - 3) * 2.6f, float(j - 3) * 1.45f, 0.0f);
        const uint32_t base = uint32_t(r.clip.size());
        const uint32_t first = uint32_t(r.indices.size() / 3);
        for (const vec3& p : ico.positions) {
          r.clip.push_back(proj * view * vec4(centre + 0.7f * p, 1.0f));
        }
        for (uint32_t k : ico.indices) r.indices.push_back(base + k);
        r.draws.push_back({first, uint32_t(ico.indices.size() / 3), raster::Cull::none});
      }
    }
    r.input.width = 1920;
    r.input.height = 1080;
    r.input.samples = 1;
    r.input.clip = r.clip;
    r.input.indices = r.indices;
    r.input.draws = r.draws;
    return r;
  }();
  return s;
}

void rasterize_all(const raster::FrameSetup& s, raster::VisibilityBuffer& v) {
  const int tx = raster::tile_count_x(s), ty = raster::tile_count_y(s);
  par::parallel_for(0, tx * ty, [&](int t) { raster::rasterize_tile(s, t % tx, t / tx, v); });
}

void BM_SetupAndBinning(benchmark::State& state) {
  const Scene& sc = scene();
  par::task_arena arena(int(state.range(0)));
  size_t kept = 0;
  for (auto _ : state) {
    arena.execute([&] {
      raster::FrameSetupPtr s = raster::setup(sc.input);
      kept = raster::setup_triangle_count(*s);
      benchmark::DoNotOptimize(s.get());
    });
  }
  state.counters["triangles_in"] = double(sc.indices.size() / 3);
  state.counters["triangles_kept"] = double(kept);
}
BENCHMARK(BM_SetupAndBinning)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RasterizeTiles(benchmark::State& state) {
  const Scene& sc = scene();
  par::task_arena arena(int(state.range(0)));
  raster::FrameSetupPtr s;
  arena.execute([&] { s = raster::setup(sc.input); });
  raster::VisibilityBuffer v = raster::make_visibility(1920, 1080, 1);
  for (auto _ : state) {
    arena.execute([&] { rasterize_all(*s, v); });
    benchmark::DoNotOptimize(v.ids.data());
  }
  size_t covered = 0;
  for (uint32_t id : v.ids) covered += id != raster::kEmptySample;
  state.counters["pixels_covered"] = double(covered);
}
BENCHMARK(BM_RasterizeTiles)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Setup, binning and rasterization into a fresh buffer: what a frame costs the render driver.
void BM_Frame(benchmark::State& state) {
  const Scene& sc = scene();
  par::task_arena arena(int(state.range(0)));
  for (auto _ : state) {
    arena.execute([&] {
      raster::FrameSetupPtr s = raster::setup(sc.input);
      raster::VisibilityBuffer v = raster::make_visibility(1920, 1080, 1);
      rasterize_all(*s, v);
      benchmark::DoNotOptimize(v.ids.data());
    });
  }
}
BENCHMARK(BM_Frame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
