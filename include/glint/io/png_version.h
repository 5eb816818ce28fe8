// The libpng version glint's PNG files are written and read with (io/png_file.h), for
// `glint --version`: libpng decides the bytes of every PNG glint writes.
#pragma once

namespace glint::io {

// The version of the libpng loaded at run time, e.g. "1.6.39".
const char* png_runtime_version();

}  // namespace glint::io
