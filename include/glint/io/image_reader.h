// Reads image files with OpenImageIO (the headers of plain RGB/RGBA PNG files with libpng, as
// OIIO reports them, so that the batch's up-to-date check does not load OIIO): whole images for
// tests and tools, and images a scene names (heightfields), whose failures become diagnostics
// at the scene's `image "PATH"` value.
// Does not colour-convert, and does not decide what an image means (scene/ does).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/core/image.h"
#include "glint/io/image_writer.h"

namespace glint::io {

// What a file stores, without the pixels.
struct ImageFileInfo {
  int width = 0;
  int height = 0;
  std::vector<std::string> channel_names;
  PixelType type = PixelType::float32;                        // of the first channel
  std::vector<std::pair<std::string, std::string>> metadata;  // the string attributes
};

// Reads every channel as float (integer files scaled to 0..1). Throws glint::Error. For tests
// and tools that read back what they wrote.
FloatImage read_image(const std::string& path);
ImageFileInfo read_image_info(const std::string& path);

// An image a scene file names: where it is named, and how messages call it.
struct ImageSource {
  std::string path;            // as opened (already resolved against the scene's folder)
  FileLoc loc = kNoLoc;        // of the value that names it
  std::string_view what;       // "heightfield image": messages say `cannot read WHAT "PATH"`
  std::string_view hint = {};  // the hint of every "cannot read" error
};

// The header of `src`'s file, or nullopt after an error at src.loc (`cannot read WHAT "PATH":
// REASON`, REASON in the operating system's or OpenImageIO's words).
std::optional<ImageFileInfo> read_image_info(const ImageSource& src, Diagnostics& diags);

// The first `channels` channels of `src`'s file as float (all of them when the file has
// fewer), read without the others; or nullopt after an error at src.loc.
std::optional<FloatImage> read_image(const ImageSource& src, int channels, Diagnostics& diags);

}  // namespace glint::io
