// The shading-model traits table and the lighting kernel's per-light hook.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "glint/shade/lighting.h"
#include "glint/shade/model.h"

namespace glint::shade {
namespace {

TEST(ModelTraits, OneRowPerModelInEnumOrder) {
  ASSERT_EQ(kModels.size(), 7u);
  for (size_t i = 0; i < kModels.size(); ++i) EXPECT_EQ(size_t(kModels[i].model), i);
  EXPECT_EQ(traits(ShadingModel::flat).lit_at, LitAt::face);
  EXPECT_EQ(traits(ShadingModel::flat).fetch, Fetch::face);
  EXPECT_EQ(traits(ShadingModel::flat_provoking).lit_at, LitAt::vertex);
  EXPECT_EQ(traits(ShadingModel::flat_provoking).fetch, Fetch::provoking);
  EXPECT_EQ(traits(ShadingModel::gouraud).lit_at, LitAt::vertex);
  EXPECT_EQ(traits(ShadingModel::gouraud).fetch, Fetch::interpolated);
  EXPECT_EQ(traits(ShadingModel::phong).lit_at, LitAt::sample);
  EXPECT_EQ(traits(ShadingModel::phong).specular, SpecularModel::reflection);
  EXPECT_EQ(traits(ShadingModel::blinn_phong).lit_at, LitAt::sample);
  EXPECT_EQ(traits(ShadingModel::blinn_phong).specular, SpecularModel::blinn);
  EXPECT_EQ(traits(ShadingModel::blinn_phong).name, "blinn_phong");
}

// A few points, lights of every kind (attenuated spot, point, directional), unequal
// shininess: enough for every branch of the kernel.
struct Rig {
  std::vector<EyeLight> lights;
  LightingInputs in;
  Material m;
  std::vector<float> px, py, pz, nx, ny, nz;
  PointBatch batch() const {
    return {px.data(), py.data(), pz.data(), nx.data(), ny.data(), nz.data(), px.size()};
  }
};

Rig make_rig(bool local_viewer, vec3 shininess, size_t count) {
  Rig r;
  const mat4 view = glm::lookAt(vec3(0, 1, 5), vec3(0), vec3(0, 1, 0));
  Light spot;
  spot.type = LightType::spot;
  spot.position = vec3(1, 3, 2);
  spot.direction = glm::normalize(vec3(-0.3f, -1, -0.5f));
  spot.cutoff_deg = 40;
  spot.exponent = 7.5f;
  spot.quadratic_attenuation = 0.05f;
  spot.ambient = vec3(0.05f);
  Light point;
  point.position = vec3(-2, 1, 1);
  point.diffuse = vec3(0.5f, 0.3f, 0.2f);
  point.linear_attenuation = 0.2f;
  Light sun;
  sun.type = LightType::directional;
  sun.direction = glm::normalize(vec3(1, -1, -1));
  sun.specular = vec3(0.7f);
  for (const Light& l : {spot, point, sun}) r.lights.push_back(to_eye(l, view));
  r.in.scene_ambient = vec3(0.2f);
  r.in.local_viewer = local_viewer;
  r.in.lights = r.lights;
  r.m.ambient = vec3(0.2f, 0.1f, 0.1f);
  r.m.diffuse = vec3(0.7f, 0.4f, 0.3f);
  r.m.specular = vec3(1.0f, 0.9f, 0.8f);
  r.m.emission = vec3(0.01f, 0.0f, 0.02f);
  r.m.shininess = shininess;
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  for (size_t i = 0; i < count; ++i) {
    const vec3 p = vec3(view * vec4(g(rng), g(rng), g(rng), 1.0f));
    const vec3 n = glm::normalize(vec3(g(rng), g(rng), g(rng)) + vec3(0, 0, 0.5f));
    r.px.push_back(p.x), r.py.push_back(p.y), r.pz.push_back(p.z);
    r.nx.push_back(n.x), r.ny.push_back(n.y), r.nz.push_back(n.z);
  }
  return r;
}

// GL's sum, written against the hook in light_batch's order of operations.
class GlSum : public LightHook {
 public:
  GlSum(const Material& m, const LightingInputs& in, size_t n) : m_(m) {
    const vec3 base = m.emission + m.ambient * in.scene_ambient;
    r.assign(n, base.x), g.assign(n, base.y), b.assign(n, base.z);
  }
  void add_light(size_t, const EyeLight& l, const LightFactors& f) override {
    ++calls;
    const vec3 a = m_.ambient * l.ambient, d = m_.diffuse * l.diffuse, s = m_.specular * l.specular;
    for (size_t i = 0; i < f.count; ++i) {
      const float ndl = f.n_dot_l[i], k = f.k[i];
      const bool lit = ndl > 0.0f;
      float cr = a.x, cg = a.y, cb = a.z;
      if (lit) cr = cr + ndl * d.x, cg = cg + ndl * d.y, cb = cb + ndl * d.z;
      if (lit && f.specular[0])
        cr = cr + f.specular[0][i] * s.x, cg = cg + f.specular[1][i] * s.y,
        cb = cb + f.specular[2][i] * s.z;
      const size_t j = f.first + i;
      r[j] += k != 0.0f ? k * cr : 0.0f;
      g[j] += k != 0.0f ? k * cg : 0.0f;
      b[j] += k != 0.0f ? k * cb : 0.0f;
    }
  }
  std::vector<float> r, g, b;
  size_t calls = 0;

 private:
  const Material& m_;
};

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(LightHook, SummingTheFactorsAsGlReproducesLightBatchBitForBit) {
  for (bool local : {false, true})
    for (SpecularModel model : {SpecularModel::blinn, SpecularModel::reflection})
      for (vec3 shininess : {vec3(0.0f), vec3(20.0f), vec3(12.5f, 3.0f, 80.0f)}) {
        const Rig rig = make_rig(local, shininess, 150);  // 3 blocks, the last one partial
        const size_t n = rig.px.size();
        std::vector<float> r(n), g(n), b(n);
        light_batch(rig.in, rig.m, rig.batch(), model, r.data(), g.data(), b.data());
        GlSum sum(rig.m, rig.in, n);
        light_batch_factors(rig.in, rig.m, rig.batch(), model, sum);
        EXPECT_EQ(sum.calls, 3u * rig.lights.size());
        EXPECT_TRUE(same_bits(sum.r, r) && same_bits(sum.g, g) && same_bits(sum.b, b))
            << "local " << local << " model " << int(model) << " shininess " << shininess.x;
      }
}

TEST(LightHook, FactorsAreTheEquationsTerms) {
  // One point straight below a directional light: n.L = 1, k = 1, (n.h)^s with h = (L+v)/|L+v|.
  LightingInputs in;
  Light sun;
  sun.type = LightType::directional;
  sun.direction = vec3(0, 0, -1);  // towards -z: to_light = +z, the eye's axis
  const EyeLight l = to_eye(sun, mat4(1.0f));
  in.lights = {&l, 1};
  Material m;
  m.specular = vec3(1.0f);
  m.shininess = vec3(10.0f);
  const float p[1] = {0}, nz[1] = {1}, zero[1] = {0};
  struct Probe : LightHook {
    float ndl = -2, k = -2, spec = -2;
    void add_light(size_t, const EyeLight&, const LightFactors& f) override {
      ndl = f.n_dot_l[0], k = f.k[0], spec = f.specular[0][0];
    }
  } probe;
  light_batch_factors(in, m, {p, p, p, zero, zero, nz, 1}, SpecularModel::blinn, probe);
  EXPECT_EQ(probe.ndl, 1.0f);
  EXPECT_EQ(probe.k, 1.0f);
  EXPECT_NEAR(probe.spec, 1.0f, 1e-6f);  // h = +z: (n.h)^10 = 1
}

TEST(ModelTraits, GlModelsAreTheClampedFixedFunctionEquation) {
  const Rig rig = make_rig(false, vec3(20.0f), 70);
  const size_t n = rig.px.size();
  for (const ModelTraits& t : kModels) {
    if (t.model == ShadingModel::gooch || t.model == ShadingModel::cel) continue;  // not GL
    std::vector<float> r(n), g(n), b(n), er(n), eg(n), eb(n);
    const ShadeContext ctx{&rig.in, true};
    t.shade(ctx, {rig.batch(), &rig.m}, {r.data(), g.data(), b.data()});
    light_batch(rig.in, rig.m, rig.batch(), t.specular, er.data(), eg.data(), eb.data());
    for (size_t i = 0; i < n; ++i) {
      const vec3 c = glm::clamp(vec3(er[i], eg[i], eb[i]), vec3(0.0f), vec3(1.0f));
      ASSERT_EQ(vec3(r[i], g[i], b[i]), c) << t.name << " " << i;
    }
  }
}

}  // namespace
}  // namespace glint::shade
