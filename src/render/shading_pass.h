// The shading pass: per-frame lighting state (eye-space lights, the face- and vertex-lit
// colours of models the traits table says are lit there), then per tile the shading and box
// resolve of every pixel from the visibility buffer. Decodes visibility into batches of
// surface points for shade/'s models; never reads the Scene. Internal to render/.
#pragma once

#include <array>
#include <deque>
#include <vector>

#include "glint/core/image.h"
#include "glint/shade/lighting.h"
#include "glint/shade/model.h"
#include "render/visible_frame.h"

namespace glint::render {

// Everything shading needs that depends on shading parameters only.
struct ShadingState {
  struct ObjectShading {
    const shade::ModelTraits* model = nullptr;  // a row of the render's model table
    Material front, back;  // back = front unless the object has a back material
    // The lights that light it: the frame's `context`, or its own subset (light linking).
    const shade::ShadeContext* context = nullptr;
    const shade::LightingInputs* inputs = nullptr;
    int debug_light = -1;  // the debug light's index in `inputs->lights`, or -1
  };
  // The lights of one object with `lights [...]` (Object::lights), eye space.
  struct LinkedLights {
    std::vector<shade::EyeLight> lights;
    shade::LightingInputs inputs;  // points into `lights`
    shade::ShadeContext context;   // points into `inputs`
  };
  std::vector<shade::EyeLight> lights;
  shade::LightingInputs inputs;  // points into `lights`
  shade::ShadeContext context;   // points into `inputs`
  bool two_sided = false;
  vec3 background{0.0f};
  bool transparent = false;  // `background none`: alpha is coverage
  std::vector<ObjectShading> objects;
  std::deque<LinkedLights> linked;  // a deque: objects point into it
  // Lit colours of the face- and vertex-lit models (front, and back when two-sided); empty
  // when no object needs them.
  FrameVector<vec3> vertex_front, vertex_back;  // per frame vertex
  FrameVector<vec3> face_front, face_back;      // per frame triangle
  // Debug layers
  bool debug = false;
  int debug_light = -1;

  ShadingState() = default;
  ShadingState(const ShadingState&) = delete;  // `inputs` and `context` point into it
  ShadingState& operator=(const ShadingState&) = delete;
};

// Builds the state, running per-vertex and per-face lighting in parallel in the current arena.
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

// Surface points handed to a model at once: a run of requests of one object and facing, cut
// into batches of this many (the batch's arrays stay in L1 and light_batch's blocks fill).
inline constexpr size_t kShadeBatch = 256;

// One batch of surface points as structure of arrays (eye space) and the model's colours.
struct PointScratch {
  std::array<float, kShadeBatch> px, py, pz, nx, ny, nz, r, g, b;
  std::array<vec3, kShadeBatch> color;  // vertex colours at the points (colored objects only)
};

// Per-thread buffers reused from tile to tile, so the shading pass does not allocate.
struct TileScratch {
  std::vector<Request> requests;
  std::vector<uint8_t> empty;  // per tile pixel: samples that see the background
  std::vector<float> colour;   // per request: RGB (+ debug channels)
  PointScratch points;
  PointScratch right, down;    // the footprint (one pixel right, down) where a model asks
  PointScratch colored_point;  // one point at a time for objects with vertex colours
};

struct RegionCounts {
  size_t shaded = 0;
  size_t covered = 0;
};

// Shades and resolves the pixels of [x0, x1) × [y0, y1) into `image`. `keep`: store the
// region's interpolation weights there (VisibleFrame::tile_weights); `kept`: read them from
// there instead of computing them (the same numbers, so the same image).
RegionCounts shade_region(const ShadingState& state, const VisibleFrame& frame, int x0, int y0,
                          int x1, int y1, FloatImage& image, TileScratch& scratch,
                          std::vector<vec3>* keep = nullptr,
                          const std::vector<vec3>* kept = nullptr);

}  // namespace glint::render
