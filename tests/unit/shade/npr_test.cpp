// Gooch and cel shading on hand-built inputs (npr.md §4.1, §4.4), to 1e-6.
#include <gtest/gtest.h>

#include <cmath>

#include "glint/shade/lighting.h"
#include "glint/shade/model.h"
#include "glint/shade/npr.h"

namespace glint::shade {
namespace {

constexpr float kTol = 1e-6f;

void expect_near(vec3 got, vec3 want) {
  EXPECT_NEAR(got.r, want.r, kTol);
  EXPECT_NEAR(got.g, want.g, kTol);
  EXPECT_NEAR(got.b, want.b, kTol);
}

// Eye space is world space (identity view); the light comes from +z unless said otherwise.
EyeLight sun(vec3 travel = vec3(0, 0, -1), vec3 diffuse = vec3(1.0f)) {
  Light l;
  l.type = LightType::directional;
  l.direction = travel;
  l.diffuse = diffuse;
  return to_eye(l, mat4(1.0f));
}

// Shades one point at the origin with normal n through the model's table row.
vec3 shade_one(ShadingModel model, const Material& m, std::span<const EyeLight> lights, vec3 n,
               bool clamp = false) {
  LightingInputs in;
  in.scene_ambient = vec3(0.1f, 0.2f, 0.3f);
  in.lights = lights;
  const float px = 0, py = 0, pz = 0, nx = n.x, ny = n.y, nz = n.z;
  float r = -1, g = -1, b = -1;
  traits(model).shade({&in, clamp}, {{&px, &py, &pz, &nx, &ny, &nz, 1}, &m}, {&r, &g, &b});
  return {r, g, b};
}

TEST(Gooch, PaperTonesFromTheDiffuseColour) {
  const GoochTones t = gooch_paper_tones(vec3(0.5f, 0.25f, 1.0f));
  expect_near(t.cool, vec3(0.1f, 0.05f, 0.4f + 0.2f));
  expect_near(t.warm, vec3(0.4f + 0.3f, 0.4f + 0.15f, 0.6f));
  Material m;
  m.diffuse = vec3(0.5f, 0.25f, 1.0f);
  expect_near(gooch_tones(m).warm, t.warm);  // unset: the paper's defaults
  m.gooch = GoochTones{vec3(0, 0, 1), vec3(1, 1, 0)};
  expect_near(gooch_tones(m).cool, vec3(0, 0, 1));
}

TEST(Gooch, WarmFacesTheLight) {
  const GoochTones t{vec3(0.0f, 0.0f, 0.6f), vec3(0.6f, 0.6f, 0.0f)};
  expect_near(gooch_mix(t, 1.0f), t.warm);
  expect_near(gooch_mix(t, -1.0f), t.cool);
  expect_near(gooch_mix(t, 0.0f), vec3(0.3f, 0.3f, 0.3f));
  expect_near(gooch_mix(t, 0.6f), vec3(0.48f, 0.48f, 0.12f));  // t = 0.8
}

TEST(Gooch, ModelWithOneLightIsTheLectureForm) {
  Material m;
  m.gooch = GoochTones{vec3(0.0f, 0.0f, 0.6f), vec3(0.6f, 0.6f, 0.0f)};
  m.emission = vec3(0.01f, 0.02f, 0.03f);
  const EyeLight l = sun();
  // n.l = 0.6: t = 0.8, C = e + 0.8·warm + 0.2·cool (no ambient term, no highlight: s_m = 0).
  const vec3 n(0.8f, 0.0f, 0.6f);
  expect_near(shade_one(ShadingModel::gooch, m, {&l, 1}, n), vec3(0.49f, 0.50f, 0.15f));
  // Facing away (n.l = -0.6): t = 0.2, still shaded (cool), no highlight.
  expect_near(shade_one(ShadingModel::gooch, m, {&l, 1}, vec3(-0.8f, 0.0f, -0.6f)),
              vec3(0.01f + 0.12f, 0.02f + 0.12f, 0.03f + 0.48f));
}

TEST(Gooch, PhongHighlightAndSeveralLightsAdd) {
  Material m;
  m.gooch = GoochTones{vec3(0.0f, 0.0f, 0.4f), vec3(0.4f, 0.4f, 0.0f)};
  m.specular = vec3(0.5f);
  m.shininess = vec3(8.0f);
  // Light along the normal and the eye: r = v, (r.v)^8 = 1, highlight 0.5·1.
  // A second light from +x with diffuse 0.5 (n.l = 0: t = 1/2, no highlight).
  const EyeLight lights[2] = {sun(), sun(vec3(-1, 0, 0), vec3(0.5f))};
  const vec3 c = shade_one(ShadingModel::gooch, m, lights, vec3(0, 0, 1));
  expect_near(c, vec3(0.4f + 0.5f + 0.5f * 0.2f, 0.4f + 0.5f + 0.5f * 0.2f, 0.5f + 0.5f * 0.2f));
  expect_near(shade_one(ShadingModel::gooch, m, lights, vec3(0, 0, 1), true),
              vec3(1.0f, 1.0f, 0.6f));
}

TEST(Gooch, ALightOutsideItsConeAddsNothing) {
  Material m;
  m.gooch = GoochTones{vec3(0.0f, 0.0f, 0.4f), vec3(0.4f, 0.4f, 0.0f)};
  Light s;
  s.type = LightType::spot;
  s.position = vec3(0, 0, 2);
  s.direction = vec3(1, 0, 0);  // the cone points away from the origin
  s.cutoff_deg = 20;
  const EyeLight l = to_eye(s, mat4(1.0f));
  expect_near(shade_one(ShadingModel::gooch, m, {&l, 1}, vec3(0, 0, 1)), vec3(0.0f));
}

TEST(Cel, EqualBands) {
  CelRamp r;
  r.bands = 3;
  EXPECT_EQ(cel_band(r, 0.0f), 0);
  EXPECT_EQ(cel_band(r, 0.3f), 0);
  EXPECT_EQ(cel_band(r, 0.34f), 1);
  EXPECT_EQ(cel_band(r, 0.6f), 1);
  EXPECT_EQ(cel_band(r, 0.7f), 2);
  EXPECT_EQ(cel_band(r, 1.0f), 3);
  expect_near(cel_diffuse(r, vec3(0.9f, 0.6f, 0.3f), 0.5f), vec3(0.3f, 0.2f, 0.1f));
}

TEST(Cel, ThresholdsPickThePalette) {
  CelRamp r;
  r.thresholds = {0.3f, 0.7f};
  r.palette = {vec3(0.1f), vec3(0.5f, 0.4f, 0.3f), vec3(0.9f)};
  EXPECT_EQ(cel_band(r, 0.29f), 0);
  EXPECT_EQ(cel_band(r, 0.3f), 1);  // a threshold belongs to the band above it
  EXPECT_EQ(cel_band(r, 0.69f), 1);
  EXPECT_EQ(cel_band(r, 0.95f), 2);
  expect_near(cel_diffuse(r, vec3(1.0f), 0.5f), vec3(0.5f, 0.4f, 0.3f));
}

TEST(Cel, ModelQuantisesEachLightAndThresholdsTheHighlight) {
  Material m;
  m.ambient = vec3(0.2f);
  m.diffuse = vec3(0.9f, 0.6f, 0.3f);
  m.specular = vec3(1.0f);
  m.shininess = vec3(16.0f);
  m.cel.bands = 4;
  Light key;
  key.type = LightType::directional;
  key.direction = vec3(0, 0, -1);
  key.ambient = vec3(0.1f);
  const EyeLight l = to_eye(key, mat4(1.0f));
  const vec3 base = m.ambient * vec3(0.1f, 0.2f, 0.3f) + m.ambient * vec3(0.1f);
  // n.l = 0.6: band floor(2.4) = 2 of 4 -> k_d/2. The half vector is +z: n.h = 0.6,
  // 0.6^16 = 2.8e-4 < 0.5: no highlight.
  expect_near(shade_one(ShadingModel::cel, m, {&l, 1}, vec3(0.8f, 0.0f, 0.6f)),
              base + vec3(0.45f, 0.3f, 0.15f));
  // n.l = 1: band 4 (full k_d) and (n.h)^16 = 1 > 0.5: the full highlight.
  expect_near(shade_one(ShadingModel::cel, m, {&l, 1}, vec3(0, 0, 1)),
              base + m.diffuse + vec3(1.0f));
  // Facing away: ambient only.
  expect_near(shade_one(ShadingModel::cel, m, {&l, 1}, vec3(0, 0, -1)), base);
}

TEST(Cel, StepIsARampOverTheFootprint) {
  EXPECT_NEAR(cel_step(0.5f, 0.5f, 0.2f), 0.5f, kTol);  // on the threshold: the midpoint
  EXPECT_NEAR(cel_step(0.6f, 0.5f, 0.2f), 1.0f, kTol);  // at t + w/2: the upper band
  EXPECT_NEAR(cel_step(0.4f, 0.5f, 0.2f), 0.0f, kTol);  // at t - w/2: the lower band
  EXPECT_NEAR(cel_step(0.55f, 0.5f, 0.2f), 0.75f, kTol);
  EXPECT_EQ(cel_step(0.5f, 0.5f, 0.0f), 1.0f);  // w = 0: the hard step, t in the band above
  EXPECT_EQ(cel_step(0.49f, 0.5f, 0.0f), 0.0f);
  EXPECT_EQ(cel_step(0.5f, 0.5f, NAN), 1.0f);  // no usable footprint: hard
  EXPECT_NEAR(cel_specular_step(0.5f, 0.2f), 0.5f, kTol);
  EXPECT_EQ(cel_specular_step(0.5f, 0.0f), 0.0f);  // hard highlight: strictly above 0.5
  EXPECT_EQ(cel_specular_step(0.51f, 0.0f), 1.0f);
}

TEST(Cel, SmoothDiffuseBlendsAdjacentBands) {
  CelRamp r;
  r.bands = 3;
  const vec3 kd(0.9f, 0.6f, 0.3f);
  const float third = 1.0f / 3.0f;
  expect_near(cel_diffuse_smooth(r, kd, third, 0.1f), kd * (0.5f / 3.0f));
  expect_near(cel_diffuse_smooth(r, kd, third + 0.05f, 0.1f), kd / 3.0f);
  expect_near(cel_diffuse_smooth(r, kd, 1.0f, 0.1f), kd);  // the top edge stays hard
  for (float x : {0.0f, 0.2f, third, 0.5f, 0.7f, 1.0f})
    EXPECT_EQ(cel_diffuse_smooth(r, kd, x, 0.0f), cel_diffuse(r, kd, x)) << x;
  CelRamp p;
  p.thresholds = {0.3f, 0.7f};
  p.palette = {vec3(0.1f), vec3(0.5f, 0.4f, 0.3f), vec3(0.9f)};
  expect_near(cel_diffuse_smooth(p, vec3(1.0f), 0.3f, 0.2f), vec3(0.3f, 0.25f, 0.2f));
  expect_near(cel_diffuse_smooth(p, vec3(1.0f), 0.5f, 0.2f), vec3(0.5f, 0.4f, 0.3f));
  expect_near(cel_diffuse_smooth(p, vec3(1.0f), 0.75f, 0.2f), vec3(0.8f, 0.775f, 0.75f));
}

TEST(Cel, ModelSmoothsEdgesWithTheFootprint) {
  Material m;
  m.ambient = vec3(0.0f);
  m.diffuse = vec3(0.8f, 0.4f, 0.2f);
  m.specular = vec3(1.0f);
  m.shininess = vec3(1.0f);  // the highlight factor is n.h = n.z, thresholded at 0.5 too
  m.cel.bands = 4;
  Light key;
  key.type = LightType::directional;
  key.direction = vec3(0, 0, -1);
  const EyeLight l = to_eye(key, mat4(1.0f));
  LightingInputs in;
  in.scene_ambient = vec3(0.0f);
  in.lights = {&l, 1};
  // n.l = n.h = 0.5 at the point, 0.9 one pixel right, 0.3 one pixel down: w = 0.4 + 0.2.
  auto normal = [](float z) { return vec3(std::sqrt(1.0f - z * z), 0.0f, z); };
  const vec3 n = normal(0.5f), nr = normal(0.9f), nd = normal(0.3f);
  const float zero = 0.0f;
  const PointBatch right{&zero, &zero, &zero, &nr.x, &nr.y, &nr.z, 1};
  const PointBatch down{&zero, &zero, &zero, &nd.x, &nd.y, &nd.z, 1};
  const PointBatch at{&zero, &zero, &zero, &n.x, &n.y, &n.z, 1};
  float r = -1, g = -1, b = -1;
  traits(ShadingModel::cel).shade({&in, false}, {at, &m, &right, &down}, {&r, &g, &b});
  // Steps at 1/4, 1/2, 3/4: (0.25/0.6 + 0.5) + 0.5 + (-0.25/0.6 + 0.5) = 1.5 of 4 bands; the
  // highlight on its threshold: half of it.
  expect_near(vec3(r, g, b), m.diffuse * 0.375f + vec3(0.5f));
  // Without the footprint: the hard bands (2 of 4) and no highlight (0.5 is not above 0.5).
  traits(ShadingModel::cel).shade({&in, false}, {at, &m}, {&r, &g, &b});
  expect_near(vec3(r, g, b), m.diffuse * 0.5f);
  EXPECT_TRUE(traits(ShadingModel::cel).needs_footprint);
  EXPECT_FALSE(traits(ShadingModel::phong).needs_footprint);
}

}  // namespace
}  // namespace glint::shade
