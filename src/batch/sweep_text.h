// Numbers of a sweep as text, shared by the sweep's parser (sweep.cpp) and its manifests
// (sweep_manifest.cpp). Private to batch/.
#pragma once

#include <charconv>
#include <string>

namespace glint::batch {

// The shortest text that reads back as `v` (std::to_chars), with -0 written as 0.
inline std::string shortest(double v) {
  if (v == 0.0) v = 0.0;
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;  // 64 characters hold any double
  return std::string(buf, end);
}

}  // namespace glint::batch
