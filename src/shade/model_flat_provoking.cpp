// GL_FLAT on a smooth mesh: the equation per vertex; every sample takes the triangle's last
// vertex's colour (Fetch::provoking).
#include "glint/shade/model.h"

namespace glint::shade {

void shade_flat_provoking(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  shade_fixed_function(ctx, batch, SpecularModel::blinn, out);
}

}  // namespace glint::shade
