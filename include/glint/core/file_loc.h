// A position in a source file, printed `file:line:col`. Owned by value; the file is an index
// into the SourceManager, so a location never dangles. Does not know file names or text.
#pragma once

#include <cstdint>

namespace glint {

struct FileLoc {
  uint32_t file = 0;    // index into SourceManager; kNoFile for locations with no source
  uint32_t line = 0;    // 1-based; 0 = no location
  uint32_t column = 0;  // 1-based, in bytes
  uint32_t length = 1;  // span of the caret underline, in bytes

  static constexpr uint32_t kNoFile = 0xffffffffu;
  bool valid() const { return file != kNoFile && line != 0; }
};

inline constexpr FileLoc kNoLoc{FileLoc::kNoFile, 0, 0, 0};

}  // namespace glint
