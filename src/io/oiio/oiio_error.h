// OIIO's error text, shared by the files of the OpenImageIO module (io/oiio/, built as
// libglint_oiio.so). Private to io/oiio/.
#pragma once

#include <OpenImageIO/imageio.h>

#include <string>

namespace glint::io {

// The object's error, else OIIO's global one (create/open failures leave it there).
template <typename T>
std::string oiio_error(const T* object) {
  std::string e = object ? object->geterror() : std::string();
  if (e.empty()) e = OIIO::geterror();
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e.empty() ? "unknown OpenImageIO error" : e;
}

}  // namespace glint::io
