#include "glint/shade/model.h"

namespace glint::shade {

void shade_fixed_function(const ShadeContext& ctx, const SurfaceBatch& batch,
                          SpecularModel specular, ColourOut out) {
  light_batch(*ctx.lighting, *batch.material, batch.points, specular, out.r, out.g, out.b);
  if (!ctx.clamp) return;
  for (size_t i = 0; i < batch.points.count; ++i) {
    const vec3 c = glm::clamp(vec3(out.r[i], out.g[i], out.b[i]), vec3(0.0f), vec3(1.0f));
    out.r[i] = c.r;
    out.g[i] = c.g;
    out.b[i] = c.b;
  }
}

}  // namespace glint::shade
