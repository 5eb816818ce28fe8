// glint's version, recorded in image metadata and printed by `glint --version`.
#pragma once

namespace glint {
inline constexpr const char* kVersion = "0.1.0";
inline constexpr int kFormatVersion = 1;  // the `glint 1` line scene files start with
}  // namespace glint
