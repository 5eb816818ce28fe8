// Writes image files: PNG with libpng, EXR, TIFF and JPEG with OpenImageIO (io/image_reader.h
// reads them). The format comes from the extension: EXR keeps every channel as half or float;
// PNG, TIFF and JPEG get the R, G, B channels only, quantised like OIIO does (NaN -> 0, else
// clamp(roundf(x * max))). The encoder works in memory; the bytes are written here, atomically: a
// temporary file in the destination's directory, then a rename. A destination that is a symbolic
// link (dangling or not) is refused, never replaced or written through. Does not colour-convert;
// pixels are written as given.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/core/image.h"

namespace glint::io {

enum class PixelType { uint8, uint16, half, float32 };

enum class ImageFormat { png, exr, tiff, jpeg, unknown };

// The extension of `path` with its dot, lower-cased (".png"); empty when it has none. The one
// place glint lower-cases an extension.
std::string lowercase_extension(const std::string& path);
// The format a path's extension names: .png, .exr, .tif/.tiff, .jpg/.jpeg in any case.
ImageFormat image_format(const std::string& path);
// "PNG", "EXR", "TIFF", "JPEG", "unknown"
const char* format_name(ImageFormat format);

// PNG zlib levels, 0 (stored) to 9 (smallest); the pixels never depend on the level.
inline constexpr int kMaxPngCompression = 9;
// The default of `glint render`: zlib's and OIIO's own default, so files are as they were.
inline constexpr int kDefaultPngCompression = 6;
// The default of sweep frames: a 1080p frame encodes about 6x faster than at level 6 (with the
// Up filter, below) for files about 25 % larger, and a sweep writes dozens of them.
inline constexpr int kFastPngCompression = 1;

struct WriteOptions {
  PixelType type = PixelType::half;
  // Stored as string attributes (EXR header attributes, PNG text chunks, TIFF/JPEG metadata).
  // "Software" is set to "glint <version>" unless given here.
  std::vector<std::pair<std::string, std::string>> metadata;
  // PNG and TIFF: also write the A channel, whose colour channels are given straight
  // (unassociated); stored as such (JPEG has no alpha and ignores it). EXR always writes every
  // channel, A included, and its colour is premultiplied by convention.
  bool alpha = false;
  // PNG only. Below kDefaultPngCompression libpng is also asked for the Up filter alone instead
  // of its adaptive choice among five filters, which costs as much as level-1 deflate itself.
  int png_compression = kDefaultPngCompression;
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
//   PNG, JPEG, TIFF: R, G, B (looked up by name); PNG and TIFF also A, straight, when
//     options.alpha is set (OIIO's writers would otherwise un-premultiply quantised values in
//     integers). Without it every 8/16-bit format holds the same display-encoded RGB.
//   Metadata: PNG and EXR keep every attribute; TIFF and JPEG carry the "glint:*" ones in
//     their ImageDescription, which read_image_info unpacks (io/metadata.h).
// Valid types: EXR half/float32, PNG and TIFF uint8/uint16, JPEG uint8. An invalid
// combination, a malformed image or a failed write is an error (naming the path) at `loc` in
// `diags`, and returns false; on failure no file is created and an existing destination is
// untouched.
bool write_image(const std::string& path, const FloatImage& img, const WriteOptions& options,
                 Diagnostics& diags, FileLoc loc = kNoLoc);
// The same for tools and tests without Diagnostics: throws glint::Error with the message.
void write_image(const std::string& path, const FloatImage& img, const WriteOptions& options);

// Writes `bytes` to `path` atomically (temporary file, then rename), like write_image: for
// reports and manifests. An error (naming the path) at `loc` in `diags` and false on failure.
bool write_file_atomic(const std::string& path, const std::string& bytes, Diagnostics& diags,
                       FileLoc loc = kNoLoc);

// Temporary files of writes in flight, for a signal handler: every write registers its
// temporary path before creating it and unregisters it after the rename, in a fixed table of
// kMaxTempFiles slots (a write finding no free slot fails with a diagnostic).
// remove_temp_files_in_flight unlinks every registered path and is async-signal-safe (atomics
// and unlink only): call it from a SIGINT/SIGTERM handler before _exit.
inline constexpr int kMaxTempFiles = 64;  // concurrent writes: one per batch job, -j <= 64
void remove_temp_files_in_flight() noexcept;

// glint's temporary name for `path`, attempt `n`, in process `pid`: "DIR/.STEM.tmp-PID-N.EXT".
std::string temp_path_for(const std::string& path, long pid, int n);
// Removes the temporary files that a killed glint left in `dir`: names matching the pattern of
// temp_path_for exactly whose PID is no live process. Returns how many it removed; a
// directory that cannot be read removes nothing.
int remove_stale_temp_files(const std::string& dir);

}  // namespace glint::io

// Callers that write images and read them back (tests, tools) get the reader with the writer.
#include "glint/io/image_reader.h"  // IWYU pragma: export
