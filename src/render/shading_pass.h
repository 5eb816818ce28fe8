// The shading pass: per-frame lighting state (eye-space lights, per-vertex and per-face
// colours for the GL-style models), then per tile the shading and box resolve of every
// pixel from the visibility buffer. Internal to render/.
#pragma once

#include <vector>

#include "glint/core/image.h"
#include "glint/shade/lighting.h"
#include "render/visible_frame.h"

namespace glint::render {

// Everything shading needs that depends on shading parameters only.
struct ShadingState {
  struct ObjectShading {
    ShadingModel model = ShadingModel::gouraud;
    shade::SurfaceMaterial front, back;  // back = front unless the object has a back material
  };
  std::vector<shade::EyeLight> lights;
  shade::LightingInputs inputs;  // points into `lights`
  bool two_sided = false;
  bool clamp = true;
  vec3 background{0.0f};
  std::vector<ObjectShading> objects;
  // Lit colours of the GL per-vertex models (front, and back when two-sided); empty slots for
  // objects that do not need them.
  std::vector<vec3> vertex_front, vertex_back;  // per frame vertex (gouraud, flat_provoking)
  std::vector<vec3> face_front, face_back;      // per frame triangle (flat)
  // Debug layers
  bool debug = false;
  int debug_light = -1;
};

// Builds the state, running per-vertex and per-face lighting in parallel.
void prepare_shading(const Scene& scene, const RenderOptions& options, const VisibleFrame& frame,
                     ShadingState& state);

// The channel names of the output image for these options.
std::vector<std::string> output_channels(const RenderOptions& options);

struct RegionCounts {
  size_t shaded = 0;
  size_t covered = 0;
};

// Shades and resolves the pixels of [x0, x1) × [y0, y1) into `image`.
RegionCounts shade_region(const ShadingState& state, const VisibleFrame& frame, int x0, int y0,
                          int x1, int y1, FloatImage& image);

}  // namespace glint::render
