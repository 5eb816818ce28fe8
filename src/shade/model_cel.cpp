// Cel shading (npr.md §4.4), per sample, quantised in linear light and per light. With
// x_i = k_i·max(n.l_i, 0) the light's diffuse intensity (k_i = attenuation · spot) and
// s_i = [n.l_i > 0]·k_i·(n.h)^s its gated highlight factor (per channel):
//   C = e + a_m ⊙ a_cs + Σ_i (k_i·a_m ⊙ a_li + cel_diffuse_smooth(x_i, w_i) ⊙ d_li
//                               + cel_specular_step(s_i, w_si)·s_m ⊙ s_li)
// The highlight is the GL (Blinn) term, thresholded on its own. The footprints
// w = |x(right) − x| + |x(down) − x| come from the same light's terms at the batch's dx/dy
// points (one pixel right and down, traits row needs_footprint), so each band edge is a
// ramp about one pixel wide instead of a staircase; without dx/dy (w = 0) edges are hard.
#include <algorithm>
#include <cmath>
#include <vector>

#include "glint/shade/model.h"
#include "glint/shade/npr.h"

namespace glint::shade {

int cel_band(const CelRamp& ramp, float x) {
  if (!ramp.thresholds.empty())
    return int(std::upper_bound(ramp.thresholds.begin(), ramp.thresholds.end(), x) -
               ramp.thresholds.begin());
  const int bands = std::max(ramp.bands, 1);
  return std::clamp(int(std::floor(x * float(bands))), 0, bands);
}

vec3 cel_diffuse(const CelRamp& ramp, vec3 diffuse, float x) {
  const int band = cel_band(ramp, x);
  if (!ramp.thresholds.empty()) {
    if (ramp.palette.empty()) return vec3(0.0f);
    return ramp.palette[size_t(std::min(band, int(ramp.palette.size()) - 1))];
  }
  return diffuse * (float(band) / float(std::max(ramp.bands, 1)));
}

namespace {
bool has_footprint(float w) {
  return w > 0.0f && std::isfinite(w);
}
}  // namespace

float cel_step(float x, float t, float w) {
  if (!has_footprint(w)) return x >= t ? 1.0f : 0.0f;
  return std::clamp((x - t) / w + 0.5f, 0.0f, 1.0f);
}

vec3 cel_diffuse_smooth(const CelRamp& ramp, vec3 diffuse, float x, float w) {
  if (!has_footprint(w)) return cel_diffuse(ramp, diffuse, x);
  if (!ramp.thresholds.empty()) {
    if (ramp.palette.empty()) return vec3(0.0f);
    const size_t last = ramp.palette.size() - 1;
    vec3 c = ramp.palette[0];
    for (size_t j = 0; j < ramp.thresholds.size(); ++j) {
      const vec3 below = ramp.palette[std::min(j, last)];
      const vec3 above = ramp.palette[std::min(j + 1, last)];
      c += cel_step(x, ramp.thresholds[j], w) * (above - below);
    }
    return c;
  }
  const int bands = std::max(ramp.bands, 1);
  float band = x >= 1.0f ? 1.0f : 0.0f;  // the top edge stays hard
  for (int j = 1; j < bands; ++j) band += cel_step(x, float(j) / float(bands), w);
  return diffuse * (band / float(bands));
}

float cel_specular_step(float s, float w) {
  if (!has_footprint(w)) return s > kCelSpecularThreshold ? 1.0f : 0.0f;
  return cel_step(s, kCelSpecularThreshold, w);
}

namespace {

// Per light and point: x and the three gated highlight factors, at out[(4·light + c)·n + i].
constexpr size_t kTermsPerLight = 4;

void gated_terms(const LightFactors& f, size_t i, float terms[kTermsPerLight]) {
  const float k = f.k[i], ndl = f.n_dot_l[i];
  terms[0] = k * std::max(ndl, 0.0f);
  for (int ch = 0; ch < 3; ++ch)
    terms[1 + ch] = ndl > 0.0f && f.specular[0] ? k * f.specular[ch][i] : 0.0f;
}

// Records each light's terms at a neighbour batch (dx or dy).
class NeighbourTerms : public LightHook {
 public:
  NeighbourTerms(float* out, size_t n) : out_(out), n_(n) {}
  void add_light(size_t li, const EyeLight&, const LightFactors& f) override {
    for (size_t i = 0; i < f.count; ++i) {
      float t[kTermsPerLight];
      gated_terms(f, i, t);
      for (size_t c = 0; c < kTermsPerLight; ++c)
        out_[(kTermsPerLight * li + c) * n_ + f.first + i] = t[c];
    }
  }

 private:
  float* out_;
  size_t n_;
};

class CelSum : public LightHook {
 public:
  // right/down: NeighbourTerms' arrays for the batch's dx/dy points, or null (hard edges).
  CelSum(const Material& m, ColourOut out, const float* right, const float* down, size_t n)
      : m_(m), out_(out), right_(right), down_(down), n_(n) {}
  void add_light(size_t li, const EyeLight& l, const LightFactors& f) override {
    const vec3 a = m_.ambient * l.ambient, s = m_.specular * l.specular;
    for (size_t i = 0; i < f.count; ++i) {
      const float k = f.k[i];
      if (k == 0.0f && !right_) continue;
      const size_t j = f.first + i;
      float t[kTermsPerLight], w[kTermsPerLight] = {};
      gated_terms(f, i, t);
      if (right_)
        for (size_t c = 0; c < kTermsPerLight; ++c) {
          const size_t at = (kTermsPerLight * li + c) * n_ + j;
          w[c] = std::abs(right_[at] - t[c]) + std::abs(down_[at] - t[c]);
        }
      vec3 c = k * a + cel_diffuse_smooth(m_.cel, m_.diffuse, t[0], w[0]) * l.diffuse;
      if (f.specular[0])
        for (int ch = 0; ch < 3; ++ch) c[ch] += cel_specular_step(t[1 + ch], w[1 + ch]) * s[ch];
      out_.r[j] += c.r;
      out_.g[j] += c.g;
      out_.b[j] += c.b;
    }
  }

 private:
  const Material& m_;
  ColourOut out_;
  const float* right_;
  const float* down_;
  size_t n_;
};

}  // namespace

void shade_cel(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  const Material& m = *batch.material;
  const size_t n = batch.points.count;
  const vec3 base = m.emission + m.ambient * ctx.lighting->scene_ambient;
  for (size_t i = 0; i < n; ++i) out.r[i] = base.r, out.g[i] = base.g, out.b[i] = base.b;
  // The neighbours' terms, per thread and reused (the batch's lights × points).
  thread_local std::vector<float> right, down;
  const bool footprint = batch.dx && batch.dy;
  if (footprint) {
    const size_t size = kTermsPerLight * ctx.lighting->lights.size() * n;
    right.assign(size, 0.0f);
    down.assign(size, 0.0f);
    NeighbourTerms r(right.data(), n), d(down.data(), n);
    light_batch_factors(*ctx.lighting, m, *batch.dx, SpecularModel::blinn, r);
    light_batch_factors(*ctx.lighting, m, *batch.dy, SpecularModel::blinn, d);
  }
  CelSum sum(m, out, footprint ? right.data() : nullptr, footprint ? down.data() : nullptr, n);
  light_batch_factors(*ctx.lighting, m, batch.points, SpecularModel::blinn, sum);
  if (!ctx.clamp) return;
  for (size_t i = 0; i < n; ++i) {
    out.r[i] = std::clamp(out.r[i], 0.0f, 1.0f);
    out.g[i] = std::clamp(out.g[i], 0.0f, 1.0f);
    out.b[i] = std::clamp(out.b[i], 0.0f, 1.0f);
  }
}

}  // namespace glint::shade
