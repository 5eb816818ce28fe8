// Owns the text of every source file read for a scene (scene files, includes, command-line
// overrides) and maps FileLocs to lines. Does not parse.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glint/core/file_loc.h"

namespace glint {

class SourceManager {
 public:
  // Registers text under a display name (a path as the user wrote it, or "<--set>").
  // `included_from` is the location of the `include` directive, or kNoLoc.
  uint32_t add(std::string name, std::string text, FileLoc included_from = kNoLoc);

  // Reads a regular file of at most `max_bytes`; returns nullopt with `error` set (strerror
  // text, "not a regular file", the size, or the budget) when it cannot be read. The file is
  // opened without blocking and checked on the opened descriptor (fstat), so a FIFO, a device
  // such as /dev/zero or a file swapped for one after a name check cannot hang or feed it.
  // Loads beyond the budget (set_budget) are refused before the file is opened or read.
  std::optional<uint32_t> load(const std::string& path, FileLoc included_from, size_t max_bytes,
                               std::string& error);

  // The work budget of load(): at most `max_files` files and `max_total_bytes` bytes over all
  // loads together (files registered with add() count too). `files_flag` and `bytes_flag`
  // name the command-line flags that raise each limit, for the error text.
  void set_budget(size_t max_files, size_t max_total_bytes, std::string files_flag,
                  std::string bytes_flag);
  // True when the last failed load() failed on the budget (its error names the flag).
  bool over_budget() const { return m_over_budget; }
  size_t total_bytes() const { return m_total_bytes; }

  const std::string& name(uint32_t file) const { return m_files[file].name; }
  std::string_view text(uint32_t file) const { return m_files[file].text; }
  FileLoc included_from(uint32_t file) const { return m_files[file].included_from; }
  size_t file_count() const { return m_files.size(); }

  // The text of 1-based line `line` without its newline.
  std::string_view line_text(uint32_t file, uint32_t line) const;

 private:
  struct File {
    std::string name;
    std::string text;
    FileLoc included_from;
    std::vector<uint32_t> line_starts;
  };
  std::vector<File> m_files;
  size_t m_total_bytes = 0;
  size_t m_max_files = SIZE_MAX;
  size_t m_max_total_bytes = SIZE_MAX;
  std::string m_files_flag, m_bytes_flag;
  bool m_over_budget = false;
};

}  // namespace glint
