#include "glint/core/source_manager.h"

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
                                            std::string& error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = std::strerror(EISDIR);
    return std::nullopt;
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = errno != 0 ? std::strerror(errno) : "cannot open file";
    return std::nullopt;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    error = errno != 0 ? std::strerror(errno) : "read error";
    return std::nullopt;
  }
  return add(path, std::move(buf).str(), included_from);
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
