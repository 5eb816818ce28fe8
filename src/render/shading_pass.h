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
  const Scene* scene = nullptr;  // meshes for face normals; outlives the state
  std::vector<shade::EyeLight> lights;
  shade::LightingInputs inputs;  // points into `lights`
  bool two_sided = false;
  bool clamp = true;
  vec3 background{0.0f};
  std::vector<ObjectShading> objects;
  // Lit colours of the GL per-vertex models (front, and back when two-sided); empty slots for
  // objects that do not need them.
  FrameVector<vec3> vertex_front, vertex_back;  // per frame vertex (gouraud, flat_provoking)
  FrameVector<vec3> face_front, face_back;      // per frame triangle (flat)
  // Debug layers
  bool debug = false;
  int debug_light = -1;
};

// Builds the state, running per-vertex and per-face lighting in parallel.
void prepare_shading(const Scene& scene, const RenderOptions& options, const VisibleFrame& frame,
                     ShadingState& state);

// The channel names of the output image for these options.
std::vector<std::string> output_channels(const RenderOptions& options);

// Most channels one request carries: RGB + 12 term channels + 3 debug-light channels.
inline constexpr size_t kMaxChannels = 3 + 12 + 3;

// One shading evaluation: triangle `id` (with its facing bit) covering `count` samples of
// tile-local pixel `pixel`, shaded at `pos` (the centroid of those samples).
struct Request {
  uint32_t id;
  uint32_t pixel;
  uint32_t count;
  vec2 pos;
};

// Per-thread buffers reused from tile to tile, so the shading pass does not allocate.
struct TileScratch {
  std::vector<Request> requests;
  std::vector<uint8_t> empty;  // per tile pixel: samples that see the background
  std::vector<float> colour;   // per request: RGB (+ debug channels)
};

struct RegionCounts {
  size_t shaded = 0;
  size_t covered = 0;
};

// Shades and resolves the pixels of [x0, x1) × [y0, y1) into `image`.
RegionCounts shade_region(const ShadingState& state, const VisibleFrame& frame, int x0, int y0,
                          int x1, int y1, FloatImage& image, TileScratch& scratch);

}  // namespace glint::render
