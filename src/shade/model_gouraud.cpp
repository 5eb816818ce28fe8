// Gouraud: the equation per vertex, clamped, then interpolated perspective-correctly by
// render/ (Fetch::interpolated).
#include "glint/shade/model.h"

namespace glint::shade {

void shade_gouraud(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  shade_fixed_function(ctx, batch, SpecularModel::blinn, out);
}

}  // namespace glint::shade
