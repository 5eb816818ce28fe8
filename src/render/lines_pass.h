// The edge-line post pass: every object's `lines { ... }` (Object::lines) drawn over the shaded
// image, in scene-linear light before the colour pipeline. render() and reshade() run it by
// themselves, before RenderOptions::post_passes, when the scene has lines (scene_has_lines).
// Private to render/.
#pragma once

#include "glint/render/post_pass.h"

namespace glint::render {

// True when some object draws edge lines or an outline.
bool scene_has_lines(const Scene& scene);
// True when some object draws an outline (which reads VisibleView::face_normals).
bool scene_has_outlines(const Scene& scene);

// Per frame: classifies each object's edges from the eye (geom::classify_edges on the
// object's shared adjacency, in object space), projects them from the clip-space vertices the
// rasterizer drew and draws them with raster::draw_lines, one call per distinct (width,
// colour) in order of first use; objects with `outline on` first get the image-space outline
// (raster::outline_coverage), one call per distinct colour. Objects are classified in
// parallel, each into its own list, concatenated in object order: the image does not depend
// on the number of threads.
class LinesPass final : public PostPass {
 public:
  std::string_view name() const override { return "lines"; }
  void run(const Scene& scene, const VisibleView& frame, FloatImage& image) const override;
};

}  // namespace glint::render
