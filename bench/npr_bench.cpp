// Edge-line costs on the bench scene's geometry (tests/conformance/glint/bench.glint): 49
// icospheres of 20480 triangles (1,003,520 triangles), camera at z = 19.5551, fov 45°, near 1,
// far 100, 1920×1080. Measures per-frame edge classification (silhouette + crease 30°, eye
// moved into each object's space), and the whole line path of a frame: classification,
// projection of the edges into segments, coverage over the visibility buffer and compositing.
// The visibility buffer is rasterized once, outside the timing, at 1 and 4 samples.
//
//   npr_bench --benchmark_filter=. --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "glint/core/parallel.h"
#include "glint/geom/adjacency.h"
#include "glint/geom/edges.h"
#include "glint/geom/primitives.h"
#include "glint/raster/lines.h"
#include "glint/raster/raster.h"

namespace {

using glint::mat4;
using glint::vec3;
using glint::vec4;
namespace geom = glint::geom;
namespace par = glint::par;
namespace raster = glint::raster;

constexpr int kWidth = 1920, kHeight = 1080;

struct Frame {
  geom::Mesh mesh;
  geom::Adjacency adjacency;
  std::vector<vec3> translate;  // per object
  mat4 view_projection;
  vec3 eye;
  std::vector<vec4> clip;  // per object vertex, objects one after another
  std::vector<uint32_t> indices;
  std::vector<raster::DrawCall> draws;
};

const Frame& frame() {
  static const Frame f = [] {
    Frame r;
    r.mesh = geom::icosphere(5);
    r.adjacency = geom::build_adjacency(r.mesh);
    r.eye = vec3(0.0f, 0.0f, 19.5551f);
    const mat4 proj = glm::perspective(glm::radians(45.0f), float(kWidth) / kHeight, 1.0f, 100.0f);
    r.view_projection = proj * glm::lookAt(r.eye, vec3(0.0f), vec3(0.0f, 1.0f, 0.0f));
    const uint32_t nt = uint32_t(r.mesh.triangle_count());
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 7; ++i) {
        const vec3 t(-13.05f + 4.35f * float(i), -6.9f + 2.3f * float(j), 0.0f);
        r.translate.push_back(t);
        const uint32_t base = uint32_t(r.clip.size()), first = uint32_t(r.indices.size() / 3);
        for (const vec3& p : r.mesh.positions) r.clip.push_back(r.view_projection * vec4(p + t, 1));
        for (uint32_t k : r.mesh.indices) r.indices.push_back(base + k);
        r.draws.push_back({first, nt, raster::Cull::back});
      }
    return r;
  }();
  return f;
}

raster::VisibilityBuffer visibility(int samples) {
  const Frame& f = frame();
  raster::RasterInput in;
  in.width = kWidth, in.height = kHeight, in.samples = samples;
  in.clip = f.clip, in.indices = f.indices, in.draws = f.draws;
  raster::FrameSetupPtr s = raster::setup(in);
  raster::VisibilityBuffer v = raster::make_visibility(kWidth, kHeight, samples);
  const int tx = raster::tile_count_x(*s), ty = raster::tile_count_y(*s);
  par::parallel_for(0, tx * ty, [&](int t) { raster::rasterize_tile(*s, t % tx, t / tx, v); });
  return v;
}

// Classifies every object's edges, in parallel over objects (each call parallel inside).
void classify_all(const Frame& f, std::vector<std::vector<geom::ClassifiedEdge>>& out) {
  out.resize(f.translate.size());
  par::parallel_for(size_t(0), f.translate.size(), [&](size_t o) {
    geom::EdgeQuery q;
    q.view.eye = f.eye - f.translate[o];  // the inverse of a translation
    q.crease_angle_deg = 30.0f;
    geom::classify_edges(f.mesh, f.adjacency, q, out[o]);
  });
}

void BM_ClassifyEdges(benchmark::State& state) {
  const Frame& f = frame();
  par::task_arena arena(int(state.range(0)));
  std::vector<std::vector<geom::ClassifiedEdge>> out;
  for (auto _ : state) {
    arena.execute([&] { classify_all(f, out); });
    benchmark::DoNotOptimize(out.data());
  }
  size_t found = 0;
  for (const auto& o : out) found += o.size();
  state.counters["edges"] = double(f.adjacency.edges.size() * f.translate.size());
  state.counters["lines"] = double(found);
}
BENCHMARK(BM_ClassifyEdges)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Classification, segments, coverage and compositing: the line pass of one frame.
void BM_LinePass(benchmark::State& state) {
  const Frame& f = frame();
  const int samples = int(state.range(1));
  const raster::VisibilityBuffer vis = visibility(samples);
  glint::FloatImage image;
  image.width = kWidth, image.height = kHeight;
  image.channel_names = {"R", "G", "B", "A"};
  image.pixels.assign(size_t(kWidth) * kHeight * 4, 0.5f);
  par::task_arena arena(int(state.range(0)));
  std::vector<std::vector<geom::ClassifiedEdge>> edges;
  std::vector<raster::LineSegment> segments;
  const uint32_t nv = uint32_t(f.mesh.vertex_count()), nt = uint32_t(f.mesh.triangle_count());
  raster::LineStyle style;
  style.width = 1.5f;
  for (auto _ : state) {
    arena.execute([&] {
      classify_all(f, edges);
      segments.clear();
      for (size_t o = 0; o < edges.size(); ++o)
        for (const geom::ClassifiedEdge& c : edges[o]) {
          const geom::Edge& e = f.adjacency.edges[c.edge];
          raster::LineSegment s;
          if (!raster::project_segment(f.clip[o * nv + e.v0], f.clip[o * nv + e.v1], kWidth,
                                       kHeight, s.a, s.b))
            continue;
          s.faces[0] = uint32_t(o) * nt + e.face0;
          s.faces[1] = e.face1 == geom::kNoFace ? raster::kEmptySample : uint32_t(o) * nt + e.face1;
          segments.push_back(s);
        }
      raster::draw_lines(segments, style, vis, image);
    });
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["segments"] = double(segments.size());
}
BENCHMARK(BM_LinePass)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 4})
    ->Args({2, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
