// The vertex stage: object -> world -> eye -> clip for every object, normals through the
// inverse transpose of the model-view and the object's normals policy. Internal to render/.
#pragma once

#include "render/visible_frame.h"

namespace glint::render {

// Fills frame.view/projection/ranges/clip/eye_*/indices/triangle_object.
// Parallel over objects and vertex ranges in the current arena; the result does not depend
// on threads.
void run_vertex_stage(const Scene& scene, VisibleFrame& frame);

// The eye-space face normal of frame triangle `tri`, after its object's normals policy, from
// the mesh the frame keeps (frame.key): made where asked (flat shading, post passes), since a
// frame-wide array would cost every frame a pass over all triangles.
vec3 eye_face_normal(const VisibleFrame& frame, uint32_t tri);

// The GL_RESCALE_NORMAL factor of a model-view matrix (Mesa's update_modelview_scale).
float rescale_normal_factor(const mat4& model_view);

}  // namespace glint::render
