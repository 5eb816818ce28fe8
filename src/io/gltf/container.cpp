#include "io/gltf/container.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "glint/io/gltf.h"

namespace glint::io {
namespace gltf {
namespace {

constexpr uint32_t kGlbMagic = 0x46546c67;      // "glTF"
constexpr uint32_t kGlbJsonChunk = 0x4e4f534a;  // "JSON"
constexpr uint32_t kGlbBinChunk = 0x004e4942;   // "BIN\0"
constexpr size_t kGlbHeaderBytes = 12;
constexpr size_t kGlbChunkHeaderBytes = 8;

uint32_t read_u32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

}  // namespace

bool read_file(const std::string& path, std::vector<unsigned char>& bytes, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    why = "cannot tell its size";
    return false;
  }
  if (uint64_t(size) >= kMaxGltfFileBytes) {
    why = fmt::format("{} bytes is more than glint reads (4 GiB)", size);
    return false;
  }
  in.seekg(0, std::ios::beg);
  bytes.resize(size_t(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    why = "read failed";
    return false;
  }
  return true;
}

bool is_glb(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 4 && read_u32(bytes.data()) == kGlbMagic;
}

size_t check_glb(const std::vector<unsigned char>& b, std::string& why) {
  if (b.size() < kGlbHeaderBytes) {
    why = fmt::format("truncated GLB: {} of the 12 header bytes", b.size());
    return 0;
  }
  const uint32_t version = read_u32(&b[4]);
  const uint32_t length = read_u32(&b[8]);
  if (version != 2) {
    why = fmt::format("unsupported GLB version {} (glint reads glTF 2.0)", version);
    return 0;
  }
  if (length > b.size()) {
    why = fmt::format("truncated GLB: the header says {} bytes, the file has {}", length, b.size());
    return 0;
  }
  if (length < kGlbHeaderBytes + kGlbChunkHeaderBytes) {
    why = fmt::format("corrupt GLB: length {} leaves no room for the JSON chunk", length);
    return 0;
  }
  const uint64_t json_length = read_u32(&b[12]);
  if (read_u32(&b[16]) != kGlbJsonChunk) {
    why = "corrupt GLB: the first chunk is not JSON";
    return 0;
  }
  const uint64_t json_end = kGlbHeaderBytes + kGlbChunkHeaderBytes + json_length;
  if (json_length == 0 || json_end > length) {
    why = fmt::format("corrupt GLB: the JSON chunk of {} bytes ends past the file's {} bytes",
                      json_length, length);
    return 0;
  }
  if (json_end < length) {
    if (json_end + kGlbChunkHeaderBytes > length) {
      why = fmt::format("corrupt GLB: {} bytes after the JSON chunk are not a chunk",
                        length - json_end);
      return 0;
    }
    const uint64_t bin_length = read_u32(&b[json_end]);
    if (json_end + kGlbChunkHeaderBytes + bin_length > length) {
      why = fmt::format("corrupt GLB: the BIN chunk of {} bytes ends past the file's {} bytes",
                        bin_length, length);
      return 0;
    }
    if (read_u32(&b[json_end + 4]) != kGlbBinChunk) {
      why = "corrupt GLB: the second chunk is not BIN";
      return 0;
    }
  }
  return length;
}

}  // namespace gltf

bool is_glb_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  return in.read(reinterpret_cast<char*>(magic), 4) && gltf::read_u32(magic) == gltf::kGlbMagic;
}

}  // namespace glint::io
