// The math of the non-photorealistic models gooch and cel (reference: npr.md §4.1, §4.4),
// as pure functions of one light's terms, so the models (src/shade/model_gooch.cpp,
// model_cel.cpp) and their tests share them. No pixels: cel's footprint w (the change of x
// over one pixel) is an input.
#pragma once

#include "glint/scene/scene.h"

namespace glint::shade {

// The paper's constants (course notes' typical values): k_blue = (0, 0, b),
// k_yellow = (y, y, 0), k_cool = k_blue + alpha·k_d, k_warm = k_yellow + beta·k_d.
// (GoochPaper's defaults, the material's paper-form keys k_blue, k_yellow, alpha, beta.)
inline constexpr float kGoochBlue = GoochPaper{}.blue;
inline constexpr float kGoochYellow = GoochPaper{}.yellow;
inline constexpr float kGoochAlpha = GoochPaper{}.alpha;
inline constexpr float kGoochBeta = GoochPaper{}.beta;

// The paper's form of the tones from a diffuse colour k_d.
GoochTones gooch_paper_tones(vec3 diffuse, float b = kGoochBlue, float y = kGoochYellow,
                             float alpha = kGoochAlpha, float beta = kGoochBeta);

// m.gooch, or the paper's form from m.diffuse with m.gooch_paper's constants.
GoochTones gooch_tones(const Material& m);

// The lecture's form for one light: t = (1 + n.l)/2, t·warm + (1 − t)·cool, n.l raw (so the
// full [-1, 1] range maps cool to warm).
vec3 gooch_mix(const GoochTones& tones, float n_dot_l);

// A highlight factor above this is drawn (cel thresholds the specular separately).
inline constexpr float kCelSpecularThreshold = 0.5f;

// Cel's band of a diffuse intensity x = k·max(n.l, 0): with thresholds, the number of
// thresholds <= x (0 … thresholds.size()); otherwise floor(x·bands) clamped to [0, bands]
// (x = 1 is the only point of band `bands`, as the cookbook's floor(x·L)/L).
int cel_band(const CelRamp& ramp, float x);

// The quantised diffuse colour of one light for diffuse intensity x: palette[band] with
// thresholds (the palette replaces k_d), else k_d·band/bands.
vec3 cel_diffuse(const CelRamp& ramp, vec3 diffuse, float x);

// A step at threshold t smoothed over footprint w (w = |dx/dpx| + |dx/dpy|, the change of x
// over one pixel): the linear ramp clamp((x − t)/w + 0.5, 0, 1), 0.5 on the threshold and
// reaching 1 at t + w/2. w <= 0 or not finite (no footprint) gives the hard step [x >= t].
float cel_step(float x, float t, float w);

// cel_diffuse with its band edges smoothed by cel_step over footprint w: with thresholds
// t_j, palette[0] + Σ_j cel_step(x, t_j, w)·(palette[j+1] − palette[j]) (indices clamped to
// the palette); with N equal bands, k_d·(Σ_{j<N} cel_step(x, j/N, w) + [x >= 1])/N, the top
// edge kept hard (band N is the single point x = 1, not a band to blend into).
// w <= 0 or not finite returns cel_diffuse(ramp, diffuse, x) exactly.
vec3 cel_diffuse_smooth(const CelRamp& ramp, vec3 diffuse, float x, float w);

// The highlight's weight for a gated factor s = [n.l > 0]·k·(n.h)^shininess: the hard
// [s > kCelSpecularThreshold] for w <= 0 (or not finite), else cel_step(s, threshold, w).
float cel_specular_step(float s, float w);

}  // namespace glint::shade
