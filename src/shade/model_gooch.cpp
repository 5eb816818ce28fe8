// Gooch cool-to-warm shading (Gooch et al. 1998; npr.md §4.1), per sample, with warm towards
// the light. Several lights add: with e the emission,
//   C = e + Σ_i k_i · (d_li ⊙ (t_i·warm + (1 − t_i)·cool) + [n.l_i > 0]·(r.v)^s·s_m ⊙ s_li)
// where t_i = (1 + n.l_i)/2 and k_i = attenuation · spot, so one white light with k = 1 is
// exactly the lecture's C = t·warm + (1 − t)·cool, and a light outside its cone adds nothing.
// The highlight is the usual Phong term (specular, shininess as for phong). No ambient term.
#include <algorithm>

#include "glint/shade/model.h"
#include "glint/shade/npr.h"

namespace glint::shade {

GoochTones gooch_paper_tones(vec3 diffuse, float b, float y, float alpha, float beta) {
  return {vec3(0.0f, 0.0f, b) + alpha * diffuse, vec3(y, y, 0.0f) + beta * diffuse};
}

GoochTones gooch_tones(const Material& m) {
  return m.gooch ? *m.gooch : gooch_paper_tones(m.diffuse);
}

vec3 gooch_mix(const GoochTones& tones, float n_dot_l) {
  const float t = 0.5f * (1.0f + n_dot_l);
  return t * tones.warm + (1.0f - t) * tones.cool;
}

namespace {

class GoochSum : public LightHook {
 public:
  GoochSum(const Material& m, ColourOut out) : m_(m), tones_(gooch_tones(m)), out_(out) {}
  void add_light(size_t, const EyeLight& l, const LightFactors& f) override {
    const vec3 s = m_.specular * l.specular;
    for (size_t i = 0; i < f.count; ++i) {
      const float k = f.k[i];
      if (k == 0.0f) continue;
      const float ndl = f.n_dot_l[i];
      vec3 c = l.diffuse * gooch_mix(tones_, ndl);
      if (ndl > 0.0f && f.specular[0])
        c += vec3(f.specular[0][i], f.specular[1][i], f.specular[2][i]) * s;
      const size_t j = f.first + i;
      out_.r[j] += k * c.r;
      out_.g[j] += k * c.g;
      out_.b[j] += k * c.b;
    }
  }

 private:
  const Material& m_;
  GoochTones tones_;
  ColourOut out_;
};

}  // namespace

void shade_gooch(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  const Material& m = *batch.material;
  for (size_t i = 0; i < batch.points.count; ++i)
    out.r[i] = m.emission.r, out.g[i] = m.emission.g, out.b[i] = m.emission.b;
  GoochSum sum(m, out);
  light_batch_factors(*ctx.lighting, m, batch.points, SpecularModel::reflection, sum);
  if (!ctx.clamp) return;
  for (size_t i = 0; i < batch.points.count; ++i) {
    out.r[i] = std::clamp(out.r[i], 0.0f, 1.0f);
    out.g[i] = std::clamp(out.g[i], 0.0f, 1.0f);
    out.b[i] = std::clamp(out.b[i], 0.0f, 1.0f);
  }
}

}  // namespace glint::shade
