// Which scene object each pixel shows, for the preview's pixel pick: a render post pass that
// reads the visibility buffer (triangle id per sample -> the triangle's object) and changes
// no pixel. Does not shade.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glint/render/post_pass.h"

namespace glint::serve {

struct PixelObjects {
  int width = 0, height = 0;
  // Per pixel (rows top-down): the index into Scene::objects that most of the pixel's samples
  // see (ties: the one seen by the lowest sample), or -1 where no sample sees a triangle.
  std::vector<int32_t> object;
  // Per pixel: that object's sample there is a back face.
  std::vector<uint8_t> back_facing;
};

// Fills `out` on every frame it runs in; `out` must outlive the render.
class PixelObjectsPass : public render::PostPass {
 public:
  explicit PixelObjectsPass(PixelObjects& out) : m_out(&out) {}
  std::string_view name() const override { return "pixel objects"; }
  void run(const Scene& scene, const render::VisibleView& frame, FloatImage& image) const override;

 private:
  PixelObjects* m_out;
};

// What a pick reports about the surface at a pixel.
struct PixelSurface {
  std::string object;    // Object::name
  std::string material;  // the material that shades it there (the back one on a back face
                         // of a two-sided light model with a `back` material)
  bool back_facing = false;
};

// The surface at (x, y) of `pixels` made from `scene`; nullopt for the background or a pixel
// outside.
std::optional<PixelSurface> surface_at(const PixelObjects& pixels, const Scene& scene, int x,
                                       int y);

}  // namespace glint::serve
