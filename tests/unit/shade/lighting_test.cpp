#include "glint/shade/lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace glint::shade {
namespace {

constexpr double kTol = 1e-6;

// Relative where the value is large, absolute near 0.
void expect_rgb(vec3 got, glm::dvec3 want, const char* what = "") {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(got[i], want[i], kTol * std::max(1.0, std::abs(want[i])))
        << what << " [" << i << "]";
}

// The scene used by most tests, eye space (view = identity): a point p on a surface facing
// the viewer (n = +z), the light 2 units away along L = (0.6, 0, 0.8), so n.L = 0.8, and the
// infinite-viewer half vector h = normalize(L + z) = (0.6, 0, 1.8)/√3.6, n.h = √0.9.
const vec3 kP(0.0f, 0.0f, -5.0f);
const vec3 kN(0.0f, 0.0f, 1.0f);
const vec3 kL(0.6f, 0.0f, 0.8f);
constexpr double kNdotL = 0.8;
const double kNdotH = std::sqrt(0.9);

Material material() {
  Material m;
  m.ambient = {0.2f, 0.3f, 0.4f};
  m.diffuse = {0.5f, 0.6f, 0.7f};
  m.specular = {0.8f, 0.9f, 1.0f};
  m.emission = {0.01f, 0.02f, 0.03f};
  m.shininess = vec3(10.0f);
  return m;
}

Light base_light(LightType type) {
  Light l;
  l.type = type;
  l.ambient = {0.1f, 0.2f, 0.3f};
  l.diffuse = {0.9f, 0.8f, 0.7f};
  l.specular = {0.5f, 0.5f, 0.5f};
  return l;
}

Light point_light(vec3 p = kP, vec3 to_light = kL, float dist = 2.0f) {
  Light l = base_light(LightType::point);
  l.position = p + dist * to_light;
  return l;
}

Light directional_light(vec3 to_light = kL) {
  Light l = base_light(LightType::directional);
  l.direction = -to_light;  // the direction it travels
  return l;
}

const glm::dvec3 kSceneAmbient(0.2, 0.2, 0.2);
const glm::dvec3 kMa(0.2, 0.3, 0.4), kMd(0.5, 0.6, 0.7), kMs(0.8, 0.9, 1.0), kMe(0.01, 0.02, 0.03);
const glm::dvec3 kLa(0.1, 0.2, 0.3), kLd(0.9, 0.8, 0.7), kLs(0.5, 0.5, 0.5);

struct Expected {
  glm::dvec3 emission, ambient, diffuse, specular;
  glm::dvec3 total() const { return emission + ambient + diffuse + specular; }
};

// The equation for the one light of these tests, with its factors given analytically.
Expected expected(double k, double n_dot_l, double spec) {
  Expected e;
  e.emission = kMe;
  e.ambient = kMa * kSceneAmbient + k * kMa * kLa;
  e.diffuse = k * std::max(n_dot_l, 0.0) * kMd * kLd;
  e.specular = n_dot_l > 0 ? k * spec * kMs * kLs : glm::dvec3(0.0);
  return e;
}

struct Rig {
  std::vector<EyeLight> lights;
  LightingInputs in;
  explicit Rig(const std::vector<Light>& ls, const mat4& view = mat4(1.0f), bool local = false) {
    for (const Light& l : ls) lights.push_back(to_eye(l, view));
    in.scene_ambient = vec3(0.2f);
    in.local_viewer = local;
    in.lights = lights;
  }
};

void expect_terms(const Rig& s, const Material& m, vec3 p, vec3 n, SpecularModel model,
                  const Expected& want) {
  const LightTerms t = light_terms(s.in, m, p, n, model, 0);
  expect_rgb(t.emission, want.emission, "emission");
  expect_rgb(t.ambient, want.ambient, "ambient");
  expect_rgb(t.diffuse, want.diffuse, "diffuse");
  expect_rgb(t.specular, want.specular, "specular");
  expect_rgb(light_point(s.in, m, p, n, model), want.total(), "light_point");
}

TEST(Lighting, PointLightEveryTerm) {
  const Rig s({point_light()});
  expect_terms(s, material(), kP, kN, SpecularModel::blinn,
               expected(1.0, kNdotL, std::pow(kNdotH, 10.0)));
  const LightTerms t = light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0);
  EXPECT_NEAR(t.focus_n_dot_l, kNdotL, kTol);
  EXPECT_EQ(t.focus_spot, 1.0f);
  EXPECT_EQ(t.focus_attenuation, 1.0f);
  // (√0.9)^10 = 0.9^5
  EXPECT_NEAR(t.specular.z, 0.59049 * 1.0 * 0.5, kTol);
}

TEST(Lighting, DirectionalLightEveryTerm) {
  Light l = directional_light();
  const Rig s({l});
  EXPECT_FALSE(s.lights[0].positional);
  expect_terms(s, material(), kP, kN, SpecularModel::blinn,
               expected(1.0, kNdotL, std::pow(kNdotH, 10.0)));
  // The same at any distance: no attenuation, even when attenuation is set on it.
  l.constant_attenuation = 4.0f;
  const Rig far({l});
  EXPECT_FALSE(far.lights[0].attenuated);
  expect_terms(far, material(), vec3(30, -20, -400), kN, SpecularModel::blinn,
               expected(1.0, kNdotL, std::pow(kNdotH, 10.0)));
}

TEST(Lighting, SpotLightEveryTerm) {
  // The cone axis is 30° off the line to the point: s = cos 30°; exponent 2 -> 0.75.
  Light l = point_light();
  l.type = LightType::spot;
  l.cutoff_deg = 45.0f;
  l.exponent = 2.0f;
  const double a = glm::radians(30.0);
  // -L rotated by 30° about y.
  const glm::dvec3 mL(-0.6, 0, -0.8);
  l.direction = vec3(glm::dvec3(mL.x * std::cos(a) + mL.z * std::sin(a), 0,
                                -mL.x * std::sin(a) + mL.z * std::cos(a)));
  const Rig s({l});
  expect_terms(s, material(), kP, kN, SpecularModel::blinn,
               expected(0.75, kNdotL, std::pow(kNdotH, 10.0)));
  const LightTerms t = light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0);
  EXPECT_NEAR(t.focus_spot, 0.75, kTol);
  EXPECT_NEAR(s.lights[0].cos_cutoff, std::cos(glm::radians(45.0)), 1e-7);
}

// A spot straight above p along +z, so L = (0, 0, 1) exactly and s = -dot(L, axis) = -axis.z
// exactly in float: the cone test can be put exactly on its edge.
EyeLight exact_spot(float cos_cutoff, float exponent) {
  EyeLight e = to_eye(point_light(kP, vec3(0, 0, 1), 2.0f), mat4(1.0f));
  e.spot = true;
  e.spot_direction = vec3(0.6f, 0.0f, -0.8f);  // s = 0.8f
  e.cos_cutoff = cos_cutoff;
  e.spot_exponent = exponent;
  return e;
}

TEST(Lighting, SpotCutoffEdgeIsStrict) {
  const Material m = material();
  auto spot_of = [&](float cos_cutoff) {
    const EyeLight e = exact_spot(cos_cutoff, 3.0f);
    LightingInputs in;
    in.lights = std::span(&e, 1);
    return light_terms(in, m, kP, kN, SpecularModel::blinn, 0).focus_spot;
  };
  EXPECT_NEAR(spot_of(std::nextafter(0.8f, 0.0f)), std::pow(0.8, 3.0), kTol);  // just inside
  EXPECT_EQ(spot_of(0.8f), 0.0f);                                              // on the edge
  EXPECT_EQ(spot_of(std::nextafter(0.8f, 1.0f)), 0.0f);                        // just outside

  // Outside the cone nothing is added, not even the light's ambient.
  const EyeLight e = exact_spot(0.8f, 3.0f);
  LightingInputs in;
  in.lights = std::span(&e, 1);
  expect_rgb(light_point(in, m, kP, kN, SpecularModel::blinn), kMe + kMa * kSceneAmbient);
}

TEST(Lighting, SpotCutoffByAngle) {
  // Cutoff 30°: points at 29.9° and 30.1° off the axis.
  for (double deg : {29.9, 30.1}) {
    Light l = base_light(LightType::spot);
    l.position = vec3(0.0f);
    l.direction = vec3(0, 0, -1);
    l.cutoff_deg = 30.0f;
    l.exponent = 0.0f;
    const Rig s({l});
    const double a = glm::radians(deg);
    const vec3 p(glm::dvec3(5 * std::sin(a), 0, -5 * std::cos(a)));
    const float spot = light_terms(s.in, material(), p, kN, SpecularModel::blinn, 0).focus_spot;
    EXPECT_EQ(spot, deg < 30 ? 1.0f : 0.0f) << deg;
  }
  // Cutoff 90: Mesa clamps cos to 0, a point exactly sideways (s = 0) is outside.
  Light l = base_light(LightType::spot);
  l.cutoff_deg = 90.0f;
  const Rig s({l});
  EXPECT_EQ(s.lights[0].cos_cutoff, 0.0f);
  EXPECT_EQ(light_terms(s.in, material(), vec3(3, 0, 0), kN, SpecularModel::blinn, 0).focus_spot,
            0.0f);
  EXPECT_EQ(light_terms(s.in, material(), vec3(3, 0, -1), kN, SpecularModel::blinn, 0).focus_spot,
            1.0f);
}

TEST(Lighting, SpotOnDirectionalLightIsEvaluated) {
  // GL allows a cutoff on a directional light: s = dot(-L, axis) with the same vector gives 1.
  Light l = directional_light();
  l.cutoff_deg = 30.0f;
  l.exponent = 5.0f;
  const Rig s({l});
  EXPECT_TRUE(s.lights[0].spot);
  EXPECT_NEAR(light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0).focus_spot, 1.0, 1e-6);
  // An axis pointing elsewhere puts everything outside the cone.
  EyeLight e = s.lights[0];
  e.spot_direction = vec3(1, 0, 0);
  LightingInputs in;
  in.lights = std::span(&e, 1);
  EXPECT_EQ(light_terms(in, material(), kP, kN, SpecularModel::blinn, 0).focus_spot, 0.0f);
}

TEST(Lighting, Attenuation) {
  struct Case {
    float kc, kl, kq;
    double att;
  };
  // d = 2: 1 / (kc + 2 kl + 4 kq)
  const Case cases[] = {{1, 0, 0, 1.0},
                        {2, 0, 0, 0.5},
                        {0, 1, 0, 0.5},
                        {0, 0, 1, 0.25},
                        {0.5f, 0.25f, 0.125f, 1 / 1.5},
                        {1, 0.5f, 0.25f, 1 / 3.0}};
  for (const Case& c : cases) {
    Light l = point_light();
    l.constant_attenuation = c.kc;
    l.linear_attenuation = c.kl;
    l.quadratic_attenuation = c.kq;
    const Rig s({l});
    EXPECT_EQ(s.lights[0].attenuated, !(c.kc == 1 && c.kl == 0 && c.kq == 0));
    const LightTerms t = light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0);
    EXPECT_NEAR(t.focus_attenuation, c.att, kTol) << c.kc << " " << c.kl << " " << c.kq;
    expect_terms(s, material(), kP, kN, SpecularModel::blinn,
                 expected(c.att, kNdotL, std::pow(kNdotH, 10.0)));
  }
}

TEST(Lighting, RangeWindowBelowAtAndBeyondTheRange) {
  // The light 2 units straight above the point (d = 2 exactly, L = n = h = +z), glTF's
  // inverse square [0 0 1]: att = 1/4 · clamp(1 - (2/range)^4, 0, 1)^2.
  struct Case {
    float range;
    double window;
  };
  const Case cases[] = {
      {4.0f, 0.87890625},                 // (1 - 1/16)^2
      {2.5f, 0.5904 * 0.5904},            // (1 - 0.8^4)^2 = 0.34857216
      {1e6f, 1.0},                        // far: 1 to float precision
      {2.0f, 0.0},                        // at the range: nothing
      {std::nextafter(2.0f, 0.0f), 0.0},  // just beyond it
      {1.5f, 0.0},                        // beyond
  };
  for (const Case& c : cases) {
    Light l = point_light(kP, vec3(0, 0, 1), 2.0f);
    l.constant_attenuation = 0.0f;
    l.quadratic_attenuation = 1.0f;
    l.range = c.range;
    const Rig s({l});
    EXPECT_TRUE(s.lights[0].ranged);
    const LightTerms t = light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0);
    EXPECT_NEAR(t.focus_attenuation, 0.25 * c.window, kTol) << c.range;
    expect_terms(s, material(), kP, kN, SpecularModel::blinn, expected(0.25 * c.window, 1, 1));
    // A spot light with the same range multiplies the window with its cone factor.
    l.type = LightType::spot;
    l.direction = vec3(0.6f, 0.0f, -0.8f);  // c = 0.8 at the point
    l.cutoff_deg = 45.0f;
    l.exponent = 2.0f;
    const Rig spot({l});
    expect_terms(spot, material(), kP, kN, SpecularModel::blinn,
                 expected(0.25 * c.window * 0.64, 1, 1));
  }
  // Without a range, and for a directional light, there is no window.
  const Rig none({point_light()});
  EXPECT_FALSE(none.lights[0].ranged);
  Light sun = directional_light();
  sun.range = 1.0f;
  const Rig dir({sun});
  EXPECT_FALSE(dir.lights[0].ranged);
  expect_terms(dir, material(), kP, kN, SpecularModel::blinn,
               expected(1.0, kNdotL, std::pow(kNdotH, 10.0)));
}

TEST(Lighting, AttenuatedSpotMultipliesBoth) {
  Light l = point_light();
  l.type = LightType::spot;
  l.direction = -kL;
  l.cutoff_deg = 10.0f;
  l.exponent = 7.0f;
  l.quadratic_attenuation = 1.0f;  // 1 / (1 + 4)
  const Rig s({l});
  expect_terms(s, material(), kP, kN, SpecularModel::blinn,
               expected(0.2, kNdotL, std::pow(kNdotH, 10.0)));
}

TEST(Lighting, LocalViewerVersusInfiniteViewer) {
  // p = (3, 0, -4): v = normalize(-p) = (-0.6, 0, 0.8), so with L = (0.6, 0, 0.8) the local
  // half vector is +z (n.h = 1), the infinite one is (0.6, 0, 1.8)/√3.6 (n.h = √0.9).
  const vec3 p(3, 0, -4);
  const Rig infinite({point_light(p)}, mat4(1.0f), false);
  const Rig local({point_light(p)}, mat4(1.0f), true);
  expect_terms(infinite, material(), p, kN, SpecularModel::blinn,
               expected(1.0, kNdotL, std::pow(kNdotH, 10.0)));
  expect_terms(local, material(), p, kN, SpecularModel::blinn, expected(1.0, kNdotL, 1.0));
  // A directional light uses the precomputed half vector only for the infinite viewer.
  const Rig dir_local({directional_light()}, mat4(1.0f), true);
  expect_terms(dir_local, material(), p, kN, SpecularModel::blinn, expected(1.0, kNdotL, 1.0));
}

TEST(Lighting, ReflectionVersusHalfVectorSpecular) {
  // r = 2(n.L)n - L = (-0.6, 0, 0.8). Infinite viewer: r.v = 0.8; local viewer at
  // p = (3, 0, -4): v = (-0.6, 0, 0.8), r.v = 1.
  const vec3 p(3, 0, -4);
  const Rig infinite({point_light(p)}, mat4(1.0f), false);
  const Rig local({point_light(p)}, mat4(1.0f), true);
  expect_terms(infinite, material(), p, kN, SpecularModel::reflection,
               expected(1.0, kNdotL, std::pow(0.8, 10.0)));
  expect_terms(local, material(), p, kN, SpecularModel::reflection, expected(1.0, kNdotL, 1.0));
  // The half vector's highlight is wider: 0.9^5 > 0.8^10.
  const float blinn =
      light_terms(infinite.in, material(), p, kN, SpecularModel::blinn, 0).specular.x;
  const float refl =
      light_terms(infinite.in, material(), p, kN, SpecularModel::reflection, 0).specular.x;
  EXPECT_GT(blinn, refl);
}

TEST(Lighting, PerChannelShininess) {
  Material m = material();
  m.shininess = {1.0f, 10.0f, 100.0f};
  const Rig s({point_light()});
  const LightTerms t = light_terms(s.in, m, kP, kN, SpecularModel::blinn, 0);
  expect_rgb(t.specular,
             glm::dvec3(std::pow(kNdotH, 1.0), std::pow(kNdotH, 10.0), std::pow(kNdotH, 100.0)) *
                 kMs * kLs);
  expect_rgb(
      light_point(s.in, m, kP, kN, SpecularModel::blinn),
      kMe + kMa * kSceneAmbient + kMa * kLa + kNdotL * kMd * kLd +
          glm::dvec3(std::pow(kNdotH, 1.0), std::pow(kNdotH, 10.0), std::pow(kNdotH, 100.0)) * kMs *
              kLs);
}

TEST(Lighting, ShininessZeroGivesFullSpecularWhereLit) {
  Material m = material();
  m.shininess = vec3(0.0f);
  for (auto model : {SpecularModel::blinn, SpecularModel::reflection}) {
    // Lit: x^0 = 1.
    const Rig lit({point_light()});
    expect_terms(lit, m, kP, kN, model, expected(1.0, kNdotL, 1.0));
    // Behind (n.L < 0) and grazing (n.L = 0): f_i = 0.
    const Rig behind({point_light(kP, vec3(0.6f, 0.0f, -0.8f))});
    expect_terms(behind, m, kP, kN, model, expected(1.0, -0.8, 1.0));
    const Rig grazing({point_light(kP, vec3(1, 0, 0))});
    expect_terms(grazing, m, kP, kN, model, expected(1.0, 0.0, 1.0));
  }
  // n.L > 0 but the viewer is behind the surface, so n.h < 0: still 1 (pow(0, 0) = 1, as
  // glref's `Sh == 0 ? 1 : pow(...)`); with shininess 1 it is 0.
  const vec3 p(2.0f, 0.0f, 1.0f);  // v = normalize(-p) = (-2, 0, -1)/√5
  const vec3 l_dir = glm::normalize(vec3(1.0f, 0.0f, 0.1f));
  const Rig behind_viewer({point_light(p, l_dir)}, mat4(1.0f), true);
  const double ndl = l_dir.z;
  expect_terms(behind_viewer, m, p, kN, SpecularModel::blinn, expected(1.0, ndl, 1.0));
  m.shininess = vec3(1.0f);
  expect_terms(behind_viewer, m, p, kN, SpecularModel::blinn, expected(1.0, ndl, 0.0));
}

TEST(Lighting, LightBehindTheSurfaceGivesAmbientOnly) {
  for (auto model : {SpecularModel::blinn, SpecularModel::reflection}) {
    Light l = point_light(kP, vec3(0.6f, 0.0f, -0.8f));
    l.linear_attenuation = 0.5f;  // the light's ambient is still attenuated: 1 / (1 + 1)
    const Rig s({l});
    const Expected want = expected(0.5, -0.8, 0.0);
    expect_terms(s, material(), kP, kN, model, want);
    EXPECT_EQ(want.diffuse, glm::dvec3(0.0));
    EXPECT_NEAR(light_terms(s.in, material(), kP, kN, model, 0).focus_n_dot_l, -0.8, kTol);
  }
}

TEST(Lighting, TwoSidedNegatedNormalGivesAmbientOnly) {
  // The caller negates n for a back face; a light in front of the front face is then behind.
  const Rig s({point_light()});
  const Expected front = expected(1.0, kNdotL, std::pow(kNdotH, 10.0));
  const Expected back = expected(1.0, -kNdotL, 0.0);
  expect_terms(s, material(), kP, kN, SpecularModel::blinn, front);
  expect_terms(s, material(), kP, -kN, SpecularModel::blinn, back);
  expect_rgb(light_point(s.in, material(), kP, -kN, SpecularModel::blinn),
             kMe + kMa * kSceneAmbient + kMa * kLa);
}

TEST(Lighting, NormalIsUsedAsGiven) {
  // GL does not renormalise: a normal of length 2 doubles n.L.
  Light l = point_light();
  l.specular = vec3(0.0f);
  const Rig s({l});
  const LightTerms t = light_terms(s.in, material(), kP, 2.0f * kN, SpecularModel::blinn, 0);
  expect_rgb(t.diffuse, 2.0 * kNdotL * kMd * kLd);
}

TEST(Lighting, EmissionAndSceneAmbientAreNeverAttenuated) {
  Light l = point_light();
  l.constant_attenuation = 1000.0f;
  const Rig s({l});
  const LightTerms t = light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0);
  expect_rgb(t.emission, kMe);
  expect_rgb(t.ambient, kMa * kSceneAmbient + 0.001 * kMa * kLa);
  const Rig none({});
  expect_rgb(light_point(none.in, material(), kP, kN, SpecularModel::blinn),
             kMe + kMa * kSceneAmbient);
}

TEST(Lighting, LightAtThePointIsFiniteEvenWithoutConstantAttenuation) {
  // d = 0: no direction (L = 0: ambient only), and kc = 0 would divide by zero.
  for (float kc : {1.0f, 0.0f}) {
    Light l = point_light(kP, kL, 0.0f);
    l.constant_attenuation = kc;
    l.linear_attenuation = 1.0f;
    const Rig s({l});
    const LightTerms t = light_terms(s.in, material(), kP, kN, SpecularModel::blinn, 0);
    EXPECT_EQ(t.focus_n_dot_l, 0.0f);
    EXPECT_EQ(t.diffuse, vec3(0.0f));
    EXPECT_EQ(t.specular, vec3(0.0f));
    const vec3 c = light_point(s.in, material(), kP, kN, SpecularModel::blinn);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(std::isnan(c[i]));
    if (kc == 1.0f)
      expect_rgb(c, kMe + kMa * kSceneAmbient + kMa * kLa);
    else
      EXPECT_GT(c.x, 1e30f);  // an infinitely bright light at the surface: clamps to 1
  }
  // A black ambient gives exactly the base colour, not NaN (finite × 0).
  Light l = point_light(kP, kL, 0.0f);
  l.ambient = vec3(0.0f);
  l.constant_attenuation = 0.0f;
  l.quadratic_attenuation = 1.0f;
  const Rig s({l});
  expect_rgb(light_point(s.in, material(), kP, kN, SpecularModel::blinn),
             kMe + kMa * kSceneAmbient);
}

TEST(Lighting, LightPointEqualsTheSumOfTheTerms) {
  // Eight lights of every kind at arbitrary places, both specular models, both viewers.
  const mat4 view = glm::lookAt(vec3(3, 4, 10), vec3(0, 0, 0), vec3(0, 1, 0));
  std::vector<Light> ls;
  for (int i = 0; i < 8; ++i) {
    Light l = base_light(LightType(i % 3));
    l.position = vec3(std::sin(i * 1.7f) * 6, std::cos(i * 0.9f) * 5, 4 + i);
    l.direction = glm::normalize(vec3(std::cos(i * 2.1f), -1.0f, -0.5f + 0.1f * i));
    if (l.type == LightType::spot) {
      l.direction = glm::normalize(-l.position);
      l.cutoff_deg = 40.0f + i;
      l.exponent = float(i);
    }
    l.ambient = vec3(0.05f * i);
    l.constant_attenuation = 1.0f;
    l.linear_attenuation = (i & 1) ? 0.05f : 0.0f;
    l.quadratic_attenuation = (i & 2) ? 0.01f : 0.0f;
    if (l.type == LightType::directional) l.linear_attenuation = l.quadratic_attenuation = 0;
    ls.push_back(l);
  }
  Material m = material();
  m.shininess = {8.0f, 16.0f, 24.0f};
  for (bool local : {false, true})
    for (auto model : {SpecularModel::blinn, SpecularModel::reflection})
      for (int k = 0; k < 50; ++k) {
        const Rig s(ls, view, local);
        const vec3 world(std::sin(k * 0.37f), std::cos(k * 0.61f), std::sin(k * 0.23f));
        const vec3 p = vec3(view * vec4(world, 1.0f));
        const vec3 n = glm::normalize(mat3(view) * world);
        const LightTerms t = light_terms(s.in, m, p, n, model, -1);
        const vec3 sum = t.emission + t.ambient + t.diffuse + t.specular;
        const vec3 c = light_point(s.in, m, p, n, model);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], sum[i], 1e-6f * std::max(1.0f, sum[i]));
        EXPECT_EQ(t.focus_n_dot_l, 0.0f);  // focus -1: nothing reported
      }
}

TEST(ToEye, RotatedViewMovesAWorldLight) {
  // 90° about +y: world (x, y, z) -> eye (z, y, -x); then 10 units back.
  const mat4 view = glm::translate(mat4(1.0f), vec3(0, 0, -10)) *
                    glm::rotate(mat4(1.0f), glm::radians(90.0f), vec3(0, 1, 0));
  Light point = base_light(LightType::point);
  point.position = vec3(0, 2, 5);
  const EyeLight p = to_eye(point, view);
  EXPECT_TRUE(p.positional);
  EXPECT_NEAR(p.position.x, 5, 1e-5);
  EXPECT_NEAR(p.position.y, 2, 1e-5);
  EXPECT_NEAR(p.position.z, -10, 1e-5);

  // A directional light travelling towards world -x sits at +x: towards it is world +x,
  // eye (0, 0, -1); translation does not move it.
  Light dir = base_light(LightType::directional);
  dir.direction = vec3(-3, 0, 0);  // not unit: normalised
  const EyeLight d = to_eye(dir, view);
  EXPECT_FALSE(d.positional);
  EXPECT_NEAR(d.to_light.x, 0, 1e-6);
  EXPECT_NEAR(d.to_light.y, 0, 1e-6);
  EXPECT_NEAR(d.to_light.z, -1, 1e-6);
  EXPECT_FALSE(d.spot);

  // A spot's axis is the direction it points: world -z -> eye (-1, 0, 0).
  Light spot = base_light(LightType::spot);
  spot.direction = vec3(0, 0, -2);
  spot.cutoff_deg = 60.0f;
  spot.exponent = 4.0f;
  const EyeLight s = to_eye(spot, view);
  EXPECT_TRUE(s.spot);
  EXPECT_NEAR(s.spot_direction.x, -1, 1e-6);
  EXPECT_NEAR(s.spot_direction.z, 0, 1e-6);
  EXPECT_NEAR(s.cos_cutoff, 0.5, 1e-6);
  EXPECT_EQ(s.spot_exponent, 4.0f);
}

TEST(ToEye, DirectionalSignAndHalfVector) {
  // Travelling down -z (GL's default light, position (0,0,1,0)): towards the light is +z,
  // and the infinite-viewer half vector is +z too.
  Light l = base_light(LightType::directional);
  l.direction = vec3(0, 0, -1);
  const EyeLight e = to_eye(l, mat4(1.0f));
  EXPECT_EQ(e.to_light, vec3(0, 0, 1));
  EXPECT_EQ(e.half_vector, vec3(0, 0, 1));
  // A light from behind the scene towards the viewer has no half vector: no NaN.
  l.direction = vec3(0, 0, 1);
  const EyeLight back = to_eye(l, mat4(1.0f));
  EXPECT_EQ(back.half_vector, vec3(0.0f));
  const LightingInputs in{vec3(0.2f), false, std::span(&back, 1)};
  const vec3 c = light_point(in, material(), kP, vec3(0, 0, -1), SpecularModel::blinn);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(std::isnan(c[i]));
}

TEST(ToEye, LookAtCameraAndFlags) {
  const mat4 view = glm::lookAt(vec3(0, 0, 5), vec3(0), vec3(0, 1, 0));
  Light l = base_light(LightType::point);
  const EyeLight e = to_eye(l, view);
  EXPECT_NEAR(e.position.z, -5, 1e-6);
  EXPECT_FALSE(e.attenuated);
  EXPECT_FALSE(e.spot);
  EXPECT_TRUE(e.has_specular);
  l.specular = vec3(0.0f);
  l.linear_attenuation = 0.1f;
  const EyeLight f = to_eye(l, view);
  EXPECT_FALSE(f.has_specular);
  EXPECT_TRUE(f.attenuated);
  EXPECT_EQ(f.kl, 0.1f);
  EXPECT_EQ(f.ambient, l.ambient);
  EXPECT_EQ(f.diffuse, l.diffuse);
}

// The lighting functions take the scene's Material itself (there is no second material type);
// its defaults are GL's.
TEST(Material, DefaultsAreGl) {
  const Material d;
  EXPECT_EQ(d.ambient, vec3(0.2f));
  EXPECT_EQ(d.diffuse, vec3(0.8f));
  EXPECT_EQ(d.specular, vec3(0.0f));
  EXPECT_EQ(d.emission, vec3(0.0f));
  EXPECT_EQ(d.shininess, vec3(0.0f));
}

}  // namespace
}  // namespace glint::shade
