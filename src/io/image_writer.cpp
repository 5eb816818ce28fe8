// Writes images: validates and packs the pixels, has them encoded in memory (PNG by libpng here,
// io/png_file.h; EXR, TIFF and JPEG by the OpenImageIO module, io/oiio_module.h, loaded on
// the first such write), then writes the bytes itself into a temporary file and renames it: no
// encoder ever touches the file, so a full disk is a write() error here and never libjpeg's
// exit(1). The encoders' reason strings become diagnostics here (the throwing write_image gives
// glint::Error for tools and tests).
#include "glint/io/image_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <regex>
#include <set>
#include <system_error>

#include "glint/core/error.h"
#include "glint/core/version.h"
#include "io/metadata.h"
#include "io/oiio_module.h"
#include "io/png_file.h"

namespace glint::io {

namespace fs = std::filesystem;

namespace {

using Format = ImageFormat;

// Attempts at a free temporary name before giving up (others writing the same file).
constexpr int kMaxTempAttempts = 1000;

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

constexpr const char* kUnsupported =
    "unsupported extension (use .png, .exr, .tif, .tiff, .jpg or .jpeg)";

bool type_allowed(Format f, PixelType t) {
  switch (f) {
    case Format::exr:
      return t == PixelType::half || t == PixelType::float32;
    case Format::png:
    case Format::tiff:
      return t == PixelType::uint8 || t == PixelType::uint16;
    case Format::jpeg:
      return t == PixelType::uint8;
    case Format::unknown:
      break;
  }
  return false;
}

const char* allowed_types(Format f) {
  switch (f) {
    case Format::exr:
      return "half or float";
    case Format::png:
    case Format::tiff:
      return "uint8 or uint16";
    case Format::jpeg:
      return "uint8";
    case Format::unknown:
      break;
  }
  return "none";
}

// OIIO's float -> integer rule (fmath.h convert_type: clamp(round(x * max))), with roundf
// rounding ties away from zero. Comparisons written so that NaN and -Inf give 0, +Inf max,
// and no out-of-range float is converted to int. In (0, kMax) the rounding is lround's
// without the libm call: v - trunc(v) is exact for v < 2^23, so "fraction >= 0.5" is the tie
// rule itself.
// Written as clamps then one rounding, without branches, so the packing loops vectorize: v
// clamped to [0, kMax] (NaN to 0) rounds to 0 below and to kMax above, as the two early
// returns of the rule would give.
template <typename T>
T quantize(float x) {
  constexpr float kMax = float(T(~T(0)));
  float v = x * kMax;
  v = v > 0.f ? v : 0.f;
  v = v < kMax ? v : kMax;
  const int whole = int(v);
  return T(whole + int(v - float(whole) >= 0.5f));
}

// The channels `index` (R, G, B and maybe A) of every pixel, quantised. The first M channels
// in order (RGB or RGBA of an RGBA image, the common case) take a loop with constant bounds.
template <typename T, size_t M>
bool pack_leading(const FloatImage& img, const std::vector<int>& index, std::vector<T>& out) {
  if (index.size() != M) return false;
  for (size_t k = 0; k < M; ++k)
    if (index[k] != int(k)) return false;
  const size_t n = size_t(img.width) * size_t(img.height);
  const size_t stride = size_t(img.channels());
  const float* in = img.pixels.data();
  T* o = out.data();
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < M; ++k) o[M * i + k] = quantize<T>(in[i * stride + k]);
  }
  return true;
}

template <typename T>
std::vector<T> pack_channels(const FloatImage& img, const std::vector<int>& index) {
  const size_t n = size_t(img.width) * size_t(img.height);
  const size_t stride = size_t(img.channels());
  const size_t m = index.size();
  std::vector<T> out(m * n);
  if (pack_leading<T, 3>(img, index, out) || pack_leading<T, 4>(img, index, out)) return out;
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < m; ++k) {
      out[m * i + k] = quantize<T>(img.pixels[i * stride + size_t(index[k])]);
    }
  }
  return out;
}

// Why `img` cannot be written, or empty.
std::string invalid_reason(const FloatImage& img) {
  if (img.width <= 0 || img.height <= 0 || img.channels() <= 0) {
    return "empty image (" + std::to_string(img.width) + "x" + std::to_string(img.height) + ", " +
           std::to_string(img.channels()) + " channels)";
  }
  const size_t expected = size_t(img.width) * size_t(img.height) * size_t(img.channels());
  if (img.pixels.size() != expected) {
    return "the image has " + std::to_string(img.pixels.size()) + " samples, " +
           std::to_string(expected) + " expected";
  }
  std::set<std::string> seen;
  for (const std::string& name : img.channel_names) {
    if (name.empty()) return "a channel has no name";
    if (!seen.insert(name).second) return "duplicate channel " + quoted(name);
  }
  return {};
}

// Longest temporary path the signal-safe table holds (PATH_MAX on Linux).
constexpr size_t kMaxTempPathBytes = 4096;

// A slot of the table of temporary files in flight. States: free, being filled, registered,
// claimed by the signal handler (which then owns the path and never gives it back).
enum TempSlotState : int { kSlotFree, kSlotFilling, kSlotRegistered, kSlotClaimed };
struct TempSlot {
  std::atomic<int> state{kSlotFree};
  char path[kMaxTempPathBytes];
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the states");
// The one mutable global of glint: a signal handler has no other way to find the files.
TempSlot g_temp_slots[kMaxTempFiles];

// The slot now holding `path`, or -1 (no free slot or a path too long).
int register_temp(const std::string& path) {
  if (path.size() >= kMaxTempPathBytes) return -1;
  for (int i = 0; i < kMaxTempFiles; ++i) {
    int expected = kSlotFree;
    if (!g_temp_slots[i].state.compare_exchange_strong(expected, kSlotFilling)) continue;
    std::memcpy(g_temp_slots[i].path, path.c_str(), path.size() + 1);
    g_temp_slots[i].state.store(kSlotRegistered);
    return i;
  }
  return -1;
}

void unregister_temp(int slot) {
  if (slot < 0) return;
  int expected = kSlotRegistered;
  // Fails only when the handler claimed it: the process is exiting and the handler unlinks.
  g_temp_slots[slot].state.compare_exchange_strong(expected, kSlotFree);
}

// A temporary file next to the destination, registered for the signal handler from before it
// exists until after the rename; removed and unregistered unless released.
class TempFile {
 public:
  TempFile() = default;
  ~TempFile() {
    if (!m_path.empty()) {
      std::error_code ec;
      fs::remove(m_path, ec);
    }
    unregister_temp(m_slot);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // Creates (O_EXCL) a free name "dir/.name.tmp-<pid>-<n>.ext", keeping the extension so that
  // OIIO picks the same format. Returns why not, or empty.
  std::string create(const std::string& path) {
    const fs::path dir =
        fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      return "directory " + quoted(dir.string()) +
             (fs::exists(dir, ec) ? " is not a directory" : " does not exist");
    }
    for (int n = 0; n < kMaxTempAttempts; ++n) {
      const std::string tmp = temp_path_for(path, long(::getpid()), n);
      const int slot = register_temp(tmp);
      if (slot < 0) {
        return "more than " + std::to_string(kMaxTempFiles) +
               " files are being written at once (or the path is too long)";
      }
      const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        ::close(fd);
        m_path = tmp;
        m_slot = slot;
        return {};
      }
      const int err = errno;
      unregister_temp(slot);
      if (err != EEXIST) {
        return "cannot create a temporary file in " + quoted(dir.string()) + ": " +
               std::generic_category().message(err);
      }
    }
    return "no free temporary file name in " + quoted(dir.string());
  }

  const std::string& path() const { return m_path; }
  // After the rename: nothing left to remove.
  void release() {
    m_path.clear();
    unregister_temp(m_slot);
    m_slot = -1;
  }

 private:
  std::string m_path;
  int m_slot = -1;
};

// Renames the finished temporary file onto `path`; returns why not, or empty.
std::string commit(TempFile& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp.path(), path, ec);
  if (ec) return "cannot rename " + quoted(tmp.path()) + " to it: " + ec.message();
  tmp.release();
  return {};
}

}  // namespace

std::string lowercase_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

ImageFormat image_format(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".exr") return Format::exr;
  if (ext == ".png") return Format::png;
  if (ext == ".tif" || ext == ".tiff") return Format::tiff;
  if (ext == ".jpg" || ext == ".jpeg") return Format::jpeg;
  return Format::unknown;
}

const char* format_name(ImageFormat f) {
  switch (f) {
    case Format::exr:
      return "EXR";
    case Format::png:
      return "PNG";
    case Format::tiff:
      return "TIFF";
    case Format::jpeg:
      return "JPEG";
    case Format::unknown:
      break;
  }
  return "unknown";
}

bool is_supported_extension(const std::string& path) {
  return image_format(path) != Format::unknown;
}

std::vector<int> supported_bit_depths(const std::string& path) {
  switch (image_format(path)) {
    case Format::exr:
      return {16, 32};
    case Format::png:
    case Format::tiff:
      return {8, 16};
    case Format::jpeg:
      return {8};
    case Format::unknown:
      break;
  }
  return {};
}

std::optional<PixelType> pixel_type_for_bits(const std::string& path, int bits) {
  const Format f = image_format(path);
  if (f == Format::unknown) return std::nullopt;
  if (bits == 0) return default_pixel_type(path);
  const PixelType t = f == Format::exr ? (bits == 16 ? PixelType::half : PixelType::float32)
                                       : (bits == 8 ? PixelType::uint8 : PixelType::uint16);
  const std::vector<int> depths = supported_bit_depths(path);
  if (std::find(depths.begin(), depths.end(), bits) == depths.end()) return std::nullopt;
  return t;
}

PixelType default_pixel_type(const std::string& path) {
  switch (image_format(path)) {
    case Format::exr:
      return PixelType::half;
    case Format::png:
    case Format::tiff:
    case Format::jpeg:
      return PixelType::uint8;
    case Format::unknown:
      break;
  }
  throw Error("cannot write " + quoted(path) + ": " + kUnsupported);
}

const char* to_string(PixelType type) {
  switch (type) {
    case PixelType::uint8:
      return "uint8";
    case PixelType::uint16:
      return "uint16";
    case PixelType::half:
      return "half";
    case PixelType::float32:
      return "float";
  }
  return "?";
}

namespace {

// Why `path` may not be written, or empty: a symbolic link is refused, dangling or not. The
// rename would replace the link by the file (losing the link), and writing through it would
// put a scene's output wherever the link points, outside the folder it is confined to. The
// rename itself never follows a link, so a link made after this check is replaced, never
// written through.
std::string destination_problem(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return {};
  std::error_code ec;
  const fs::path target = fs::read_symlink(path, ec);
  return "it is a symbolic link" + (ec ? std::string() : " (to " + quoted(target.string()) + ")") +
         "; glint does not write through or replace links: write to the target, or remove the "
         "link";
}

// Writes `size` bytes to a temporary file next to `path` and renames it onto `path`; returns
// why not (the temporary file is removed then), or empty.
std::string write_bytes(const std::string& path, const void* data, size_t size) {
  if (std::string reason = destination_problem(path); !reason.empty()) return reason;
  TempFile tmp;
  if (std::string reason = tmp.create(path); !reason.empty()) return reason;
  const int fd = ::open(tmp.path().c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) return std::generic_category().message(errno);
  const char* bytes = static_cast<const char*>(data);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      return std::generic_category().message(err);
    }
    done += size_t(n);
  }
  if (::close(fd) != 0) return std::generic_category().message(errno);
  return commit(tmp, path);
}

// libpng's PNG_FILTER_UP: each row stored as its difference from the row above.
constexpr int kPngUpFilter = 0x20;

// Writes the file; returns why it could not ("cannot write PATH: " follows), or empty.
std::string write_file(const std::string& path, const FloatImage& img,
                       const WriteOptions& options) {
  const Format format = image_format(path);
  if (format == Format::unknown) return kUnsupported;
  if (!type_allowed(format, options.type)) {
    return std::string(format_name(format)) + " cannot store " + to_string(options.type) +
           " pixels (use " + allowed_types(format) + ")";
  }
  if (std::string reason = invalid_reason(img); !reason.empty()) return reason;

  PixelBlock block;
  block.width = img.width;
  block.height = img.height;
  block.file_type = options.type;
  std::vector<uint8_t> u8_data;
  std::vector<uint16_t> u16_data;
  if (format == Format::exr) {
    block.channel_names = img.channel_names;
    const auto a = std::find(img.channel_names.begin(), img.channel_names.end(), "A");
    block.alpha_channel = a == img.channel_names.end() ? -1 : int(a - img.channel_names.begin());
    block.compression = "zip";
    block.data = img.pixels.data();
    block.data_type = PixelType::float32;  // OIIO converts to half itself
  } else {
    // PNG and TIFF with alpha get A too, unassociated (straight) as given; JPEG has none.
    const bool alpha = options.alpha && format != Format::jpeg;
    block.channel_names = {"R", "G", "B"};
    if (alpha) block.channel_names.push_back("A");
    std::vector<int> index;
    for (const std::string& name : block.channel_names) {
      const auto it = std::find(img.channel_names.begin(), img.channel_names.end(), name);
      if (it == img.channel_names.end()) {
        return std::string(format_name(format)) + " output needs channels " +
               (alpha ? "R, G, B and A" : "R, G and B") + "; the image has no " + quoted(name);
      }
      index.push_back(int(it - img.channel_names.begin()));
    }
    if (alpha) {
      block.alpha_channel = 3;
      // OIIO would otherwise un-premultiply the quantised values (in integers) itself.
      block.attributes.emplace_back("oiio:UnassociatedAlpha", "1");
    }
    if (options.type == PixelType::uint8) {
      u8_data = pack_channels<uint8_t>(img, index);
      block.data = u8_data.data();
      block.data_type = PixelType::uint8;
    } else {
      u16_data = pack_channels<uint16_t>(img, index);
      block.data = u16_data.data();
      block.data_type = PixelType::uint16;
    }
  }
  if (format == Format::png) {
    if (options.png_compression < 0 || options.png_compression > kMaxPngCompression) {
      return "PNG compression level " + std::to_string(options.png_compression) +
             " is not between 0 and " + std::to_string(kMaxPngCompression);
    }
    block.png_level = options.png_compression;
    if (options.png_compression < kDefaultPngCompression) block.png_filter = kPngUpFilter;
  }
  block.attributes.emplace_back("Software", std::string("glint ") + kVersion);
  for (const auto& [key, value] : options.metadata) {
    if (key.empty()) return "metadata with an empty name";
    block.attributes.emplace_back(key, value);
  }
  block.attributes = attributes_for(format, std::move(block.attributes));

  std::vector<unsigned char> bytes;
  if (format == Format::png) {
    if (std::string reason = encode_png(block, bytes); !reason.empty()) return reason;
  } else {
    std::string why;
    const OiioModule* oiio = oiio_module(why);
    if (oiio == nullptr) return why;
    if (std::string reason = oiio->encode(path, block, bytes); !reason.empty()) return reason;
  }
  return write_bytes(path, bytes.data(), bytes.size());
}

}  // namespace

bool write_image(const std::string& path, const FloatImage& img, const WriteOptions& options,
                 Diagnostics& diags, FileLoc loc) {
  const std::string reason = write_file(path, img, options);
  if (reason.empty()) return true;
  diags.error(loc, "cannot write " + quoted(path) + ": " + reason);
  return false;
}

void write_image(const std::string& path, const FloatImage& img, const WriteOptions& options) {
  Diagnostics diags;
  if (!write_image(path, img, options, diags)) throw Error(diags.items().front().message);
}

bool write_file_atomic(const std::string& path, const std::string& bytes, Diagnostics& diags,
                       FileLoc loc) {
  const std::string reason = write_bytes(path, bytes.data(), bytes.size());
  if (reason.empty()) return true;
  diags.error(loc, "cannot write " + quoted(path) + ": " + reason);
  return false;
}

void remove_temp_files_in_flight() noexcept {
  for (TempSlot& slot : g_temp_slots) {
    int expected = kSlotRegistered;
    if (slot.state.compare_exchange_strong(expected, kSlotClaimed)) ::unlink(slot.path);
  }
}

std::string temp_path_for(const std::string& path, long pid, int n) {
  const fs::path p(path);
  std::string name = ".";  // appended, not `"." + s`: GCC 12 warns falsely on that
  name += p.stem().string();
  name += ".tmp-" + std::to_string(pid) + "-" + std::to_string(n) + p.extension().string();
  return (p.parent_path() / name).string();
}

int remove_stale_temp_files(const std::string& dir) {
  // temp_path_for's names: "." STEM ".tmp-" PID "-" N EXT, EXT a dot and no other dot.
  static const std::regex kTempName(R"(\.(.+)\.tmp-([0-9]{1,9})-([0-9]{1,9})(\.[^.]*)?)");
  int removed = 0;
  std::error_code ec;
  fs::directory_iterator it(dir.empty() ? fs::path(".") : fs::path(dir), ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::smatch m;
    // The cheap test first: a batch calls this once per job on folders of finished images.
    if (name.find(".tmp-") == std::string::npos || !std::regex_match(name, m, kTempName)) continue;
    const long pid = std::stol(m[2].str());
    if (pid == long(::getpid()) || pid <= 0) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno == EPERM) continue;  // alive (or another user's)
    std::error_code rm;
    if (fs::is_regular_file(it->symlink_status(rm)) && fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace glint::io
