// libFuzzer target: heightfield expression text through the expression parser, then evaluated
// at a few points (the corners, the centre and an off-grid point of the unit square).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "glint/scene/expression.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<glint::scene::ExpressionError> errors;
  const auto e = glint::scene::Expression::parse(text, errors);
  if (!e) return 0;
  constexpr double kPoints[][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}, {0, 0}, {0.37, -0.81}};
  volatile double sink = 0;
  for (const auto& p : kPoints) sink = sink + e->evaluate(p[0], p[1]);
  return 0;
}
