// The OpenImageIO module's image operations for contact sheets (io/oiio/functions.h): resizing
// and text through ImageBufAlgo, on glint's FloatImage wrapped without a copy. OIIO's bool +
// geterror() become a reason string here.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "io/oiio/functions.h"
#include "io/oiio/oiio_error.h"

namespace glint::io::oiio {

namespace {

namespace IBA = OIIO::ImageBufAlgo;

OIIO::ImageSpec float_spec(int width, int height, int channels) {
  return OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::FLOAT);
}

// The buffer's error, else OIIO's global one.
std::string buf_error(const OIIO::ImageBuf& buf) {
  std::string e = buf.geterror();
  if (e.empty()) return oiio_error<OIIO::ImageInput>(nullptr);
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e;
}

}  // namespace

bool resize(const FloatImage& src, int width, int height, FloatImage& out, std::string& why) {
  // ImageBuf wraps a writable buffer; src is only read.
  const OIIO::ImageBuf in(float_spec(src.width, src.height, src.channels()),
                          const_cast<float*>(src.pixels.data()));
  out.width = width;
  out.height = height;
  out.channel_names = src.channel_names;
  out.pixels.resize(size_t(width) * size_t(height) * size_t(src.channels()));
  OIIO::ImageBuf dst(float_spec(width, height, src.channels()), out.pixels.data());
  if (!IBA::resize(dst, in)) {
    why = buf_error(dst);
    return false;
  }
  return true;
}

bool text_size(const std::string& text, int font_size, const std::string& font, TextExtent& extent,
               std::string& why) {
  const OIIO::ROI r = IBA::text_size(text, font_size, font);
  if (!r.defined()) {
    // OIIO 2.4 sets no error for a font it cannot open.
    why = OIIO::geterror();
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    if (why.empty()) why = "OpenImageIO cannot draw text with this font";
    return false;
  }
  extent = {r.xbegin, r.xend, r.ybegin, r.yend};
  return true;
}

bool render_text(FloatImage& img, int x, int baseline, const std::string& text, int font_size,
                 const std::string& font, const std::vector<float>& color, std::string& why) {
  OIIO::ImageBuf buf(float_spec(img.width, img.height, img.channels()), img.pixels.data());
  if (!IBA::render_text(
          buf, x, baseline, text, font_size, font,
          OIIO::cspan<float>(color.data(), OIIO::cspan<float>::size_type(color.size())),
          IBA::TextAlignX::Left, IBA::TextAlignY::Baseline, 0)) {
    why = buf_error(buf);
    return false;
  }
  return true;
}

}  // namespace glint::io::oiio
