// The library's error type for runtime failures that have no source location (I/O, colour
// configuration, image encoding). Scene mistakes are Diagnostics instead.
#pragma once

#include <stdexcept>
#include <string>

namespace glint {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace glint
