// The choice every frame of the live preview makes: keep the visibility of the last full
// render and re-shade each new scene from it when only shading changed (render::can_reshade:
// same camera, image size, samples and per-object geometry), else render it fully and keep the
// new visibility. Either way the image equals render::render(scene) bit for bit. Not
// thread-safe (the preview calls it under its render lock). Does no colour management or file
// output.
#pragma once

#include <memory>
#include <string>

#include "glint/core/image.h"
#include "glint/render/render.h"
#include "glint/scene/scene.h"

namespace glint::serve {

enum class ShadePath { rendered, reshaded };

// The reason a re-shaded frame gives.
inline constexpr const char* kOnlyShadingChanged = "only shading changed";
// The reason the first frame gives for its full render.
inline constexpr const char* kFirstFrame = "the first frame";

struct Shot {
  FloatImage image;  // scene-linear, channels R, G, B, A
  ShadePath path = ShadePath::rendered;
  // kOnlyShadingChanged, kFirstFrame, or can_reshade's first difference ("the camera
  // changed").
  std::string why;
};

class Reshader {
 public:
  // Throws what render::render throws (glint::Error for limits, std::bad_alloc); the kept
  // visibility is then dropped (the next shot renders fully).
  Shot shade(const Scene& scene, const render::RenderOptions& options);
  // The visibility of the last full render (null before the first): what a re-shade of the
  // last shot's scene starts from.
  std::shared_ptr<const render::VisibleFrame> visible() const { return m_last.visible; }

 private:
  render::RenderResult m_last;  // its image is moved out into each rendered Shot
};

}  // namespace glint::serve
