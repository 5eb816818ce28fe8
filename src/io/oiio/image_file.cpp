// The OpenImageIO module's image files (io/oiio/functions.h): encodes a PixelBlock that io/
// prepared into memory, reads headers and pixels. OIIO's bool + geterror() become a reason string
// here; io/ turns reasons into diagnostics or glint::Error. Built into libglint_oiio.so, never into
// the static io/ library.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <memory>

#include "io/oiio/functions.h"
#include "io/oiio/oiio_error.h"

namespace glint::io {

namespace {

OIIO::TypeDesc oiio_type(PixelType t) {
  switch (t) {
    case PixelType::uint8:
      return OIIO::TypeDesc::UINT8;
    case PixelType::uint16:
      return OIIO::TypeDesc::UINT16;
    case PixelType::half:
      return OIIO::TypeDesc::HALF;
    case PixelType::float32:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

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

}  // namespace

namespace oiio {

std::string encode(const std::string& path, const PixelBlock& block,
                   std::vector<unsigned char>& bytes) {
  OIIO::ImageSpec spec(block.width, block.height, int(block.channel_names.size()),
                       oiio_type(block.file_type));
  spec.channelnames = block.channel_names;
  spec.alpha_channel = block.alpha_channel;
  if (block.compression != nullptr) spec.attribute("compression", block.compression);
  // glint writes PNG itself (io/png_file.h); this PNG path is the reference its test compares
  // with, byte for byte.
  if (block.png_level >= 0) spec.attribute("png:compressionLevel", block.png_level);
  if (block.png_filter >= 0) spec.attribute("png:filter", block.png_filter);
  for (const auto& [key, value] : block.attributes) spec.attribute(key, value);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return oiio_error(out.get());
  if (!out->supports("ioproxy")) return "OpenImageIO cannot encode " + path + " in memory";
  bytes.clear();
  OIIO::Filesystem::IOVecOutput memory(bytes);
  void* proxy = &memory;
  spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  if (!out->open(path, spec)) return oiio_error(out.get());
  const bool wrote = out->write_image(oiio_type(block.data_type), block.data);
  const bool closed = out->close();
  if (!wrote || !closed) return oiio_error(out.get());
  return {};
}

bool read_info(const std::string& path, ImageFileInfo& info, std::string& why) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    why = oiio_error(in.get());
    return false;
  }
  info = info_of(in->spec());
  in->close();
  return true;
}

bool read(const std::string& path, int channels, FloatImage& img, std::string& why) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    why = oiio_error(in.get());
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int n = channels < 0 || channels > spec.nchannels ? spec.nchannels : channels;
  img.width = spec.width;
  img.height = spec.height;
  img.channel_names.assign(spec.channelnames.begin(), spec.channelnames.begin() + n);
  img.pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(n));
  if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    why = oiio_error(in.get());
    return false;
  }
  in->close();
  return true;
}

}  // namespace oiio

}  // namespace glint::io
