// GL_FLAT with face normals: the equation once per triangle, at its last vertex with the face
// normal (render/ gives it those points; LitAt::face).
#include "glint/shade/model.h"

namespace glint::shade {

void shade_flat(const ShadeContext& ctx, const SurfaceBatch& batch, ColourOut out) {
  shade_fixed_function(ctx, batch, SpecularModel::blinn, out);
}

}  // namespace glint::shade
