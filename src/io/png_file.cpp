// PNG files with libpng (io/png_file.h): the encoder and the header reader. libpng reports errors
// by longjmp to the setjmp in write_png() and read_header(), so those functions hold no C++
// object with a destructor, no libpng call that can fail runs outside them, and the callbacks
// never let a C++ exception cross libpng's C frames (nor longjmp out of a catch handler).
#include "io/png_file.h"

#include <fcntl.h>
#include <png.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <bit>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "glint/io/png_version.h"

namespace glint::io {

const char* png_runtime_version() {
  return png_get_libpng_ver(nullptr);
}

namespace {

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
  bool failed = false;
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + size);
  } catch (...) {  // bad_alloc or length_error; png_error only once the handler has ended
    failed = true;
  }
  if (failed) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

// The colour chunks OIIO 2.4's PNG writer derives from oiio:ColorSpace (pngoutput.cpp): "sRGB"
// gets sRGB, gAMA and cHRM; "Linear" a gAMA of 1; a name starting with "Gamma" the gAMA of the
// number after that word (1 / gamma; a number outside [0.01, 10], or none, counts as
// oiio:Gamma, which glint never sets: 1); any other name nothing but its text chunk.
struct ColourChunks {
  enum Kind { none, srgb, gamma } kind = none;
  float file_gamma = 1.0f;  // the gAMA chunk's value: 1 / display gamma
};

ColourChunks colour_chunks(const PixelBlock& block) {
  ColourChunks c;
  for (const auto& [key, value] : block.attributes) {
    if (key != "oiio:ColorSpace") continue;
    if (strcasecmp(value.c_str(), "sRGB") == 0) {
      c.kind = ColourChunks::srgb;
    } else if (strcasecmp(value.c_str(), "Linear") == 0) {
      c.kind = ColourChunks::gamma;
    } else if (strncasecmp(value.c_str(), "Gamma", 5) == 0) {
      float g = std::strtof(value.c_str() + 5, nullptr);
      if (!(g >= 0.01f && g <= 10.0f)) g = 1.0f;
      c.kind = ColourChunks::gamma;
      c.file_gamma = 1.0f / g;
    }
  }
  return c;
}

// Every libpng call of the encoder; false after a libpng error (the message is in the sink).
// Only trivially destructible locals here: png_error longjmps to the setjmp below.
bool write_png(png_structp png, png_infop info, const PixelBlock& block, const ColourChunks& colour,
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
  if (colour.kind == ColourChunks::srgb) {
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  }
  if (colour.kind == ColourChunks::gamma) png_set_gAMA(png, info, double(colour.file_gamma));
  if (text_count > 0) png_set_text(png, info, text, text_count);
  png_write_info(png, info);
  // PNG stores 16-bit samples big-endian.
  if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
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
  std::vector<png_text> text(block.attributes.size());  // value-initialised: lengths 0
  for (size_t i = 0; i < text.size(); ++i) {
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(block.attributes[i].first.c_str());
    text[i].text = const_cast<char*>(block.attributes[i].second.c_str());
  }
  const ColourChunks colour = colour_chunks(block);

  Sink sink;
  bytes.clear();
  sink.bytes = &bytes;
  // The create calls catch their own errors (null on failure); the others here cannot fail.
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) return "libpng cannot start (out of memory)";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "libpng cannot start (out of memory)";
  }
  png_set_write_fn(png, &sink, on_write, on_flush);
  const bool ok = write_png(png, info, block, colour, text.data(), int(text.size()), rows.data());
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

// The header fields, copied out while libpng's errors still land here.
struct Header {
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour_type = 0;
};

// Reads the chunks before the first IDAT; false after a libpng error. png_get_IHDR checks
// the header again (and can png_error), so it runs here too. No chunk may claim more bytes
// than the file has: libpng allocates a chunk's declared length before reading it (Debian's
// build sets no limit), so a damaged length would otherwise allocate up to 2 GiB; and libpng
// only warns about a chunk over the limit (a "benign error") unless benign errors are errors.
bool read_header(png_structp png, png_infop info, std::FILE* file, png_alloc_size_t max_chunk,
                 Header& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_chunk_malloc_max(png, max_chunk);
  png_set_benign_errors(png, 0);
  png_init_io(png, file);
  png_read_info(png, info);
  png_get_IHDR(png, info, &h.width, &h.height, &h.depth, &h.colour_type, nullptr, nullptr, nullptr);
  return true;
}

// Keys OIIO's PNG reader renames or parses (OIIO 2.4: Description, Author, Title; XMP and
// Exif packets), and oiio:Gamma, which OIIO places before the colour space of a gamma-1 file:
// such a file goes to OIIO.
bool oiio_interprets(const char* key) {
  for (const char* k : {"Description", "Author", "Title", "oiio:Gamma"}) {
    if (strcasecmp(key, k) == 0) return true;
  }
  return strncasecmp(key, "XML:", 4) == 0 || strncasecmp(key, "Raw profile type", 16) == 0;
}

// What OIIO reports of a header libpng has read, or nullopt where OIIO derives more than the
// width, height, channels, depth, colour space and text chunks (see read_png_info). Only
// getters that cannot fail are called here.
std::optional<ImageFileInfo> info_from(png_structp png, png_infop info, const Header& h) {
  if ((h.depth != 8 && h.depth != 16) ||
      (h.colour_type != PNG_COLOR_TYPE_RGB && h.colour_type != PNG_COLOR_TYPE_RGB_ALPHA)) {
    return std::nullopt;
  }
  // tRNS would add an alpha channel; the others become attributes OIIO derives.
  if (png_get_valid(
          png, info,
          PNG_INFO_tRNS | PNG_INFO_tIME | PNG_INFO_pHYs | PNG_INFO_iCCP | PNG_INFO_eXIf) != 0) {
    return std::nullopt;
  }
  ImageFileInfo out;
  out.width = int(h.width);
  out.height = int(h.height);
  out.channel_names = {"R", "G", "B"};
  if (h.colour_type == PNG_COLOR_TYPE_RGB_ALPHA) out.channel_names.push_back("A");
  out.type = h.depth == 16 ? PixelType::uint16 : PixelType::uint8;
  // OIIO's colour space of a PNG: "sRGB" unless a gAMA chunk (without sRGB) says "linear"; a
  // text chunk of that name replaces it in place.
  std::string colour_space = "sRGB";
  int intent = 0;
  double gamma = 0;
  if (png_get_sRGB(png, info, &intent) == 0 && png_get_gAMA(png, info, &gamma) != 0) {
    if (gamma != 1.0) return std::nullopt;  // OIIO names it after the gamma
    colour_space = "linear";
  }
  out.metadata.emplace_back("oiio:ColorSpace", colour_space);
  png_textp text = nullptr;
  const int count = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < count; ++i) {  // tEXt, zTXt and iTXt alike, as OIIO reads them
    if (oiio_interprets(text[i].key)) return std::nullopt;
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

// `path` opened for reading if it is a regular file, else null, and its size: non-blocking,
// so that a FIFO put there since the caller's check cannot hang the open.
std::FILE* open_regular(const std::string& path, off_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return nullptr;
  }
  size = st.st_size;
  std::FILE* file = ::fdopen(fd, "rb");
  if (file == nullptr) ::close(fd);
  return file;
}

struct CloseFile {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Owns libpng's read structs (the setjmp is in read_header, not in the owner's frame).
class ReadStructs {
 public:
  explicit ReadStructs(ReadState& state)
      : m_png(
            png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_read_error, on_read_warning)),
        m_info(m_png != nullptr ? png_create_info_struct(m_png) : nullptr) {}
  ~ReadStructs() { png_destroy_read_struct(&m_png, &m_info, nullptr); }
  ReadStructs(const ReadStructs&) = delete;
  ReadStructs& operator=(const ReadStructs&) = delete;
  png_structp png() const { return m_png; }
  png_infop info() const { return m_info; }

 private:
  png_structp m_png;
  png_infop m_info;
};

}  // namespace

std::optional<ImageFileInfo> read_png_info(const std::string& path) {
  off_t size = 0;
  const std::unique_ptr<std::FILE, CloseFile> file(open_regular(path, size));
  if (!file) return std::nullopt;
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    return std::nullopt;
  }
  std::rewind(file.get());
  ReadState state;
  const ReadStructs s(state);
  Header h;
  if (s.info() == nullptr ||
      !read_header(s.png(), s.info(), file.get(), png_alloc_size_t(size), h) || state.complained) {
    return std::nullopt;
  }
  return info_from(s.png(), s.info(), h);
}

}  // namespace glint::io
