// The clip-space transform of a vertex, summed in the order OpenGL on llvmpipe sums it. Does
// not form matrices: the model-view and MVP products stay glm's (left to right, as Mesa's
// _math_matrix_mul_matrix).
#pragma once

#include <cmath>

#include "glint/core/math.h"

namespace glint::render {

// m·p as ((m0·x + m1·y) + m2·z) + m3·w, each step one fused multiply-add, as the MUL/MAD chain
// of Mesa's fixed-function vertex program (ffvertex_prog.c emit_matrix_transform_vec4) and
// GLSL's ftransform() compile on llvmpipe (LLVM fuses llvm.fmuladd where the CPU has FMA).
// glm's operator* sums pairwise, (m0·x + m1·y) + (m2·z + m3·w), which can move a snapped
// vertex by one sub-pixel step and so hand an edge pixel to the neighbouring triangle. (On the
// 35 conformance renders the order alone changed no pixel; the fused viewport transform in
// raster/setup.cpp was what moved them. Both follow the same source reading.)
inline vec4 transform_left_to_right(const mat4& m, const vec4& p) {
  vec4 r;
  for (int i = 0; i < 4; ++i) {
    float s = m[0][i] * p.x;
    s = std::fma(m[1][i], p.y, s);
    s = std::fma(m[2][i], p.z, s);
    r[i] = std::fma(m[3][i], p.w, s);
  }
  return r;
}

}  // namespace glint::render
