// Shading models: one row per model in a constexpr traits table (where the model is
// evaluated, which specular term its debug layers use, and the function that evaluates it),
// each model a small function over a structure-of-arrays batch of surface points in one file
// (src/shade/model_<name>.cpp). Does not know triangles, pixels or the visibility buffer:
// render/ decodes visibility, computes barycentrics, interpolates, and hands a model points.
//
// Adding a model: an enum value in scene.h (and its scene-file word), one file with its
// function, one row below. Everything else (which points render/ prepares, batching, debug
// layers, re-shading) follows from the row.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "glint/scene/scene.h"
#include "glint/shade/lighting.h"

namespace glint::shade {

// Eye-space surface points of one material and one facing (the back face of a two-sided
// model already has its back material and negated normal). Point i is points.p*[i] with
// normal points.n*[i].
// dx/dy, given only to models whose traits row sets needs_footprint (else null): the same
// triangle's surface point one pixel right (pos + (1, 0)) and one pixel down (pos + (0, 1))
// of point i, at index i, with the same facing (the screen-space footprint, as a GPU's
// derivatives of a quad; the points may lie just outside the triangle, on its plane).
struct SurfaceBatch {
  PointBatch points;
  const Material* material = nullptr;
  const PointBatch* dx = nullptr;
  const PointBatch* dy = nullptr;
};

// Where a model writes its colours: out.r/g/b[i] for every point i of the batch.
struct ColourOut {
  float* r;
  float* g;
  float* b;
};

// What every model may read besides its points: the frame's lights and light-model flags.
struct ShadeContext {
  const LightingInputs* lighting = nullptr;
  bool clamp = true;  // GL's colour clamp to [0, 1] (lighting { clamp off } turns it off)
};

using ShadeFn = void (*)(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);

// Where the model's function runs, hence which points render/ gives it:
enum class LitAt {
  face,    // once per triangle: its last (provoking) vertex with the face normal
  vertex,  // once per vertex: position and vertex normal
  sample,  // once per shaded sample: interpolated position and renormalised normal
};

// How a face- or vertex-lit colour reaches a sample (per-sample models compute their own).
enum class Fetch {
  computed,      // LitAt::sample: the model's output
  face,          // the triangle's colour
  provoking,     // the last vertex's colour (GL_FLAT)
  interpolated,  // perspective-correct interpolation of the vertex colours (Gouraud)
};

struct ModelTraits {
  ShadingModel model;
  std::string_view name;
  LitAt lit_at;
  Fetch fetch;
  SpecularModel specular;  // the debug layers' specular term (and the GL models' own)
  ShadeFn shade;
  // The model reads SurfaceBatch::dx/dy (cel's band edges, smoothed over one pixel); only
  // LitAt::sample models may ask. The other models' batches stay as they were.
  bool needs_footprint = false;
};

// The models (src/shade/model_*.cpp).
void shade_flat(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);
void shade_flat_provoking(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);
void shade_gouraud(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);
void shade_phong(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);
void shade_blinn_phong(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);
void shade_gooch(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);
void shade_cel(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out);

// The one switch: a row per ShadingModel, in enum order.
inline constexpr std::array<ModelTraits, 7> kModels = {{
    {ShadingModel::flat, "flat", LitAt::face, Fetch::face, SpecularModel::blinn, &shade_flat},
    {ShadingModel::flat_provoking, "flat_provoking", LitAt::vertex, Fetch::provoking,
     SpecularModel::blinn, &shade_flat_provoking},
    {ShadingModel::gouraud, "gouraud", LitAt::vertex, Fetch::interpolated, SpecularModel::blinn,
     &shade_gouraud},
    {ShadingModel::phong, "phong", LitAt::sample, Fetch::computed, SpecularModel::reflection,
     &shade_phong},
    {ShadingModel::blinn_phong, "blinn_phong", LitAt::sample, Fetch::computed, SpecularModel::blinn,
     &shade_blinn_phong},
    {ShadingModel::gooch, "gooch", LitAt::sample, Fetch::computed, SpecularModel::reflection,
     &shade_gooch},
    {ShadingModel::cel, "cel", LitAt::sample, Fetch::computed, SpecularModel::blinn, &shade_cel,
     true},
}};

// A table a render uses (RenderOptions::models): kModels, or a copy with rows replaced.
using ModelTable = std::span<const ModelTraits>;

constexpr bool rows_in_enum_order(ModelTable table) {
  for (size_t i = 0; i < table.size(); ++i)
    if (size_t(table[i].model) != i) return false;
  return true;
}
static_assert(rows_in_enum_order(kModels), "kModels rows must follow ShadingModel's order");

constexpr const ModelTraits& traits(ShadingModel m) {
  return kModels[size_t(m)];
}

// The GL fixed-function equation over a batch (light_batch, then GL's clamp where on):
// the function of the GL models, whichever points they are given.
void shade_fixed_function(const ShadeContext& ctx, const SurfaceBatch& batch,
                          SpecularModel specular, ColourOut out);

}  // namespace glint::shade
