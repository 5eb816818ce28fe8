// The math of the non-photorealistic models gooch and cel (reference: npr.md §4.1, §4.4),
// as pure functions of one light's terms, so the models (src/shade/model_gooch.cpp,
// model_cel.cpp) and their tests share them. No pixels, no derivatives.
#pragma once

#include "glint/scene/scene.h"

namespace glint::shade {

// The paper's constants (course notes' typical values): k_blue = (0, 0, b),
// k_yellow = (y, y, 0), k_cool = k_blue + alpha·k_d, k_warm = k_yellow + beta·k_d.
inline constexpr float kGoochBlue = 0.4f;
inline constexpr float kGoochYellow = 0.4f;
inline constexpr float kGoochAlpha = 0.2f;
inline constexpr float kGoochBeta = 0.6f;

// The paper's form of the tones from a diffuse colour k_d.
GoochTones gooch_paper_tones(vec3 diffuse, float b = kGoochBlue, float y = kGoochYellow,
                             float alpha = kGoochAlpha, float beta = kGoochBeta);

// m.gooch, or the paper's defaults from m.diffuse.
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

}  // namespace glint::shade
