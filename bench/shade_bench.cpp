// light_point per call with the 8 lights of glref's bench scenes (2 directional, 3 point,
// 3 spot; gen_bench.py), on points of a sphere seen by the bench camera. The per-pixel Phong
// budget is ~8M light evaluations (1M covered pixels × 8 lights) in < ~150 ms on one core,
// i.e. < ~150 ns per 8-light call.
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "glint/shade/lighting.h"

namespace {

using namespace glint;
using namespace glint::shade;

Light light(LightType type, vec3 pos_or_dir, vec3 diffuse, vec3 specular) {
  Light l;
  l.type = type;
  if (type == LightType::directional)
    l.direction = pos_or_dir;
  else
    l.position = pos_or_dir;
  l.diffuse = diffuse;
  l.specular = specular;
  return l;
}

Light spot(vec3 pos, vec3 at, float cutoff, float exponent, vec3 color) {
  Light l = light(LightType::spot, pos, color, color);
  l.direction = at - pos;
  l.cutoff_deg = cutoff;
  l.exponent = exponent;
  return l;
}

std::vector<Light> bench_lights() {
  std::vector<Light> ls;
  ls.push_back(light(LightType::directional, {-0.4f, -0.6f, -1}, vec3(0.45f), vec3(0.6f)));
  ls.back().ambient = vec3(0.02f);
  ls.push_back(light(LightType::directional, {1, 0.3f, -0.5f}, {0.08f, 0.1f, 0.18f}, vec3(0.2f)));
  ls.push_back(light(LightType::point, {-10, 6, 8}, {0.7f, 0.45f, 0.3f}, {0.7f, 0.5f, 0.4f}));
  ls.back().quadratic_attenuation = 0.002f;
  ls.push_back(light(LightType::point, {10, -6, 8}, {0.3f, 0.5f, 0.7f}, {0.4f, 0.5f, 0.7f}));
  ls.back().linear_attenuation = 0.02f;
  ls.push_back(light(LightType::point, {0, 0, 6}, vec3(0.2f), vec3(0.3f)));
  ls.push_back(spot({-8, 8, 12}, {-6, 4, 0}, 20, 10, {0.8f, 0.8f, 0.5f}));
  ls.push_back(spot({8, 8, 12}, {6, -4, 0}, 25, 20, {0.5f, 0.8f, 0.5f}));
  ls.push_back(spot({0, -10, 10}, {0, -2, 0}, 30, 5, {0.6f, 0.4f, 0.7f}));
  ls.back().ambient = vec3(0.03f);
  ls.back().linear_attenuation = 0.01f;
  return ls;
}

struct Points {
  std::vector<vec3> p, n;
};

// Front hemisphere of the centre sphere of the bench grid, in eye space. `scattered`: a
// golden-angle spiral, consecutive points far apart (worst case for branch prediction);
// otherwise raster order over the sphere's silhouette, as a tile shades its pixels.
Points sample_points(const mat4& view, int count, bool scattered) {
  Points s;
  const int side = int(std::sqrt(float(count)) * 1.15f);
  for (int i = 0; s.p.size() < size_t(count); ++i) {
    vec3 world;
    if (scattered) {
      const float z = 1.0f - (i + 0.5f) / count;  // towards the camera
      const float r = std::sqrt(1.0f - z * z), a = 2.399963f * i;
      world = vec3(r * std::cos(a), r * std::sin(a), z);
    } else {
      const float x = -1.0f + 2.0f * (i % side + 0.5f) / side;
      const float y = 1.0f - 2.0f * ((i / side) % side + 0.5f) / side;
      if (x * x + y * y >= 1.0f) continue;
      world = vec3(x, y, std::sqrt(1.0f - x * x - y * y));
    }
    s.p.push_back(vec3(view * vec4(world, 1.0f)));
    s.n.push_back(glm::normalize(mat3(view) * world));
  }
  return s;
}

mat4 bench_view() {
  const float distance = (3 * 2.3f + 1.2f) / std::tan(glm::radians(22.5f));
  return glm::lookAt(vec3(0, 0, distance), vec3(0), vec3(0, 1, 0));
}

// The bench's lights and material, eye space.
struct Setup {
  std::vector<EyeLight> lights;
  LightingInputs in;
  Material m;
  Setup(const mat4& view, bool local_viewer, vec3 shininess) {
    for (const Light& l : bench_lights()) lights.push_back(to_eye(l, view));
    in.scene_ambient = vec3(0.1f);
    in.local_viewer = local_viewer;
    in.lights = lights;
    m.ambient = {0.2f, 0.1f, 0.05f};
    m.diffuse = {0.7f, 0.35f, 0.2f};
    m.specular = vec3(0.4f);
    m.shininess = shininess;
  }
};

void run(benchmark::State& state, SpecularModel model, bool local_viewer, vec3 shininess,
         bool scattered = false) {
  const mat4 view = bench_view();
  const Setup setup(view, local_viewer, shininess);
  const LightingInputs& in = setup.in;
  const Material& m = setup.m;
  const auto& lights = setup.lights;
  const Points pts = sample_points(view, 4096, scattered);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(light_point(in, m, pts.p[i], pts.n[i], model));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * int64_t(lights.size()));  // light evaluations
}

void BM_LightPoint8_Blinn(benchmark::State& s) {
  run(s, SpecularModel::blinn, false, vec3(32));
}
void BM_LightPoint8_Reflection(benchmark::State& s) {
  run(s, SpecularModel::reflection, false, vec3(32));
}
void BM_LightPoint8_BlinnLocalViewer(benchmark::State& s) {
  run(s, SpecularModel::blinn, true, vec3(32));
}
void BM_LightPoint8_BlinnPerChannelShininess(benchmark::State& s) {
  run(s, SpecularModel::blinn, false, vec3(8, 16, 24));
}
void BM_LightPoint8_BlinnScattered(benchmark::State& s) {
  run(s, SpecularModel::blinn, false, vec3(32), true);
}
BENCHMARK(BM_LightPoint8_Blinn);
BENCHMARK(BM_LightPoint8_BlinnScattered);
BENCHMARK(BM_LightPoint8_Reflection);
BENCHMARK(BM_LightPoint8_BlinnLocalViewer);
BENCHMARK(BM_LightPoint8_BlinnPerChannelShininess);

// light_point in a loop vs light_batch, over the same batch of state.range(0) points (raster
// order, the 8 lights, blinn, infinite viewer). Reported per point: per_point.
struct Batch {
  std::vector<vec3> p, n;
  std::vector<float> px, py, pz, nx, ny, nz, r, g, b;
  explicit Batch(size_t count) {
    const Points pts = sample_points(bench_view(), int(count), false);
    p = pts.p;
    n = pts.n;
    for (size_t i = 0; i < count; ++i) {
      px.push_back(p[i].x);
      py.push_back(p[i].y);
      pz.push_back(p[i].z);
      nx.push_back(n[i].x);
      ny.push_back(n[i].y);
      nz.push_back(n[i].z);
    }
    r.resize(count);
    g.resize(count);
    b.resize(count);
  }
  PointBatch view() const {
    return {px.data(), py.data(), pz.data(), nx.data(), ny.data(), nz.data(), px.size()};
  }
};

void per_point(benchmark::State& state, size_t count) {
  state.SetItemsProcessed(state.iterations() * int64_t(count));
  // Seconds per point, printed with an SI prefix (e.g. 18.8n = 18.8 ns).
  state.counters["per_point"] = benchmark::Counter(
      double(count), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void run_scalar_batch(benchmark::State& state, vec3 shininess) {
  const size_t count = size_t(state.range(0));
  const Setup setup(bench_view(), false, shininess);
  Batch batch(count);
  for (auto _ : state) {
    for (size_t i = 0; i < count; ++i) {
      const vec3 c = light_point(setup.in, setup.m, batch.p[i], batch.n[i], SpecularModel::blinn);
      batch.r[i] = c.x;
      batch.g[i] = c.y;
      batch.b[i] = c.z;
    }
    benchmark::DoNotOptimize(batch.r.data());
    benchmark::ClobberMemory();
  }
  per_point(state, count);
}

// `baseline`: the SSE2 code even where the CPU has AVX2.
void run_light_batch(benchmark::State& state, vec3 shininess, bool baseline = false) {
  const size_t count = size_t(state.range(0));
  const Setup setup(bench_view(), false, shininess);
  Batch batch(count);
  for (auto _ : state) {
    if (baseline)
      batch_detail::light_batch_path(false, setup.in, setup.m, batch.view(), SpecularModel::blinn,
                                     batch.r.data(), batch.g.data(), batch.b.data());
    else
      light_batch(setup.in, setup.m, batch.view(), SpecularModel::blinn, batch.r.data(),
                  batch.g.data(), batch.b.data());
    benchmark::DoNotOptimize(batch.r.data());
    benchmark::ClobberMemory();
  }
  per_point(state, count);
}

// Shininess 32 and the bench's spot exponents are whole numbers (light_batch's repeated
// squaring); 32.5 sends the specular pow through the log2/exp2 polynomials.
void BM_Scalar8_Blinn(benchmark::State& s) {
  run_scalar_batch(s, vec3(32));
}
void BM_Batch8_Blinn(benchmark::State& s) {
  run_light_batch(s, vec3(32));
}
void BM_Batch8_BlinnBaselineSse2(benchmark::State& s) {
  run_light_batch(s, vec3(32), true);
}
void BM_Scalar8_BlinnFractionalShininess(benchmark::State& s) {
  run_scalar_batch(s, vec3(32.5f));
}
void BM_Batch8_BlinnFractionalShininess(benchmark::State& s) {
  run_light_batch(s, vec3(32.5f));
}
void BM_Batch8_BlinnFractionalShininessBaselineSse2(benchmark::State& s) {
  run_light_batch(s, vec3(32.5f), true);
}
void BM_Scalar8_BlinnPerChannelShininess(benchmark::State& s) {
  run_scalar_batch(s, vec3(8, 16, 24));
}
void BM_Batch8_BlinnPerChannelShininess(benchmark::State& s) {
  run_light_batch(s, vec3(8, 16, 24));
}
BENCHMARK(BM_Scalar8_Blinn)->Arg(256)->Arg(4096);
BENCHMARK(BM_Batch8_Blinn)->Arg(256)->Arg(4096);
BENCHMARK(BM_Batch8_BlinnBaselineSse2)->Arg(256)->Arg(4096);
BENCHMARK(BM_Scalar8_BlinnFractionalShininess)->Arg(256)->Arg(4096);
BENCHMARK(BM_Batch8_BlinnFractionalShininess)->Arg(256)->Arg(4096);
BENCHMARK(BM_Batch8_BlinnFractionalShininessBaselineSse2)->Arg(256)->Arg(4096);
BENCHMARK(BM_Scalar8_BlinnPerChannelShininess)->Arg(256)->Arg(4096);
BENCHMARK(BM_Batch8_BlinnPerChannelShininess)->Arg(256)->Arg(4096);

}  // namespace

BENCHMARK_MAIN();
