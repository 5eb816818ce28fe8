#include "glint/serve/reshader.h"

namespace glint::serve {

Shot Reshader::shade(const Scene& scene, const render::RenderOptions& options) {
  Shot shot;
  if (!m_last.visible) {
    shot.why = kFirstFrame;
  } else if (render::can_reshade(*m_last.visible, scene, &shot.why)) {
    shot.image = render::reshade(*m_last.visible, scene, options);
    shot.path = ShadePath::reshaded;
    shot.why = kOnlyShadingChanged;
    return shot;
  }
  // Reuses the last frame's buffers; on a throw the result may hold half a frame, so it is
  // dropped rather than re-shaded from.
  try {
    render::render(scene, options, m_last);
  } catch (...) {
    m_last = {};
    throw;
  }
  shot.image = std::move(m_last.image);
  shot.path = ShadePath::rendered;
  return shot;
}

}  // namespace glint::serve
