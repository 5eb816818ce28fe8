#include "glint/core/source_manager.h"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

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
  m_total_bytes += f.text.size();
  m_files.push_back(std::move(f));
  return uint32_t(m_files.size() - 1);
}

namespace {

// Closes a file descriptor when it goes out of scope.
struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void SourceManager::set_budget(size_t max_files, size_t max_total_bytes, std::string files_flag,
                               std::string bytes_flag) {
  m_max_files = max_files;
  m_max_total_bytes = max_total_bytes;
  m_files_flag = std::move(files_flag);
  m_bytes_flag = std::move(bytes_flag);
}

std::optional<uint32_t> SourceManager::load(const std::string& path, FileLoc included_from,
                                            size_t max_bytes, std::string& error) {
  m_over_budget = false;
  if (m_files.size() >= m_max_files) {
    m_over_budget = true;
    error = fmt::format("the scene would read more than {} files, the limit ({} raises it)",
                        m_max_files, m_files_flag);
    return std::nullopt;
  }
  // O_NONBLOCK: opening a FIFO for reading must not wait for a writer. Everything else is
  // decided on the opened descriptor, so the file checked is the file read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  FdCloser closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    error = std::strerror(EISDIR);
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    error = "not a regular file";
    return std::nullopt;
  }
  const auto size = uint64_t(st.st_size);
  if (size > max_bytes) {
    error = fmt::format("file is too large ({} bytes; the limit is {} MiB)", size, max_bytes >> 20);
    return std::nullopt;
  }
  if (size > m_max_total_bytes - std::min(m_total_bytes, m_max_total_bytes)) {
    m_over_budget = true;
    error = fmt::format(
        "with this file the scene's sources would total {} bytes, over the limit of {} ({} "
        "raises it)",
        m_total_bytes + size, m_max_total_bytes, m_bytes_flag);
    return std::nullopt;
  }
  // Read at most one byte past the limit: a file that grows while it is read is still caught.
  std::string text(size_t(std::min<uint64_t>(size, max_bytes) + 1), '\0');
  size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = std::strerror(errno);
      return std::nullopt;
    }
    if (n == 0) break;
    got += size_t(n);
  }
  text.resize(got);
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
