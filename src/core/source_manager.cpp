#include "glint/core/source_manager.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint {

uint32_t SourceManager::add(std::string name, std::string text, FileLoc included_from) {
  File f;
  f.name = std::move(name);
  f.text = std::move(text);
  f.included_from = included_from;
  f.line_starts.push_back(0);
  for (size_t i = 0; i < f.text.size(); ++i) {
    if (f.text[i] == '\n') f.line_starts.push_back(uint32_t(i + 1));
  }
  m_files.push_back(std::move(f));
  return uint32_t(m_files.size() - 1);
}

std::optional<uint32_t> SourceManager::load(const std::string& path, FileLoc included_from,
                                            size_t max_bytes, std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) {
    error = ec.value() == ENOENT ? std::strerror(ENOENT) : ec.message();
    return std::nullopt;
  }
  if (fs::is_directory(st)) {
    error = std::strerror(EISDIR);
    return std::nullopt;
  }
  if (!fs::is_regular_file(st)) {
    error = "not a regular file";
    return std::nullopt;
  }
  const uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    error = fmt::format("file is too large ({} bytes; the limit is {} MiB)", size, max_bytes >> 20);
    return std::nullopt;
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = errno != 0 ? std::strerror(errno) : "cannot open file";
    return std::nullopt;
  }
  // Read at most one byte past the limit: a file that grows while it is read is still caught.
  std::string text(std::min<uintmax_t>(ec ? max_bytes + 1 : size, max_bytes + 1), '\0');
  in.read(text.data(), std::streamsize(text.size()));
  if (in.bad()) {
    error = errno != 0 ? std::strerror(errno) : "read error";
    return std::nullopt;
  }
  text.resize(size_t(in.gcount()));
  if (text.size() > max_bytes) {
    error = fmt::format("file is too large (more than {} MiB)", max_bytes >> 20);
    return std::nullopt;
  }
  return add(path, std::move(text), included_from);
}

std::string_view SourceManager::line_text(uint32_t file, uint32_t line) const {
  if (file >= m_files.size()) return {};
  const File& f = m_files[file];
  if (line == 0 || line > f.line_starts.size()) return {};
  size_t begin = f.line_starts[line - 1];
  size_t end = line < f.line_starts.size() ? f.line_starts[line] - 1 : f.text.size();
  std::string_view s(f.text);
  s = s.substr(begin, end - begin);
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

}  // namespace glint
