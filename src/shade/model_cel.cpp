// Cel shading (npr.md §4.4), per sample, quantised in linear light and per light. With
// x_i = k_i·max(n.l_i, 0) the light's diffuse intensity (k_i = attenuation · spot):
//   C = e + a_m ⊙ a_cs + Σ_i (k_i·a_m ⊙ a_li + cel_diffuse(x_i) ⊙ d_li
//                               + [n.l_i > 0]·[k_i·(n.h)^s > kCelSpecularThreshold]·s_m ⊙ s_li)
// per channel of the highlight. The highlight is the GL (Blinn) term, thresholded on its own.
// Band edges are hard: the ~1 pixel smoothing by the screen-space derivative of n.l needs
// neighbouring samples, which a batch of points does not have (left for the tile pass).
#include <algorithm>
#include <cmath>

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

class CelSum : public LightHook {
 public:
  CelSum(const Material& m, ColourOut out) : m_(m), out_(out) {}
  void add_light(size_t, const EyeLight& l, const LightFactors& f) override {
    const vec3 a = m_.ambient * l.ambient, s = m_.specular * l.specular;
    for (size_t i = 0; i < f.count; ++i) {
      const float k = f.k[i];
      if (k == 0.0f) continue;
      const float ndl = f.n_dot_l[i];
      const float x = k * std::max(ndl, 0.0f);
      vec3 c = k * a + cel_diffuse(m_.cel, m_.diffuse, x) * l.diffuse;
      if (ndl > 0.0f && f.specular[0])
        for (int ch = 0; ch < 3; ++ch)
          if (k * f.specular[ch][i] > kCelSpecularThreshold) c[ch] += s[ch];
      const size_t j = f.first + i;
      out_.r[j] += c.r;
      out_.g[j] += c.g;
      out_.b[j] += c.b;
    }
  }

 private:
  const Material& m_;
  ColourOut out_;
};

}  // namespace

void shade_cel(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  const Material& m = *batch.material;
  const vec3 base = m.emission + m.ambient * ctx.lighting->scene_ambient;
  for (size_t i = 0; i < batch.points.count; ++i)
    out.r[i] = base.r, out.g[i] = base.g, out.b[i] = base.b;
  CelSum sum(m, out);
  light_batch_factors(*ctx.lighting, m, batch.points, SpecularModel::blinn, sum);
  if (!ctx.clamp) return;
  for (size_t i = 0; i < batch.points.count; ++i) {
    out.r[i] = std::clamp(out.r[i], 0.0f, 1.0f);
    out.g[i] = std::clamp(out.g[i], 0.0f, 1.0f);
    out.b[i] = std::clamp(out.b[i], 0.0f, 1.0f);
  }
}

}  // namespace glint::shade
