// Reads through OpenImageIO: OIIO's bool + geterror() become glint::Error (for tests and
// tools) or located diagnostics (for images a scene names) here, and nowhere else.
#include "glint/io/image_reader.h"

#include <OpenImageIO/imageio.h>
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
#include "io/oiio_error.h"

namespace glint::io {

namespace fs = std::filesystem;

namespace {

PixelType pixel_type_of(OIIO::TypeDesc t) {
  if (t == OIIO::TypeDesc::UINT8) return PixelType::uint8;
  if (t == OIIO::TypeDesc::UINT16) return PixelType::uint16;
  if (t == OIIO::TypeDesc::HALF) return PixelType::half;
  return PixelType::float32;  // float, and anything glint does not write
}

ImageFileInfo info_of(const OIIO::ImageSpec& spec) {
  ImageFileInfo info;
  info.width = spec.width;
  info.height = spec.height;
  info.channel_names = spec.channelnames;
  info.type = pixel_type_of(spec.channelformats.empty() ? spec.format : spec.channelformats[0]);
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.type() == OIIO::TypeDesc::STRING) {
      info.metadata.emplace_back(p.name().string(), p.get_string());
    }
  }
  return info;
}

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

// The opened file, or null with the reason in `why`.
std::unique_ptr<OIIO::ImageInput> open(const std::string& path, std::string& why) {
  if (why = open_error(path); !why.empty()) return nullptr;
  auto in = OIIO::ImageInput::open(path);
  if (!in) why = oiio_error(in.get());
  return in;
}

void report(const ImageSource& src, const std::string& why, Diagnostics& diags) {
  diags.error(src.loc, fmt::format("cannot read {} \"{}\": {}", src.what, src.path, why),
              std::string(src.hint));
}

std::unique_ptr<OIIO::ImageInput> open_or_throw(const std::string& path) {
  std::string why;
  auto in = open(path, why);
  if (!in) throw Error(fmt::format("cannot read \"{}\": {}", path, why));
  return in;
}

// Channels [0, channels) of the open file as float; false (reason in `why`) on failure.
bool read_pixels(OIIO::ImageInput& in, int channels, FloatImage& img, std::string& why) {
  const OIIO::ImageSpec& spec = in.spec();
  img.width = spec.width;
  img.height = spec.height;
  img.channel_names.assign(spec.channelnames.begin(), spec.channelnames.begin() + channels);
  img.pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (!in.read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    why = oiio_error(&in);
    return false;
  }
  in.close();
  return true;
}

}  // namespace

FloatImage read_image(const std::string& path) {
  auto in = open_or_throw(path);
  FloatImage img;
  std::string why;
  if (!read_pixels(*in, in->spec().nchannels, img, why)) {
    throw Error(fmt::format("cannot read \"{}\": {}", path, why));
  }
  return img;
}

ImageFileInfo read_image_info(const std::string& path) {
  auto in = open_or_throw(path);
  ImageFileInfo info = info_of(in->spec());
  in->close();
  return info;
}

std::optional<ImageFileInfo> read_image_info(const ImageSource& src, Diagnostics& diags) {
  std::string why;
  auto in = open(src.path, why);
  if (!in) {
    report(src, why, diags);
    return std::nullopt;
  }
  ImageFileInfo info = info_of(in->spec());
  in->close();
  return info;
}

std::optional<FloatImage> read_image(const ImageSource& src, int channels, Diagnostics& diags) {
  std::string why;
  auto in = open(src.path, why);
  FloatImage img;
  if (!in || !read_pixels(*in, std::clamp(channels, 0, in->spec().nchannels), img, why)) {
    report(src, why, diags);
    return std::nullopt;
  }
  return img;
}

}  // namespace glint::io
