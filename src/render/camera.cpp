#include "glint/render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace glint::render {

mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.look_at, camera.up);
}

// Computed in double and rounded once, as glref does, so both renderers see the same floats.
mat4 projection_matrix(const Camera& camera, int width, int height) {
  const double aspect = double(width) / double(height);
  const double near_plane = camera.near_plane;
  const double far_plane = camera.far_plane;
  if (camera.projection == Projection::orthographic) {
    const double h = double(camera.ortho_height) / 2.0;
    return mat4(glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane));
  }
  return mat4(
      glm::perspective(glm::radians(double(camera.fov_y_deg)), aspect, near_plane, far_plane));
}

}  // namespace glint::render
