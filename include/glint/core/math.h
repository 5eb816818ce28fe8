// Vector and matrix types used across glint (GLM, float, column-major like OpenGL).
#pragma once

#include <glm/glm.hpp>

namespace glint {
using glm::mat3;
using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;
}  // namespace glint
