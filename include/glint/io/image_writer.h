// Writes image files with OpenImageIO (io/image_reader.h reads them). The format comes from the
// extension: EXR keeps every channel as half or float; PNG, TIFF and JPEG get the R, G, B channels
// only, quantised like OIIO does (NaN -> 0, else clamp(roundf(x * max))). Writes are atomic: a
// temporary file in the destination's directory, then a rename. Does not colour-convert; pixels are
// written as given.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "glint/core/image.h"

namespace glint::io {

enum class PixelType { uint8, uint16, half, float32 };

struct WriteOptions {
  PixelType type = PixelType::half;
  // Stored as string attributes (EXR header attributes, PNG text chunks, TIFF/JPEG metadata).
  // "Software" is set to "glint <version>" unless given here.
  std::vector<std::pair<std::string, std::string>> metadata;
};

// .png/.tif/.tiff/.jpg/.jpeg -> uint8, .exr -> half. Throws glint::Error for other extensions.
PixelType default_pixel_type(const std::string& path);
// png, exr, tif, tiff, jpg, jpeg, in any case.
bool is_supported_extension(const std::string& path);
// The bit depths a file of this extension stores, ascending: PNG and TIFF 8 and 16, JPEG 8,
// EXR 16 (half) and 32 (float); empty for an unsupported extension.
std::vector<int> supported_bit_depths(const std::string& path);
// The pixel type that stores `bits` (0: the format's default) in a file of this extension,
// or nullopt when the format cannot store it.
std::optional<PixelType> pixel_type_for_bits(const std::string& path, int bits);
// "uint8", "uint16", "half", "float"
const char* to_string(PixelType type);

// Which channels go to the file:
//   EXR: all of them, in order (beauty plus layers such as "diffuse.R"), zip compression.
//   PNG, JPEG, TIFF: R, G, B (looked up by name), no alpha. PNG's writer would quantise
//     premultiplied values and un-premultiply in integers; TIFF drops alpha too so that every
//     8/16-bit format holds the same display-encoded RGB.
// Valid types: EXR half/float32, PNG and TIFF uint8/uint16, JPEG uint8. Throws glint::Error
// (naming the path) for an invalid combination, a malformed image, or a failed write; on
// failure no file is created and an existing destination is untouched.
void write_image(const std::string& path, const FloatImage& img, const WriteOptions& options);

}  // namespace glint::io

// Callers that write images and read them back (tests, tools) get the reader with the writer.
#include "glint/io/image_reader.h"  // IWYU pragma: export
