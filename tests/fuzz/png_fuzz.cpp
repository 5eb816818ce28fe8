// libFuzzer target: glint's own PNG code (src/io/png_file.h). An input that starts with the PNG
// signature is a file for read_png_info (the header reader the up-to-date check and heightfield
// headers go through before OIIO); any other input describes a small image and its attributes
// for encode_png, whose file read_png_info must then report exactly as written. Files are
// written to one temp file per process under /tmp, reused for every input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "io/png_file.h"

namespace {

const std::string& input_path() {
  static const std::string path = "/tmp/glint-fuzz-png-" + std::to_string(getpid()) + ".png";
  return path;
}

bool write_file(const unsigned char* data, size_t size) {
  std::FILE* f = std::fopen(input_path().c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

// The reader on arbitrary bytes: it may decline, never crash; what it accepts is sane.
void read_arbitrary(const uint8_t* data, size_t size) {
  if (!write_file(data, size)) return;
  const std::optional<glint::io::ImageFileInfo> info = glint::io::read_png_info(input_path());
  if (!info) return;
  if (info->width <= 0 || info->height <= 0 || info->metadata.empty() ||
      info->metadata.front().first != "oiio:ColorSpace" ||
      (info->channel_names.size() != 3 && info->channel_names.size() != 4)) {
    std::abort();
  }
}

// The encoder on an image the input describes: byte 0 the size and layout, byte 1 the level,
// then attribute text (key NUL value NUL ...), then pixel bytes (repeated as needed).
void round_trip(const uint8_t* data, size_t size) {
  if (size < 2) return;
  glint::io::PixelBlock block;
  block.width = 1 + (data[0] & 7);
  block.height = 1 + ((data[0] >> 3) & 3);
  const bool alpha = (data[0] & 0x20) != 0, wide = (data[0] & 0x40) != 0;
  block.channel_names = {"R", "G", "B"};
  if (alpha) block.channel_names.push_back("A");
  block.file_type = block.data_type =
      wide ? glint::io::PixelType::uint16 : glint::io::PixelType::uint8;
  block.png_level = data[1] % 11 - 1;  // -1 (libpng's default) to 9
  block.png_filter = data[1] & 0x80 ? 0x20 : -1;
  size_t p = 2;
  while (p < size && block.attributes.size() < 8) {
    const char* key = reinterpret_cast<const char*>(data + p);
    const size_t key_len = strnlen(key, size - p);
    if (p + key_len >= size) break;
    const char* value = key + key_len + 1;
    const size_t value_len = strnlen(value, size - p - key_len - 1);
    if (key_len == 0 || p + key_len + 1 + value_len >= size) break;
    block.attributes.emplace_back(std::string(key, key_len), std::string(value, value_len));
    p += key_len + value_len + 2;
  }
  const size_t bytes =
      size_t(block.width) * size_t(block.height) * block.channel_names.size() * (wide ? 2 : 1);
  std::vector<unsigned char> pixels(bytes);
  for (size_t i = 0; i < bytes; ++i) pixels[i] = p < size ? data[p + i % (size - p)] : uint8_t(i);
  block.data = pixels.data();
  std::vector<unsigned char> png;
  if (!glint::io::encode_png(block, png).empty()) return;  // libpng refused a keyword, say
  if (!write_file(png.data(), png.size())) return;
  const std::optional<glint::io::ImageFileInfo> info = glint::io::read_png_info(input_path());
  if (!info) return;  // an attribute OIIO interprets (Title, a colour name): left to OIIO
  if (info->width != block.width || info->height != block.height ||
      info->channel_names != block.channel_names || info->type != block.file_type) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(data, kSignature, 8) == 0) {
    read_arbitrary(data, size);
  } else {
    round_trip(data, size);
  }
  return 0;
}
