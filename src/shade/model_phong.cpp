// Phong: the equation per sample with the Phong illumination model's reflection-vector
// specular (r.v)^s.
#include "glint/shade/model.h"

namespace glint::shade {

void shade_phong(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  shade_fixed_function(ctx, batch, SpecularModel::reflection, out);
}

}  // namespace glint::shade
