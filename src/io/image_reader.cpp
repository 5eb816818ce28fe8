// Reads through the OpenImageIO module (io/oiio_module.h, loaded on the first read), except the
// headers of PNG files like glint's own (io/png_file.h, for the batch's up-to-date check): the
// module's reason strings become glint::Error (for tests and tools) or located diagnostics (for
// images a scene names) here, and nowhere else.
#include "glint/io/image_reader.h"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <memory>
#include <system_error>

#include "glint/core/error.h"
#include "io/metadata.h"
#include "io/oiio_module.h"
#include "io/png_file.h"

namespace glint::io {

namespace fs = std::filesystem;

namespace {

// Why `path` cannot be read as an image file, in the operating system's words; empty when it
// can. Checked on the opened descriptor (non-blocking, so that a FIFO cannot hang the open):
// a FIFO, a device or /dev/zero would block or never end in the image reader.
std::string open_error(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::error_code(errno, std::generic_category()).message();
  struct stat st {};
  const bool stat_ok = ::fstat(fd, &st) == 0;
  const int stat_errno = errno;
  ::close(fd);
  if (!stat_ok) return std::error_code(stat_errno, std::generic_category()).message();
  if (S_ISDIR(st.st_mode)) return "it is a directory";
  if (!S_ISREG(st.st_mode)) return "it is not a regular file";
  return {};
}

// The module, after checking that `path` can be opened as an image file; null with the reason
// in `why`.
const OiioModule* readable(const std::string& path, std::string& why) {
  if (why = open_error(path); !why.empty()) return nullptr;
  return oiio_module(why);
}

// The header of `path`; false with the reason in `why`.
bool read_info_of(const std::string& path, ImageFileInfo& info, std::string& why) {
  if (why = open_error(path); !why.empty()) return false;
  // Plain RGB/RGBA PNG headers (glint's own outputs) without the module (io/png_file.h).
  if (std::optional<ImageFileInfo> png = read_png_info(path)) {
    info = std::move(*png);
    unpack_attributes(info.metadata);
    return true;
  }
  const OiioModule* oiio = oiio_module(why);
  if (oiio == nullptr || !oiio->read_info(path, info, why)) return false;
  unpack_attributes(info.metadata);
  return true;
}

// Channels [0, channels) of `path` (all when channels < 0) as float; false with the reason.
bool read_pixels(const std::string& path, int channels, FloatImage& img, std::string& why) {
  const OiioModule* oiio = readable(path, why);
  return oiio != nullptr && oiio->read(path, channels, img, why);
}

void report(const ImageSource& src, const std::string& why, Diagnostics& diags) {
  diags.error(src.loc, fmt::format("cannot read {} \"{}\": {}", src.what, src.path, why),
              std::string(src.hint));
}

[[noreturn]] void throw_cannot_read(const std::string& path, const std::string& why) {
  throw Error(fmt::format("cannot read \"{}\": {}", path, why));
}

}  // namespace

FloatImage read_image(const std::string& path) {
  FloatImage img;
  std::string why;
  if (!read_pixels(path, -1, img, why)) throw_cannot_read(path, why);
  return img;
}

ImageFileInfo read_image_info(const std::string& path) {
  ImageFileInfo info;
  std::string why;
  if (!read_info_of(path, info, why)) throw_cannot_read(path, why);
  return info;
}

std::optional<ImageFileInfo> read_image_info(const ImageSource& src, Diagnostics& diags) {
  ImageFileInfo info;
  std::string why;
  if (!read_info_of(src.path, info, why)) {
    report(src, why, diags);
    return std::nullopt;
  }
  return info;
}

std::optional<FloatImage> read_image(const ImageSource& src, int channels, Diagnostics& diags) {
  FloatImage img;
  std::string why;
  if (!read_pixels(src.path, std::max(channels, 0), img, why)) {
    report(src, why, diags);
    return std::nullopt;
  }
  return img;
}

}  // namespace glint::io
