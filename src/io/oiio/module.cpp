// The OpenImageIO module's one exported symbol: the table io/ checks and calls.
#include "io/oiio/functions.h"

namespace glint::io {

namespace {

constexpr OiioModule kModule{kOiioModuleAbi,   sizeof(OiioModule), &oiio::encode,
                             &oiio::read_info, &oiio::read,        &oiio::resize,
                             &oiio::text_size, &oiio::render_text};

}  // namespace

extern "C" __attribute__((visibility("default"))) const OiioModule* glint_oiio_module() {
  return &kModule;
}

}  // namespace glint::io
