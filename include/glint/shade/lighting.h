// The OpenGL fixed-function lighting equation (GL 2.1 §2.14.1 with Mesa's conventions; see
// format/SPEC.md "Lighting"), evaluated in eye space for one surface point. Pure functions:
// no clamping here (callers clamp where GL clamps), no knowledge of triangles or pixels.
#pragma once

#include <span>

#include "glint/core/math.h"
#include "glint/scene/scene.h"

namespace glint::shade {

// A light transformed to eye space with its per-light constants precomputed once per frame.
struct EyeLight {
  bool positional = true;  // point or spot
  vec3 position{0.0f};     // eye space (positional)
  vec3 to_light{0.0f};     // unit vector towards the light (directional)
  bool spot = false;       // cutoff != 180 (also legal on a directional light, as in GL)
  vec3 spot_direction{0.0f, 0.0f, -1.0f};  // unit, eye space
  float cos_cutoff = -1.0f;  // max(cos(cutoff), 0) as Mesa; inside the cone iff dot > cos_cutoff
  float spot_exponent = 0.0f;
  vec3 ambient{0.0f}, diffuse{1.0f}, specular{1.0f};
  float kc = 1.0f, kl = 0.0f, kq = 0.0f;
  bool attenuated = false;  // positional and (kl != 0 || kq != 0 || kc != 1)
  // Positional with a finite Light::range: the attenuation is multiplied by the window
  // w = clamp(1 - (d/range)^4, 0, 1)^2 (KHR_lights_punctual's recommendation), so w = 0 at and
  // beyond the range. Lights without a range skip it entirely (no per-sample test).
  bool ranged = false;
  float range = kNoLightRange;
  // Precomputed so light_point can skip work; derived from the fields above by to_eye.
  bool has_specular = true;            // specular != 0
  vec3 half_vector{0.0f, 0.0f, 1.0f};  // directional: normalize(to_light + (0,0,1)), Mesa's
                                       // _HalfVector for the infinite viewer
};

// `view` is the world -> eye matrix. Positions and directions in Light are world space:
// position -> view · (p, 1); a directional light's `direction` is the travel direction, so
// to_light = normalize(mat3(view) · -direction) (GL_POSITION = (-d, 0)); the spot axis
// = normalize(mat3(view) · direction). Attenuation is dropped for directional lights (GL
// ignores it there). Evaluate once per frame, not per point.
EyeLight to_eye(const Light& light, const mat4& view);

enum class SpecularModel {
  blinn,       // max(n.h, 0)^s, h = normalize(L + v): GL's term (flat, gouraud, blinn_phong)
  reflection,  // max(r.v, 0)^s, r = 2(n.L)n - L: the Phong illumination model (phong)
};

struct LightingInputs {
  vec3 scene_ambient{0.2f};
  bool local_viewer = false;
  std::span<const EyeLight> lights;
};

// The lit colour, unclamped:
//   c = e + a·a_cs + Σ att·spot·(a·a_l + max(n·L,0)·d·d_l + [n·L > 0]·spec·s·s_l)
// with spec = max(n·h,0)^shininess (blinn) or max(r·v,0)^shininess (reflection), per RGB
// channel of shininess; shininess 0 gives 1 (x^0 = 1, pow(0,0) = 1, as glref's phong shader).
// `p` is the eye-space point, `n` the eye-space normal as the normals policy left it (GL does
// not renormalise for you), already negated for the back face of a two-sided model.
// att includes the range window of a ranged light (EyeLight::ranged).
// Singularities, guarded so the result is never NaN: a point exactly at a positional light
// (d = 0) has no direction to it, so L = 0 there (no diffuse or specular; a cone excludes
// it); the attenuation denominator is kept >= FLT_MIN, so kc = 0 at d = 0 gives a huge but
// finite factor (~8.5e37) instead of inf: clamped output saturates where a·a_l > 0. A zero
// half vector (L = -v) gives no highlight; local viewer at p = 0 uses v = (0,0,1).
// A term whose colour product is zero (material or light specular 0) is skipped.
vec3 light_point(const LightingInputs& in, const Material& m, vec3 p, vec3 n, SpecularModel model);

// The same sum split into its terms, for debug layers: emission + ambient + diffuse +
// specular == light_point's colour (to float rounding; the order of additions differs).
// `focus` selects a light whose raw (unclamped) n.L, spot factor and attenuation are
// reported (-1 or out of range: none, all 0).
struct LightTerms {
  vec3 emission{0.0f};  // e_cm
  vec3 ambient{0.0f};   // a_cm * a_cs + sum att*spot*a_cm*a_cli
  vec3 diffuse{0.0f};
  vec3 specular{0.0f};
  float focus_n_dot_l = 0.0f;
  float focus_spot = 0.0f;
  float focus_attenuation = 0.0f;
};
LightTerms light_terms(const LightingInputs& in, const Material& m, vec3 p, vec3 n,
                       SpecularModel model, int focus);

// Batched lighting (src/shade/lighting_batch.cpp): light_point over many points at once, for
// per-pixel shading. light_point stays the reference; the batch evaluates the same float
// operations in the same order, so it differs from it only through its own pow (see
// batch_detail::pow_poly), within 1e-6 relative.

// Structure-of-arrays points for batched lighting (eye space): point i is
// (px[i], py[i], pz[i]) with normal (nx[i], ny[i], nz[i]).
struct PointBatch {
  const float* px;
  const float* py;
  const float* pz;
  const float* nx;
  const float* ny;
  const float* nz;
  size_t count;
};

// out_r/g/b[i] = light_point(in, m, p_i, n_i, model) for every i < pts.count, unclamped.
// Allocation-free; any count, 0 included. The outputs may be input arrays themselves (in
// place, same index) but must not otherwise overlap them. Uses AVX2 where the CPU has it,
// with results bit-identical to the baseline SSE2 path.
void light_batch(const LightingInputs& in, const Material& m, const PointBatch& pts,
                 SpecularModel model, float* out_r, float* out_g, float* out_b);

// The per-light hook, for models that remap or quantise each light's contribution (cel,
// Gooch): the same geometric terms as light_batch (bit for bit: L, attenuation, the spot
// factor, n.L, the specular power), handed over light by light and block by block instead of
// being summed into the GL colour. light_batch itself does not go through it, so the GL
// models pay nothing for it.
struct LightFactors {
  size_t first = 0;                // index in the PointBatch of this block's point 0
  size_t count = 0;                // points in this block (arrays below hold at least this many)
  const float* n_dot_l = nullptr;  // raw n.L (unclamped; 0 where L = 0)
  const float* k = nullptr;        // attenuation * spot; 0: the light adds nothing there
  const float* specular[3] = {};   // x^shininess per channel (r.v or n.h per the model),
                                   // meaningful where n.L > 0; all three null when the
                                   // material or the light has no specular
};

class LightHook {
 public:
  virtual ~LightHook() = default;
  // Called once per (block, light), lights in scene order for each block, blocks in order.
  virtual void add_light(size_t light_index, const EyeLight& light, const LightFactors& f) = 0;
};

// Evaluates each light's factors over `pts` for material `m` and hands them to `hook`.
// Allocation-free; any count. The emission and scene-ambient term (e + a·a_cs) is the
// caller's, as is the sum.
void light_batch_factors(const LightingInputs& in, const Material& m, const PointBatch& pts,
                         SpecularModel model, LightHook& hook);

// Internals of light_batch, exposed for its tests and benchmarks.
namespace batch_detail {
// out[i] = x[i]^e for x[i] >= 0 (finite), e >= 0, by the log2/exp2 polynomials light_batch
// uses for exponents that are not small whole numbers; x^0 = 1, 0^e = 0 for e > 0.
void pow_poly(const float* x, float e, float* out, size_t count);
// The same by repeated squaring in double, for whole e in [1, kPowIntMax].
inline constexpr float kPowIntMax = 128.0f;
void pow_int(const float* x, float e, float* out, size_t count);
// light_batch forced onto one path: `avx2` false = the baseline SSE2 code, true = the AVX2
// code (only where cpu_has_avx2()).
void light_batch_path(bool avx2, const LightingInputs& in, const Material& m, const PointBatch& pts,
                      SpecularModel model, float* out_r, float* out_g, float* out_b);
bool cpu_has_avx2();
}  // namespace batch_detail

}  // namespace glint::shade
