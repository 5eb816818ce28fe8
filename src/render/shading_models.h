// One small function per shading model, and the per-sample dispatch. Each model gets the
// sample's triangle and perspective-correct barycentrics and returns a linear colour.
// Internal to render/; the lighting equation itself lives in shade/.
#pragma once

#include <cmath>

#include "glint/raster/visibility.h"
#include "render/shading_pass.h"
#include "render/vertex_stage.h"

namespace glint::render {

struct SampleContext {
  const ShadingState& state;
  const VisibleFrame& frame;
  float width, height;
};

// Perspective-correct barycentrics of the ORIGINAL (unclipped) triangle at window point
// `pos` (buffer pixels, rows top-down), from its clip-space vertices. With
// a_i = x_i - x_ndc·w_i and e_i = y_i - y_ndc·w_i the weights b satisfy a·b = e·b = 0 and
// sum to 1, so b ∝ a × e; this holds for any w sign, so clipped triangles need no
// attributes of their own. Double precision keeps slivers and huge triangles stable.
inline glm::dvec3 barycentrics(const VisibleFrame& f, uint32_t tri, vec2 pos, float width,
                               float height) {
  const vec4& c0 = f.clip[f.indices[3 * tri + 0]];
  const vec4& c1 = f.clip[f.indices[3 * tri + 1]];
  const vec4& c2 = f.clip[f.indices[3 * tri + 2]];
  const double xn = 2.0 * double(pos.x) / double(width) - 1.0;
  const double yn = 1.0 - 2.0 * double(pos.y) / double(height);
  const glm::dvec3 a(c0.x - xn * c0.w, c1.x - xn * c1.w, c2.x - xn * c2.w);
  const glm::dvec3 e(c0.y - yn * c0.w, c1.y - yn * c1.w, c2.y - yn * c2.w);
  glm::dvec3 b = glm::cross(a, e);
  const double sum = b.x + b.y + b.z;
  if (sum == 0.0 || !std::isfinite(sum)) return glm::dvec3(1.0 / 3.0);
  return b * (1.0 / sum);
}

template <class Array>
inline auto interpolate(const Array& attr, const uint32_t* idx, const glm::dvec3& b) {
  using T = typename Array::value_type;
  return T(float(b.x) * attr[idx[0]] + float(b.y) * attr[idx[1]] + float(b.z) * attr[idx[2]]);
}

// `phong` uses the reflection vector; every other model GL's half vector.
inline shade::SpecularModel specular_model(ShadingModel m) {
  return m == ShadingModel::phong ? shade::SpecularModel::reflection : shade::SpecularModel::blinn;
}

inline vec3 clamp_colour(vec3 c, bool clamp) {
  return clamp ? glm::clamp(c, vec3(0.0f), vec3(1.0f)) : c;
}

// flat: the face colour lit at the last vertex with the face normal (prepared per frame).
inline vec3 shade_flat(const ShadingState& s, uint32_t tri, bool back) {
  return back ? s.face_back[tri] : s.face_front[tri];
}

// flat_provoking: GL_FLAT on a smooth mesh: the last vertex's own lit colour.
inline vec3 shade_flat_provoking(const ShadingState& s, const uint32_t* idx, bool back) {
  return back ? s.vertex_back[idx[2]] : s.vertex_front[idx[2]];
}

// gouraud: clamped vertex colours, interpolated perspective-correctly.
inline vec3 shade_gouraud(const ShadingState& s, const uint32_t* idx, const glm::dvec3& b,
                          bool back) {
  return interpolate(back ? s.vertex_back : s.vertex_front, idx, b);
}

// phong / blinn_phong: the equation per sample with the interpolated, renormalised normal.
inline vec3 shade_per_pixel(const ShadingState& s, const ShadingState::ObjectShading& o,
                            const VisibleFrame& f, const uint32_t* idx, const glm::dvec3& b,
                            bool back, shade::SpecularModel model) {
  const vec3 p = interpolate(f.eye_position, idx, b);
  vec3 n = glm::normalize(interpolate(f.eye_normal, idx, b));
  if (back) n = -n;
  return clamp_colour(shade::light_point(s.inputs, back ? o.back : o.front, p, n, model), s.clamp);
}

// Shades triangle id `id` (with its facing bit) at `pos` into out[0..2]; with debug layers
// also the per-term channels into out[3..3+extra).
inline void shade_sample(const SampleContext& ctx, uint32_t id, vec2 pos, float* out, int extra) {
  const ShadingState& s = ctx.state;
  const VisibleFrame& f = ctx.frame;
  const uint32_t tri = id & raster::kTriangleIdMask;
  // Back faces use the back material and the negated normal only in a two-sided model.
  const bool back = s.two_sided && (id & raster::kBackFacingBit) != 0;
  const auto& o = s.objects[f.triangle_object[tri]];
  const uint32_t* idx = &f.indices[3 * size_t(tri)];
  vec3 c(0.0f);
  glm::dvec3 b(1.0 / 3.0);
  const bool smooth = o.model != ShadingModel::flat && o.model != ShadingModel::flat_provoking;
  if (smooth || extra > 0) b = barycentrics(f, tri, pos, ctx.width, ctx.height);
  switch (o.model) {
    case ShadingModel::flat:
      c = shade_flat(s, tri, back);
      break;
    case ShadingModel::flat_provoking:
      c = shade_flat_provoking(s, idx, back);
      break;
    case ShadingModel::gouraud:
      c = shade_gouraud(s, idx, b, back);
      break;
    case ShadingModel::phong:
      c = shade_per_pixel(s, o, f, idx, b, back, shade::SpecularModel::reflection);
      break;
    case ShadingModel::blinn_phong:
      c = shade_per_pixel(s, o, f, idx, b, back, shade::SpecularModel::blinn);
      break;
  }
  out[0] = c.r;
  out[1] = c.g;
  out[2] = c.b;
  if (extra <= 0) return;

  // Debug layers: the unclamped terms at this sample, with the normal the model lights with.
  vec3 p, n;
  if (smooth) {
    p = interpolate(f.eye_position, idx, b);
    n = glm::normalize(interpolate(f.eye_normal, idx, b));
  } else {
    p = f.eye_position[idx[2]];
    n = o.model == ShadingModel::flat ? eye_face_normal(f, *s.scene, tri) : f.eye_normal[idx[2]];
  }
  if (back) n = -n;
  const shade::LightTerms t = shade::light_terms(s.inputs, back ? o.back : o.front, p, n,
                                                 specular_model(o.model), s.debug_light);
  const vec3 terms[4] = {t.ambient, t.diffuse, t.specular, t.emission};
  float* d = out + 3;
  for (const vec3& v : terms) {
    *d++ = v.r;
    *d++ = v.g;
    *d++ = v.b;
  }
  if (extra > 12) {
    d[0] = t.focus_n_dot_l;
    d[1] = t.focus_spot;
    d[2] = t.focus_attenuation;
  }
}

}  // namespace glint::render
