// PNG encoding with libpng (io/png_file.h). libpng reports errors by longjmp to the setjmp
// in write_png(), so that function holds no C++ object with a destructor, and the callbacks
// never let a C++ exception cross libpng's C frames.
#include "io/png_file.h"

#include <png.h>
#include <strings.h>
#include <zlib.h>

#include <bit>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <new>

namespace glint::io {

namespace {

static_assert(std::endian::native == std::endian::little, "16-bit rows are byte-swapped");

// Where libpng writes, and its error message (a fixed buffer: the error path allocates nothing).
struct Sink {
  std::vector<unsigned char>* bytes = nullptr;
  char error[256] = {};
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  Sink* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::strncpy(sink->error, message != nullptr ? message : "libpng error", sizeof sink->error - 1);
  png_longjmp(png, 1);
}

// Warnings (a libpng version note, say) change nothing in the file; OIIO drops them too.
void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, size_t size) {
  Sink* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");
  }
}

void on_flush(png_structp) {}

// What OIIO's PNG writer derives from oiio:ColorSpace (OIIO 2.4: "sRGB" gets the sRGB, gAMA and
// cHRM chunks, "Linear" a gamma of 1; other names nothing but their text chunk).
enum class ColourChunks { none, srgb, linear };

ColourChunks colour_chunks(const PixelBlock& block) {
  for (const auto& [key, value] : block.attributes) {
    if (key != "oiio:ColorSpace") continue;
    if (strcasecmp(value.c_str(), "sRGB") == 0) return ColourChunks::srgb;
    if (strcasecmp(value.c_str(), "Linear") == 0) return ColourChunks::linear;
  }
  return ColourChunks::none;
}

// Every libpng call; false after a libpng error (the message is in the sink). Only trivially
// destructible locals here: png_error longjmps to the setjmp below.
bool write_png(png_structp png, png_infop info, const PixelBlock& block, ColourChunks colour,
               png_text* text, int text_count, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  const bool alpha = block.channel_names.size() == 4;
  const int depth = block.file_type == PixelType::uint16 ? 16 : 8;
  png_set_IHDR(png, info, png_uint_32(block.width), png_uint_32(block.height), depth,
               alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (block.png_level >= 0) png_set_compression_level(png, block.png_level);
  // OIIO's choice (libpng would take Z_FILTERED for filtered rows): the same stream as OIIO's.
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  if (block.png_filter >= 0) png_set_filter(png, PNG_FILTER_TYPE_BASE, block.png_filter);
  if (colour == ColourChunks::srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  if (colour == ColourChunks::linear) png_set_gAMA(png, info, 1.0);
  if (text_count > 0) png_set_text(png, info, text, text_count);
  png_write_info(png, info);
  if (depth == 16) png_set_swap(png);  // PNG is big-endian
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const PixelBlock& block, std::vector<unsigned char>& bytes) {
  const size_t channels = block.channel_names.size();
  if (channels != 3 && channels != 4) return "PNG stores RGB or RGBA only";
  if (block.file_type != block.data_type ||
      (block.file_type != PixelType::uint8 && block.file_type != PixelType::uint16)) {
    return "PNG stores 8- or 16-bit integers only";
  }
  const size_t sample = block.file_type == PixelType::uint16 ? 2 : 1;
  const size_t row_bytes = size_t(block.width) * channels * sample;
  std::vector<png_bytep> rows(size_t(block.height));
  // libpng takes non-const rows but only reads them when writing.
  auto* first = static_cast<png_bytep>(const_cast<void*>(block.data));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = first + y * row_bytes;
  std::vector<png_text> text(block.attributes.size());
  for (size_t i = 0; i < text.size(); ++i) {
    text[i] = {};
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(block.attributes[i].first.c_str());
    text[i].text = const_cast<char*>(block.attributes[i].second.c_str());
  }

  Sink sink;
  bytes.clear();
  sink.bytes = &bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) return "libpng cannot start (out of memory)";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "libpng cannot start (out of memory)";
  }
  png_set_write_fn(png, &sink, on_write, on_flush);
  const bool ok =
      write_png(png, info, block, colour_chunks(block), text.data(), int(text.size()), rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) {
    bytes.clear();
    return std::string("PNG write error: ") + sink.error;
  }
  return {};
}

namespace {

// The reader's error and warning handlers: any complaint sends the file to OIIO.
struct ReadState {
  bool complained = false;
};

[[noreturn]] void on_read_error(png_structp png, png_const_charp) {
  static_cast<ReadState*>(png_get_error_ptr(png))->complained = true;
  png_longjmp(png, 1);
}

void on_read_warning(png_structp png, png_const_charp) {
  static_cast<ReadState*>(png_get_error_ptr(png))->complained = true;
}

// The chunks before the first IDAT; false after a libpng error.
bool read_header(png_structp png, png_infop info, std::FILE* file) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  return true;
}

// Keys OIIO's PNG reader renames or parses (OIIO 2.4: Description, Author, Title; XMP and
// Exif packets): such a file goes to OIIO.
bool oiio_interprets(const char* key) {
  for (const char* k : {"Description", "Author", "Title"}) {
    if (strcasecmp(key, k) == 0) return true;
  }
  return strncasecmp(key, "XML:", 4) == 0 || strncasecmp(key, "Raw profile type", 16) == 0;
}

// What OIIO reports of a header libpng has read, or nullopt where OIIO derives more than the
// width, height, channels, depth and plain text chunks (see read_png_info).
std::optional<ImageFileInfo> info_from(png_structp png, png_infop info) {
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour_type = 0;
  png_get_IHDR(png, info, &width, &height, &depth, &colour_type, nullptr, nullptr, nullptr);
  if ((depth != 8 && depth != 16) ||
      (colour_type != PNG_COLOR_TYPE_RGB && colour_type != PNG_COLOR_TYPE_RGB_ALPHA)) {
    return std::nullopt;
  }
  // tRNS would add an alpha channel; the others become attributes OIIO derives.
  if (png_get_valid(
          png, info,
          PNG_INFO_tRNS | PNG_INFO_tIME | PNG_INFO_pHYs | PNG_INFO_iCCP | PNG_INFO_eXIf) != 0) {
    return std::nullopt;
  }
  ImageFileInfo out;
  out.width = int(width);
  out.height = int(height);
  out.channel_names = {"R", "G", "B"};
  if (colour_type == PNG_COLOR_TYPE_RGB_ALPHA) out.channel_names.push_back("A");
  out.type = depth == 16 ? PixelType::uint16 : PixelType::uint8;
  // OIIO's colour space of a PNG: sRGB unless a gAMA chunk says linear; a text chunk of that
  // name replaces it in place.
  std::string colour_space = "sRGB";  // "linear" for a gamma of 1, in OIIO 2.4's case
  int intent = 0;
  double gamma = 0;
  if (png_get_sRGB(png, info, &intent) == 0 && png_get_gAMA(png, info, &gamma) != 0) {
    if (gamma != 1.0) return std::nullopt;  // OIIO names it after the gamma
    colour_space = "linear";
  }
  out.metadata.emplace_back("oiio:ColorSpace", colour_space);
  png_textp text = nullptr;
  const int count = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < count; ++i) {
    if (oiio_interprets(text[i].key)) return std::nullopt;  // tEXt, zTXt and iTXt alike
    bool replaced = false;
    for (auto& [key, value] : out.metadata) {
      if (strcasecmp(key.c_str(), text[i].key) != 0) continue;
      if (key != text[i].key) return std::nullopt;  // OIIO's case rule is not glint's to copy
      value = text[i].text;
      replaced = true;
    }
    if (!replaced) out.metadata.emplace_back(text[i].key, text[i].text);
  }
  return out;
}

}  // namespace

std::optional<ImageFileInfo> read_png_info(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rbe");
  if (file == nullptr) return std::nullopt;
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    std::fclose(file);
    return std::nullopt;
  }
  std::rewind(file);
  ReadState state;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_read_error, on_read_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  std::optional<ImageFileInfo> out;
  if (info != nullptr && read_header(png, info, file) && !state.complained) {
    out = info_from(png, info);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return out;
}

}  // namespace glint::io
