// The camera's view and projection matrices, built exactly as glref (gluLookAt /
// gluPerspective / glOrtho via GLM) so images can be compared pixel for pixel.
#pragma once

#include "glint/core/math.h"
#include "glint/scene/scene.h"

namespace glint::render {

mat4 view_matrix(const Camera& camera);
mat4 projection_matrix(const Camera& camera, int width, int height);

}  // namespace glint::render
