#include "glint/shade/lighting.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace glint::shade {

EyeLight to_eye(const Light& light, const mat4& view) {
  EyeLight e;
  const mat3 rot(view);
  e.positional = light.type != LightType::directional;
  if (e.positional) {
    e.position = vec3(view * vec4(light.position, 1.0f));
  } else {
    e.to_light = glm::normalize(rot * -light.direction);
    e.half_vector = glm::normalize(e.to_light + vec3(0.0f, 0.0f, 1.0f));
    // A light straight behind the scene (to_light = -z) has no half vector: no highlight.
    if (!std::isfinite(e.half_vector.x)) e.half_vector = vec3(0.0f);
  }
  e.spot = light.cutoff_deg != kNoSpotCutoffDeg;
  if (e.spot) {
    e.spot_direction = glm::normalize(rot * light.direction);
    e.cos_cutoff = std::max(std::cos(glm::radians(light.cutoff_deg)), 0.0f);  // Mesa's _CosCutoff
    e.spot_exponent = light.exponent;
  }
  e.ambient = light.ambient;
  e.diffuse = light.diffuse;
  e.specular = light.specular;
  e.has_specular = light.specular != vec3(0.0f);
  if (e.positional) {
    e.kc = light.constant_attenuation;
    e.kl = light.linear_attenuation;
    e.kq = light.quadratic_attenuation;
    e.attenuated = e.kc != 1.0f || e.kl != 0.0f || e.kq != 0.0f;
    e.ranged = light.range != kNoLightRange;
    e.range = light.range;
  }
  return e;
}

namespace {

// Per-call constants of the material.
struct MaterialFlags {
  bool specular;         // s_cm != 0
  bool shininess_equal;  // one pow serves all three channels
  bool shininess_zero;   // x^0 = 1: no need for h or r
};

// max(x, 0) that also maps NaN to 0.
inline float positive(float x) {
  return x > 0.0f ? x : 0.0f;
}

// One light's factors at a point. Shared by light_point and light_terms so the two agree.
struct LightSample {
  vec3 to_light;
  float attenuation;
  float spot;
};

// KHR_lights_punctual's range window at distance `dist`: clamp(1 - (d/range)^4, 0, 1)^2; 0
// at d >= range (and for a NaN distance). lighting_batch.cpp's apply_range repeats these
// operations in this order.
inline float range_window(float dist, float range) {
  const float q = dist / range;
  const float q2 = q * q;
  const float t = 1.0f - q2 * q2;
  const float c = t > 0.0f ? t : 0.0f;  // t <= 1 always: q^4 >= 0
  return c * c;
}

inline LightSample sample_light(const EyeLight& l, vec3 p) {
  LightSample s{l.to_light, 1.0f, 1.0f};
  if (l.positional) {
    const vec3 d = l.position - p;
    const float dd = glm::dot(d, d);
    const float inv = dd > 0.0f ? 1.0f / std::sqrt(dd) : 0.0f;  // d = 0: L = 0, not NaN
    s.to_light = d * inv;
    if (l.attenuated) {
      const float dist = dd * inv;
      // FLT_MIN: kc = 0 at d = 0 stays finite (see lighting.h); no effect on any other input.
      s.attenuation = 1.0f / std::max(l.kc + l.kl * dist + l.kq * dd, FLT_MIN);
    }
    if (l.ranged) s.attenuation = s.attenuation * range_window(dd * inv, l.range);
  }
  if (l.spot) {
    const float c = -glm::dot(s.to_light, l.spot_direction);
    // Strict, as Mesa: exactly on the cone's edge is outside. cos_cutoff >= 0, so c > 0 here.
    s.spot =
        c > l.cos_cutoff ? (l.spot_exponent == 0.0f ? 1.0f : std::pow(c, l.spot_exponent)) : 0.0f;
  }
  return s;
}

// The specular factor per channel, for n.L > 0.
inline vec3 specular_factor(const EyeLight& l, const Material& m, const MaterialFlags& f, vec3 n,
                            vec3 to_light, float n_dot_l, vec3 v, bool infinite_viewer,
                            SpecularModel model) {
  if (f.shininess_zero) return vec3(1.0f);
  float x;
  if (model == SpecularModel::blinn) {
    vec3 h;
    if (!l.positional && infinite_viewer) {
      h = l.half_vector;
    } else {
      const vec3 sum = to_light + v;
      const float len2 = glm::dot(sum, sum);
      h = sum * (len2 > 0.0f ? 1.0f / std::sqrt(len2) : 0.0f);
    }
    x = positive(glm::dot(n, h));
  } else {
    const vec3 r = (2.0f * n_dot_l) * n - to_light;
    x = positive(glm::dot(r, v));
  }
  if (f.shininess_equal) return vec3(std::pow(x, m.shininess.x));
  return vec3(std::pow(x, m.shininess.x), std::pow(x, m.shininess.y), std::pow(x, m.shininess.z));
}

inline MaterialFlags material_flags(const Material& m) {
  MaterialFlags f;
  f.specular = m.specular != vec3(0.0f);
  f.shininess_equal = m.shininess.x == m.shininess.y && m.shininess.y == m.shininess.z;
  f.shininess_zero = f.shininess_equal && m.shininess.x == 0.0f;
  return f;
}

inline vec3 view_vector(const LightingInputs& in, vec3 p) {
  if (!in.local_viewer) return vec3(0.0f, 0.0f, 1.0f);
  const float len2 = glm::dot(p, p);
  return len2 > 0.0f ? -p * (1.0f / std::sqrt(len2)) : vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

vec3 light_point(const LightingInputs& in, const Material& m, vec3 p, vec3 n, SpecularModel model) {
  const MaterialFlags f = material_flags(m);
  const vec3 v = view_vector(in, p);
  const bool infinite_viewer = !in.local_viewer;
  vec3 c = m.emission + m.ambient * in.scene_ambient;
  for (const EyeLight& l : in.lights) {
    const LightSample s = sample_light(l, p);
    const float k = s.attenuation * s.spot;
    if (k == 0.0f) continue;  // outside the cone: the light adds nothing, ambient included
    vec3 ci = m.ambient * l.ambient;
    const float n_dot_l = glm::dot(n, s.to_light);
    if (n_dot_l > 0.0f) {
      ci += n_dot_l * (m.diffuse * l.diffuse);
      if (f.specular && l.has_specular)
        ci += specular_factor(l, m, f, n, s.to_light, n_dot_l, v, infinite_viewer, model) *
              (m.specular * l.specular);
    }
    c += k * ci;
  }
  return c;
}

LightTerms light_terms(const LightingInputs& in, const Material& m, vec3 p, vec3 n,
                       SpecularModel model, int focus) {
  const MaterialFlags f = material_flags(m);
  const vec3 v = view_vector(in, p);
  const bool infinite_viewer = !in.local_viewer;
  LightTerms t;
  t.emission = m.emission;
  t.ambient = m.ambient * in.scene_ambient;
  for (size_t i = 0; i < in.lights.size(); ++i) {
    const EyeLight& l = in.lights[i];
    const LightSample s = sample_light(l, p);
    const float k = s.attenuation * s.spot;
    const float n_dot_l = glm::dot(n, s.to_light);
    if (focus >= 0 && size_t(focus) == i) {
      t.focus_n_dot_l = n_dot_l;
      t.focus_spot = s.spot;
      t.focus_attenuation = s.attenuation;
    }
    if (k == 0.0f) continue;
    t.ambient += k * (m.ambient * l.ambient);
    if (n_dot_l > 0.0f) {
      t.diffuse += k * (n_dot_l * (m.diffuse * l.diffuse));
      if (f.specular && l.has_specular)
        t.specular +=
            k * (specular_factor(l, m, f, n, s.to_light, n_dot_l, v, infinite_viewer, model) *
                 (m.specular * l.specular));
    }
  }
  return t;
}

}  // namespace glint::shade
