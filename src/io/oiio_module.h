// The seam between io/ and its OpenImageIO module. Debian's OpenImageIO pulls in ~260 shared
// libraries (0.3-0.5 s of start-up), so everything that calls OIIO is built as a separate
// shared object, libglint_oiio.so (src/io/oiio/), that io/ loads with dlopen the first time an
// EXR, TIFF or JPEG file is written or an image file read: `glint check`, `glint --version`,
// planning a batch, PNG output and reading glint's PNG headers (io/png_file.h) never load it. The
// module exports one C symbol returning a table of functions; the table's ABI number and size are
// checked before it is used. Both sides are built by the same build with the same compiler, so the
// functions pass C++ types. Private to io/ (no OIIO header here).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "glint/core/image.h"
#include "glint/io/image_reader.h"
#include "io/pixel_block.h"

namespace glint::io {

// Where text would be drawn, relative to the left end of its baseline (y down), in pixels.
struct TextExtent {
  int xbegin = 0, xend = 0, ybegin = 0, yend = 0;
};

// Bumped whenever OiioModule or a type it passes changes.
inline constexpr std::uint32_t kOiioModuleAbi = 3;

struct OiioModule {
  std::uint32_t abi = 0;   // kOiioModuleAbi of the module's build
  std::uint32_t size = 0;  // sizeof(OiioModule) of the module's build
  // Encodes `block` into `bytes` in memory (OIIO's "oiio:ioproxy"), the format from the
  // extension of `path`, which is only named, never opened; returns why not, or empty. No
  // encoder touches a file, so none can fail on a full disk: libjpeg's default error handler
  // calls exit(1) on a failed write, and io/ writes the bytes itself (image_writer.cpp).
  std::string (*encode)(const std::string& path, const PixelBlock& block,
                        std::vector<unsigned char>& bytes) = nullptr;
  // The header of `path`; false with the reason in `why`.
  bool (*read_info)(const std::string& path, ImageFileInfo& info, std::string& why) = nullptr;
  // Channels [0, min(channels, the file's)) as float (all of them when channels < 0); false
  // with the reason in `why`.
  bool (*read)(const std::string& path, int channels, FloatImage& img, std::string& why) = nullptr;

  // For contact sheets (OIIO's ImageBufAlgo; the font is a TrueType/OpenType file path):
  // `src` resized to width x height (same channels) into `out`; false with the reason.
  bool (*resize)(const FloatImage& src, int width, int height, FloatImage& out,
                 std::string& why) = nullptr;
  // The extent of `text` at `font_size` pixels; false with the reason.
  bool (*text_size)(const std::string& text, int font_size, const std::string& font,
                    TextExtent& extent, std::string& why) = nullptr;
  // Draws `text` in `color` (one value per channel of `img`) with its baseline's left end at
  // (x, baseline); false with the reason.
  bool (*render_text)(FloatImage& img, int x, int baseline, const std::string& text, int font_size,
                      const std::string& font, const std::vector<float>& color,
                      std::string& why) = nullptr;
};

// The module's one exported symbol, and its name for dlsym.
extern "C" const OiioModule* glint_oiio_module();
inline constexpr const char* kOiioModuleSymbol = "glint_oiio_module";
// The module's file name, and the environment variable that names its path instead.
inline constexpr const char* kOiioModuleFile = "libglint_oiio.so";
inline constexpr const char* kOiioModuleEnv = "GLINT_OIIO_MODULE";

// The module, loaded on the first call (once per process, thread-safe), or null with the
// reason in `why` ("cannot load the image module: ..."). Looked for at $GLINT_OIIO_MODULE alone
// when that is set; else next to the executable, then in the installed layout relative to it
// (bin/../lib/glint/), then where this build tree made it (test and bench binaries).
const OiioModule* oiio_module(std::string& why);

}  // namespace glint::io
