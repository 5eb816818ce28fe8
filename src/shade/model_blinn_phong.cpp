// Blinn-Phong: the equation per sample with GL's half-vector specular (n.h)^s.
#include "glint/shade/model.h"

namespace glint::shade {

void shade_blinn_phong(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  shade_fixed_function(ctx, batch, SpecularModel::blinn, out);
}

}  // namespace glint::shade
