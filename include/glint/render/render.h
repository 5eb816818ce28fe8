// Renders a Scene into a scene-linear float RGBA image. One frame is a list of named passes,
// shared by render() and reshade():
//   vertex -> setup (clip, triangle setup, binning) -> lighting (face- and vertex-lit
//   colours) -> tiles (rasterize + shade, fused per tile) -> barrier -> post passes
// (reshade() skips vertex and setup and does not rasterize). The
// visibility is kept, so a change to shading-only parameters (materials, light colours,
// spot exponent and cutoff, attenuation, shading model, light-model flags) re-shades without
// rasterizing again. Does not do colour management or file output.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "glint/core/image.h"
#include "glint/core/parallel.h"
#include "glint/render/post_pass.h"
#include "glint/scene/scene.h"
#include "glint/shade/model.h"

namespace glint::render {

struct RenderOptions {
  int threads = 0;            // tile-pass threads; 0 = all cores. The image does not depend on it.
  bool debug_layers = false;  // add per-term layers (ambient, diffuse, specular, emission)
  int debug_light = -1;       // with debug_layers: also n.l, spot and attenuation of this light
  // The arena every pass runs in, shared by concurrent renders (a batch's jobs); the caller
  // owns it and it outlives the call. nullptr: a fresh arena of `threads` threads.
  par::task_arena* arena = nullptr;
  // Image-space passes run in order after the tile pass (edge lines, outlines); none today.
  std::vector<std::shared_ptr<const PostPass>> post_passes;
  // The shading models, one row per ShadingModel in enum order: shade::kModels, or a copy
  // with rows replaced (tests register a model this way).
  shade::ModelTable models = shade::kModels;
  // render(): also keep each shaded sample's interpolation weights in the visible frame
  // (12 bytes a shaded sample), so that every reshade() from it reads them instead of
  // computing perspective-correct barycentrics again: for the base frame of a sweep. The
  // images do not change.
  bool keep_weights = false;
};

// What visible-surface determination produced for one scene's geometry: transformed
// vertices, triangle setup and the visibility buffer. Immutable; opaque to callers.
class VisibleFrame;

// Work counts of one render (for benchmarks and --verbose); independent of thread count.
struct RenderStats {
  size_t triangles = 0;             // submitted
  size_t triangles_rasterized = 0;  // after clipping, culling and dropping degenerates
  size_t shaded = 0;                // shading-model evaluations (once per pixel and triangle)
  size_t covered_samples = 0;       // samples with a visible triangle
  // Wall time per stage, in milliseconds (these do depend on the machine).
  double vertex_ms = 0, setup_ms = 0, lighting_ms = 0, tiles_ms = 0, post_ms = 0;
  // The frame's large buffers, in bytes.
  size_t geometry_bytes = 0;    // transformed vertices, indices, triangle -> object
  size_t setup_bytes = 0;       // raster setup: snapped vertices, triangle records, bins
  size_t visibility_bytes = 0;  // triangle id and depth per sample
  size_t shading_bytes = 0;     // per-vertex / per-face lit colours of GL-style models
  size_t image_bytes = 0;       // the float image with its layers
};

struct RenderResult {
  FloatImage image;  // channels R, G, B, A (+ debug layers)
  std::shared_ptr<const VisibleFrame> visible;
  RenderStats stats;
};

// Throws glint::Error only for limits the builder cannot know (e.g. too many triangles).
RenderResult render(const Scene& scene, const RenderOptions& options);

// The same into `result`, reusing its buffers (image, and the visible frame when nobody
// else holds it) instead of allocating fresh memory: for frame after frame of a sweep or a
// benchmark. The image equals render(scene, options).image bit for bit.
void render(const Scene& scene, const RenderOptions& options, RenderResult& result);

// True when `b` differs from the scene `visible` was made from only in shading parameters,
// so reshade() applies. `why` gets the first difference otherwise.
bool can_reshade(const VisibleFrame& visible, const Scene& b, std::string* why = nullptr);

// Shades `scene` from stored visibility. Throws glint::Error when can_reshade() is false.
// The result equals render(scene, options).image bit for bit.
FloatImage reshade(const VisibleFrame& visible, const Scene& scene, const RenderOptions& options);

// The same into `image`, reusing its buffer instead of a fresh frame-sized allocation (whose
// page faults cost a sweep as much as a tenth of the re-shade): frame after frame of a sweep.
void reshade(const VisibleFrame& visible, const Scene& scene, const RenderOptions& options,
             FloatImage& image);

// What one reshade() leaves for the next: its frame-sized lit vertex and face colours and its
// per-thread tile buffers, so that frame after frame of a sweep writes into memory already
// faulted in instead of fresh pages. Opaque; one per caller thread (not shared by concurrent
// reshades).
struct ReshadeBuffers;

// The same as reshade(visible, scene, options, image), reusing `buffers` (made on the first
// call when null). The image does not depend on them.
void reshade(const VisibleFrame& visible, const Scene& scene, const RenderOptions& options,
             FloatImage& image, std::shared_ptr<ReshadeBuffers>& buffers);

}  // namespace glint::render
