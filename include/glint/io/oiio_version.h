// The OpenImageIO version the image module (io/oiio_module.h) was built against, known without
// loading the module: for `glint --version`, which must not pay the module's start-up.
#pragma once

namespace glint::io {

// "2.4.7.1" (from pkg-config at configure time), or "unknown".
const char* oiio_build_version();

}  // namespace glint::io
