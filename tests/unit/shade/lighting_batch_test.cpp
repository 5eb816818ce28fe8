// light_batch against the scalar reference light_point, and the batch's pow against std::pow.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <vector>

#include "glint/shade/lighting.h"

namespace glint::shade {
namespace {

// The batch's contract: within 1e-6 relative of light_point, or 1e-7 absolute below 0.1.
constexpr double kRelTol = 1e-6;
constexpr double kAbsTol = 1e-7;
constexpr double kSmall = 0.1;
// pow: relative error against the exact x^e (std::pow in double) for results above 1e-30.
constexpr double kPowRelTol = 2e-7;
constexpr double kPowTiny = 1e-30;

// SoA storage of points, with PointBatch views.
struct Soa {
  std::vector<float> px, py, pz, nx, ny, nz;
  void push(vec3 p, vec3 n) {
    px.push_back(p.x);
    py.push_back(p.y);
    pz.push_back(p.z);
    nx.push_back(n.x);
    ny.push_back(n.y);
    nz.push_back(n.z);
  }
  size_t size() const { return px.size(); }
  vec3 p(size_t i) const { return {px[i], py[i], pz[i]}; }
  vec3 n(size_t i) const { return {nx[i], ny[i], nz[i]}; }
  PointBatch batch(size_t count) const {
    return {px.data(), py.data(), pz.data(), nx.data(), ny.data(), nz.data(), count};
  }
  PointBatch batch() const { return batch(size()); }
};

struct Rgb {
  std::vector<float> r, g, b;
  explicit Rgb(size_t n, float fill = 0.0f) : r(n, fill), g(n, fill), b(n, fill) {}
  vec3 at(size_t i) const { return {r[i], g[i], b[i]}; }
};

Rgb run_batch(const LightingInputs& in, const Material& m, const Soa& pts, SpecularModel model) {
  Rgb out(pts.size());
  light_batch(in, m, pts.batch(), model, out.r.data(), out.g.data(), out.b.data());
  return out;
}

// |got - want| as a fraction of the tolerance (<= 1 passes).
double tolerance_used(float got, float want) {
  const double w = want, err = std::abs(double(got) - w);
  if (std::isinf(want)) return got == want ? 0.0 : 1e9;
  if (std::abs(w) < kSmall) return err / kAbsTol;
  return err / (kRelTol * std::abs(w));
}

double relative_error(float got, float want) {
  if (got == want) return 0.0;
  return std::abs(double(got) - double(want)) / std::max(std::abs(double(want)), 1e-30);
}

// Compares every point of a batch with light_point; returns the largest relative error.
double expect_matches_scalar(const LightingInputs& in, const Material& m, const Soa& pts,
                             SpecularModel model, const std::string& what) {
  const Rgb out = run_batch(in, m, pts, model);
  double worst = 0.0;
  int failures = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const vec3 want = light_point(in, m, pts.p(i), pts.n(i), model);
    const vec3 got = out.at(i);
    for (int c = 0; c < 3; ++c) {
      EXPECT_FALSE(std::isnan(got[c])) << what << " point " << i;
      if (std::abs(want[c]) >= kSmall) worst = std::max(worst, relative_error(got[c], want[c]));
      if (tolerance_used(got[c], want[c]) > 1.0 && failures++ < 5)
        ADD_FAILURE() << what << " point " << i << " channel " << c << ": batch " << got[c]
                      << " scalar " << want[c];
    }
  }
  return worst;
}

// ---------------------------------------------------------------------------------------
// Randomized configurations.

struct Config {
  std::vector<EyeLight> lights;
  Material material;
  bool local_viewer = false;
  LightingInputs inputs() const {
    LightingInputs in;
    in.scene_ambient = vec3(0.2f, 0.15f, 0.1f);
    in.local_viewer = local_viewer;
    in.lights = lights;
    return in;
  }
};

vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  for (;;) {
    const vec3 v(g(rng), g(rng), g(rng));
    if (glm::dot(v, v) > 1e-4f) return glm::normalize(v);
  }
}

float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// A light of `type` near the origin; attenuation, cone and exponent chosen by the flags.
Light random_light(std::mt19937& rng, LightType type, bool attenuated, bool cone,
                   float spot_exponent) {
  Light l;
  l.type = type;
  l.position = random_unit(rng) * uniform(rng, 1.0f, 6.0f);
  l.direction = random_unit(rng);
  l.ambient = vec3(uniform(rng, 0, 0.2f), uniform(rng, 0, 0.2f), uniform(rng, 0, 0.2f));
  l.diffuse = vec3(uniform(rng, 0.2f, 1), uniform(rng, 0.2f, 1), uniform(rng, 0.2f, 1));
  l.specular = vec3(uniform(rng, 0.2f, 1), uniform(rng, 0.2f, 1), uniform(rng, 0.2f, 1));
  if (attenuated) {
    l.constant_attenuation = uniform(rng, 0.5f, 1.5f);
    l.linear_attenuation = uniform(rng, 0.0f, 0.3f);
    l.quadratic_attenuation = uniform(rng, 0.0f, 0.1f);
  }
  if (cone) {
    // Aim roughly at the origin so that some points are inside the cone and some outside.
    if (type != LightType::directional)
      l.direction = glm::normalize(-l.position + 0.5f * random_unit(rng));
    l.cutoff_deg = uniform(rng, 10.0f, 60.0f);
    l.exponent = spot_exponent;
  }
  return l;
}

// Points around the origin with normals of every orientation (lit, behind, grazing), some
// not unit length (GL does not renormalise), plus exact hits on positional lights (d = 0).
Soa random_points(std::mt19937& rng, size_t count, const std::vector<EyeLight>& lights) {
  Soa s;
  for (size_t i = 0; i < count; ++i) {
    vec3 p = random_unit(rng) * uniform(rng, 0.0f, 3.0f);
    if (i % 97 == 5 && !lights.empty() && lights[i % lights.size()].positional)
      p = lights[i % lights.size()].position;
    if (i == 11) p = vec3(0.0f);  // the eye: local viewer's v falls back to +z
    vec3 n = random_unit(rng);
    if (i % 13 == 0) n *= uniform(rng, 0.5f, 1.5f);
    s.push(p, n);
  }
  return s;
}

Material random_material(std::mt19937& rng, int shininess_kind) {
  Material m;
  m.ambient = vec3(uniform(rng, 0, 0.5f), uniform(rng, 0, 0.5f), uniform(rng, 0, 0.5f));
  m.diffuse = vec3(uniform(rng, 0.1f, 1), uniform(rng, 0.1f, 1), uniform(rng, 0.1f, 1));
  m.specular = vec3(uniform(rng, 0.1f, 1), uniform(rng, 0.1f, 1), uniform(rng, 0.1f, 1));
  m.emission = vec3(uniform(rng, 0, 0.1f), uniform(rng, 0, 0.1f), uniform(rng, 0, 0.1f));
  switch (shininess_kind) {
    case 0:
      m.shininess = vec3(0.0f);
      break;
    case 1:
      m.shininess = vec3(32.0f);
      break;  // whole: repeated squaring
    case 2:
      m.shininess = vec3(uniform(rng, 0.1f, 128.0f));
      break;  // pow_poly
    case 3:
      m.shininess = vec3(8.0f, 16.0f, 24.0f);
      break;  // per channel, whole
    case 4:
      m.shininess = vec3(0.0f, 5.5f, 100.25f);
      break;  // per channel, mixed
    default:
      m.shininess = vec3(1e4f);
      break;  // very tight
  }
  return m;
}

constexpr int kShininessKinds = 6;

// Every light type × attenuation × cone × spot exponent.
std::vector<EyeLight> light_set(std::mt19937& rng, const mat4& view) {
  std::vector<EyeLight> ls;
  for (LightType type : {LightType::directional, LightType::point, LightType::spot})
    for (bool attenuated : {false, true})
      for (bool cone : {false, true})
        for (float exponent : {0.0f, 10.0f, 3.7f}) {
          if (!cone && exponent != 0.0f) continue;
          if (type == LightType::directional && attenuated) continue;  // dropped anyway
          ls.push_back(to_eye(random_light(rng, type, attenuated, cone, exponent), view));
        }
  // Ranged point and spot lights: the points (|p| <= 3) lie inside, at and beyond the range.
  for (LightType type : {LightType::point, LightType::spot})
    for (bool attenuated : {false, true}) {
      Light l = random_light(rng, type, attenuated, type == LightType::spot, 3.7f);
      l.range = uniform(rng, 1.0f, 5.0f);
      ls.push_back(to_eye(l, view));
    }
  return ls;
}

TEST(LightBatch, MatchesLightPointInEveryConfiguration) {
  std::mt19937 rng(20240611);
  const mat4 view = glm::lookAt(vec3(1, 2, 8), vec3(0), vec3(0, 1, 0));
  const std::vector<EyeLight> all = light_set(rng, view);
  double worst = 0.0;
  for (int kind = 0; kind < kShininessKinds; ++kind)
    for (bool local : {false, true})
      for (auto model : {SpecularModel::blinn, SpecularModel::reflection}) {
        const Material m = random_material(rng, kind);
        // Each light alone (so that every branch is exercised without the others masking it),
        // then all of them together.
        for (size_t li = 0; li <= all.size(); ++li) {
          Config c;
          c.material = m;
          c.local_viewer = local;
          if (li < all.size())
            c.lights = {all[li]};
          else
            c.lights = all;
          const Soa pts = random_points(rng, 300, c.lights);
          const std::string what = "shininess kind " + std::to_string(kind) +
                                   (local ? " local" : " infinite") +
                                   (model == SpecularModel::blinn ? " blinn" : " reflection") +
                                   " light " + std::to_string(li);
          worst = std::max(worst, expect_matches_scalar(c.inputs(), m, pts, model, what));
        }
      }
  RecordProperty("max_relative_error", std::to_string(worst));
  std::printf("light_batch vs light_point: max relative error %.3g\n", worst);
  EXPECT_LT(worst, kRelTol);
}

TEST(LightBatch, NoPowMeansBitIdenticalToLightPoint) {
  // With shininess 0 and spot exponents 0 no pow is evaluated, and the batch reproduces
  // light_point's float operations in order: the results are equal, not just close.
  std::mt19937 rng(7);
  const mat4 view = glm::lookAt(vec3(-3, 1, 6), vec3(0), vec3(0, 1, 0));
  std::vector<EyeLight> ls;
  for (EyeLight l : light_set(rng, view)) {
    l.spot_exponent = 0.0f;
    ls.push_back(l);
  }
  for (bool local : {false, true})
    for (auto model : {SpecularModel::blinn, SpecularModel::reflection}) {
      Config c;
      c.material = random_material(rng, 0);
      c.local_viewer = local;
      c.lights = ls;
      const Soa pts = random_points(rng, 500, ls);
      const LightingInputs in = c.inputs();
      const Rgb out = run_batch(in, c.material, pts, model);
      for (size_t i = 0; i < pts.size(); ++i)
        ASSERT_EQ(out.at(i), light_point(in, c.material, pts.p(i), pts.n(i), model)) << i;
    }
}

TEST(LightBatch, Avx2PathIsBitIdenticalToBaseline) {
  if (!batch_detail::cpu_has_avx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(99);
  const mat4 view = glm::lookAt(vec3(2, -1, 7), vec3(0), vec3(0, 1, 0));
  const std::vector<EyeLight> ls = light_set(rng, view);
  for (int kind = 0; kind < kShininessKinds; ++kind)
    for (bool local : {false, true})
      for (auto model : {SpecularModel::blinn, SpecularModel::reflection}) {
        Config c;
        c.material = random_material(rng, kind);
        c.local_viewer = local;
        c.lights = ls;
        const Soa pts = random_points(rng, 333, ls);
        const LightingInputs in = c.inputs();
        Rgb base(pts.size()), avx(pts.size());
        batch_detail::light_batch_path(false, in, c.material, pts.batch(), model, base.r.data(),
                                       base.g.data(), base.b.data());
        batch_detail::light_batch_path(true, in, c.material, pts.batch(), model, avx.r.data(),
                                       avx.g.data(), avx.b.data());
        for (auto [x, y] : {std::pair{&base.r, &avx.r}, {&base.g, &avx.g}, {&base.b, &avx.b}})
          EXPECT_EQ(0, std::memcmp(x->data(), y->data(), x->size() * sizeof(float)))
              << "kind " << kind << " local " << local;
      }
}

TEST(LightBatch, AnyCountAndTails) {
  std::mt19937 rng(3);
  const std::vector<EyeLight> ls = light_set(rng, mat4(1.0f));
  Config c;
  c.material = random_material(rng, 2);
  c.lights = ls;
  const LightingInputs in = c.inputs();
  const Soa pts = random_points(rng, 200, ls);
  for (size_t count : {0, 1, 7, 63, 64, 65, 129}) {
    constexpr float kSentinel = -12345.0f;
    Rgb out(pts.size(), kSentinel);
    light_batch(in, c.material, pts.batch(count), SpecularModel::blinn, out.r.data(), out.g.data(),
                out.b.data());
    for (size_t i = 0; i < pts.size(); ++i) {
      if (i < count) {
        const vec3 want = light_point(in, c.material, pts.p(i), pts.n(i), SpecularModel::blinn);
        for (int ch = 0; ch < 3; ++ch)
          EXPECT_LE(tolerance_used(out.at(i)[ch], want[ch]), 1.0) << count << " " << i;
      } else {
        EXPECT_EQ(out.at(i), vec3(kSentinel)) << "wrote past count " << count;
      }
    }
  }
  // count 0 with null pointers is fine too.
  light_batch(in, c.material, PointBatch{}, SpecularModel::blinn, nullptr, nullptr, nullptr);
}

TEST(LightBatch, InPlace) {
  std::mt19937 rng(5);
  const std::vector<EyeLight> ls = light_set(rng, mat4(1.0f));
  Config c;
  c.material = random_material(rng, 1);
  c.lights = ls;
  const LightingInputs in = c.inputs();
  Soa pts = random_points(rng, 150, ls);
  const Rgb want = run_batch(in, c.material, pts, SpecularModel::reflection);
  // Write r, g, b over px, py, pz.
  light_batch(in, c.material, pts.batch(), SpecularModel::reflection, pts.px.data(), pts.py.data(),
              pts.pz.data());
  EXPECT_EQ(pts.px, want.r);
  EXPECT_EQ(pts.py, want.g);
  EXPECT_EQ(pts.pz, want.b);
}

// ---------------------------------------------------------------------------------------
// Analytic cases (the scene of lighting_test.cpp: n = +z, L = (0.6, 0, 0.8) at distance 2).

const vec3 kP(0.0f, 0.0f, -5.0f);
const vec3 kN(0.0f, 0.0f, 1.0f);
const vec3 kL(0.6f, 0.0f, 0.8f);

Material analytic_material(float shininess) {
  Material m;
  m.ambient = {0.2f, 0.3f, 0.4f};
  m.diffuse = {0.5f, 0.6f, 0.7f};
  m.specular = {0.8f, 0.9f, 1.0f};
  m.emission = {0.01f, 0.02f, 0.03f};
  m.shininess = vec3(shininess);
  return m;
}

EyeLight analytic_light(LightType type) {
  Light l;
  l.type = type;
  l.position = kP + 2.0f * kL;
  l.direction = -kL;
  l.ambient = {0.1f, 0.2f, 0.3f};
  l.diffuse = {0.9f, 0.8f, 0.7f};
  l.specular = {0.5f, 0.5f, 0.5f};
  return to_eye(l, mat4(1.0f));
}

vec3 batch_one(const LightingInputs& in, const Material& m, vec3 p, vec3 n, SpecularModel model) {
  Soa s;
  s.push(p, n);
  return run_batch(in, m, s, model).at(0);
}

void expect_rgb(vec3 got, glm::dvec3 want) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-6 * std::max(1.0, want[i])) << i;
}

const glm::dvec3 kMa(0.2, 0.3, 0.4), kMd(0.5, 0.6, 0.7), kMs(0.8, 0.9, 1.0), kMe(0.01, 0.02, 0.03);
const glm::dvec3 kLa(0.1, 0.2, 0.3), kLd(0.9, 0.8, 0.7), kLs(0.5, 0.5, 0.5);
const glm::dvec3 kBase = kMe + kMa * 0.2;  // scene ambient 0.2

TEST(LightBatch, AnalyticPointAndDirectional) {
  // n.L = 0.8, n.h = √0.9 for the infinite viewer; (√0.9)^10 = 0.9^5 = 0.59049.
  for (LightType type : {LightType::point, LightType::directional}) {
    const EyeLight e = analytic_light(type);
    const LightingInputs in{vec3(0.2f), false, std::span(&e, 1)};
    expect_rgb(batch_one(in, analytic_material(10), kP, kN, SpecularModel::blinn),
               kBase + kMa * kLa + 0.8 * kMd * kLd + 0.59049 * kMs * kLs);
    // Shininess 0: the full specular where lit.
    expect_rgb(batch_one(in, analytic_material(0), kP, kN, SpecularModel::reflection),
               kBase + kMa * kLa + 0.8 * kMd * kLd + kMs * kLs);
    // Light behind the surface: its ambient only.
    expect_rgb(batch_one(in, analytic_material(10), kP, -kN, SpecularModel::blinn),
               kBase + kMa * kLa);
  }
}

TEST(LightBatch, AnalyticSpotInsideOutsideAndOnTheEdge) {
  // L = +z exactly; the axis (0.6, 0, -0.8) gives c = 0.8 exactly in float.
  Light l;
  l.type = LightType::spot;
  l.position = kP + vec3(0, 0, 2);
  l.ambient = {0.1f, 0.2f, 0.3f};
  l.diffuse = {0.9f, 0.8f, 0.7f};
  l.specular = vec3(0.0f);
  l.cutoff_deg = 45.0f;
  l.exponent = 3.0f;
  EyeLight e = to_eye(l, mat4(1.0f));
  e.spot_direction = vec3(0.6f, 0.0f, -0.8f);
  const LightingInputs in{vec3(0.2f), false, std::span(&e, 1)};
  const Material m = analytic_material(10);
  // Inside: spot = 0.8^3 = 0.512, n.L = 1.
  expect_rgb(batch_one(in, m, kP, kN, SpecularModel::blinn),
             kBase + 0.512 * (kMa * kLa + kMd * kLd));
  // On the edge (strict test): nothing, ambient included.
  e.cos_cutoff = 0.8f;
  expect_rgb(batch_one(in, m, kP, kN, SpecularModel::blinn), kBase);
  e.cos_cutoff = std::nextafter(0.8f, 0.0f);
  expect_rgb(batch_one(in, m, kP, kN, SpecularModel::blinn),
             kBase + 0.512 * (kMa * kLa + kMd * kLd));
  // Exponent 0: spot = 1 inside.
  e.spot_exponent = 0.0f;
  expect_rgb(batch_one(in, m, kP, kN, SpecularModel::blinn), kBase + kMa * kLa + kMd * kLd);
}

TEST(LightBatch, AnalyticRangeWindow) {
  // The light 2 units above the point (L = n = +z), no attenuation: k = the window alone,
  // clamp(1 - (2/range)^4, 0, 1)^2; at and beyond the range the light adds nothing.
  Light l;
  l.type = LightType::point;
  l.position = kP + vec3(0, 0, 2);
  l.ambient = {0.1f, 0.2f, 0.3f};
  l.diffuse = {0.9f, 0.8f, 0.7f};
  l.specular = {0.5f, 0.5f, 0.5f};
  const Material m = analytic_material(10);
  for (auto [range, window] : {std::pair{4.0f, 0.87890625}, std::pair{2.5f, 0.34857216},
                               std::pair{2.0f, 0.0}, std::pair{1.0f, 0.0}}) {
    l.range = range;
    const EyeLight e = to_eye(l, mat4(1.0f));
    const LightingInputs in{vec3(0.2f), false, std::span(&e, 1)};
    expect_rgb(batch_one(in, m, kP, kN, SpecularModel::blinn),
               kBase + window * (kMa * kLa + kMd * kLd + kMs * kLs));
    EXPECT_EQ(batch_one(in, m, kP, kN, SpecularModel::blinn),
              light_point(in, m, kP, kN, SpecularModel::blinn));
  }
}

TEST(LightBatch, LightAtThePointIsFinite) {
  // d = 0 with kc = 0: L = 0 (ambient only) and a huge but finite attenuation, as light_point.
  Light l;
  l.type = LightType::point;
  l.position = kP;
  l.ambient = vec3(0.1f);
  l.constant_attenuation = 0.0f;
  l.linear_attenuation = 1.0f;
  const EyeLight e = to_eye(l, mat4(1.0f));
  const LightingInputs in{vec3(0.2f), true, std::span(&e, 1)};
  const Material m = analytic_material(10);
  const vec3 got = batch_one(in, m, kP, kN, SpecularModel::blinn);
  const vec3 want = light_point(in, m, kP, kN, SpecularModel::blinn);
  EXPECT_EQ(got, want);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(got[i]));
  EXPECT_GT(got.x, 1e30f);
}

// ---------------------------------------------------------------------------------------
// pow.

// x values: uniform over [0, 1], log-spaced down to the subnormals, and just around 1.
std::vector<float> pow_sweep() {
  std::vector<float> xs;
  constexpr int kUniform = 200000;
  for (int i = 0; i <= kUniform; ++i) xs.push_back(float(i) / kUniform);
  for (float x = 1.0f; x > 1e-44f; x *= 0.9f) xs.push_back(x);
  float below = 1.0f, above = 1.0f;
  for (int i = 0; i < 5000; ++i) xs.push_back(below = std::nextafter(below, 0.0f));
  for (int i = 0; i < 100; ++i) xs.push_back(above = std::nextafter(above, 2.0f));
  xs.push_back(FLT_MIN);
  xs.push_back(std::nextafter(FLT_MIN, 0.0f));
  xs.push_back(FLT_TRUE_MIN);
  return xs;
}

// Checks out[i] against std::pow in double; returns the largest relative error seen.
double check_pow(const std::vector<float>& xs, float e, const std::vector<float>& out) {
  double worst = 0.0;
  int failures = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    const double want = std::pow(double(xs[i]), double(e));
    const double got = out[i];
    if (want > kPowTiny) {
      const double rel = std::abs(got - want) / want;
      worst = std::max(worst, rel);
      if (rel > kPowRelTol && failures++ < 5)
        ADD_FAILURE() << "pow(" << xs[i] << ", " << e << ") = " << got << ", want " << want;
    } else if (!(got >= 0.0 && got <= 2 * kPowTiny) && failures++ < 5) {
      ADD_FAILURE() << "pow(" << xs[i] << ", " << e << ") = " << got << ", want " << want;
    }
    // And within one float ulp of libm's powf (what light_point uses).
    const float ref = std::pow(xs[i], e);
    if (ref >= FLT_MIN && std::abs(out[i] - ref) > std::abs(std::nextafter(ref, 0.0f) - ref) &&
        failures++ < 5)
      ADD_FAILURE() << "pow(" << xs[i] << ", " << e << ") = " << out[i] << ", powf " << ref;
  }
  return worst;
}

TEST(LightBatchPow, PolyMatchesStdPowOverADenseSweep) {
  const std::vector<float> xs = pow_sweep();
  std::vector<float> out(xs.size());
  double worst = 0.0;
  for (float e : {1e-3f, 0.1f, 0.5f, 1.0f, 1.7f, 2.0f, 3.7f, 5.0f, 10.0f, 32.0f, 77.7f, 128.0f,
                  333.3f, 1000.0f, 4096.5f, 1e4f}) {
    batch_detail::pow_poly(xs.data(), e, out.data(), xs.size());
    worst = std::max(worst, check_pow(xs, e, out));
  }
  RecordProperty("max_relative_error", std::to_string(worst));
  std::printf("pow_poly: max relative error %.3g\n", worst);
  EXPECT_LT(worst, kPowRelTol);
}

TEST(LightBatchPow, WholeExponentsMatchStdPow) {
  const std::vector<float> xs = pow_sweep();
  std::vector<float> out(xs.size());
  double worst = 0.0;
  for (int e = 1; e <= int(batch_detail::kPowIntMax); e += (e < 16 ? 1 : 7)) {
    batch_detail::pow_int(xs.data(), float(e), out.data(), xs.size());
    worst = std::max(worst, check_pow(xs, float(e), out));
  }
  batch_detail::pow_int(xs.data(), batch_detail::kPowIntMax, out.data(), xs.size());
  worst = std::max(worst, check_pow(xs, batch_detail::kPowIntMax, out));
  std::printf("pow_int: max relative error %.3g\n", worst);
  EXPECT_LT(worst, kPowRelTol);
}

TEST(LightBatchPow, SpecialValues) {
  const std::vector<float> xs = {0.0f, 1.0f, 0.5f, 1e-20f, FLT_TRUE_MIN, 1.5f};
  std::vector<float> out(xs.size());
  batch_detail::pow_poly(xs.data(), 0.0f, out.data(), xs.size());
  for (float v : out) EXPECT_EQ(v, 1.0f);  // x^0 = 1, 0^0 included
  batch_detail::pow_poly(xs.data(), 2.5f, out.data(), xs.size());
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[1], 1.0f);
  EXPECT_FLOAT_EQ(out[2], std::pow(0.5f, 2.5f));
  EXPECT_EQ(out[3], 0.0f);  // 1e-50: below float
  EXPECT_EQ(out[4], 0.0f);
  EXPECT_FLOAT_EQ(out[5], std::pow(1.5f, 2.5f));  // n.h > 1 with a long normal
  batch_detail::pow_poly(xs.data(), 1e-3f, out.data(), xs.size());
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[4], std::pow(FLT_TRUE_MIN, 1e-3f));
  // Overflow gives inf, as powf.
  const float big = 3.0f;
  batch_detail::pow_poly(&big, 200.0f, out.data(), 1);
  EXPECT_EQ(out[0], INFINITY);
  batch_detail::pow_int(&big, 128.0f, out.data(), 1);
  EXPECT_EQ(out[0], INFINITY);
  batch_detail::pow_int(xs.data(), 7.0f, out.data(), xs.size());
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[1], 1.0f);
  EXPECT_EQ(out[2], 0.0078125f);  // 0.5^7 exactly
}

}  // namespace
}  // namespace glint::shade
