// Owns the text of every source file read for a scene (scene files, includes, command-line
// overrides) and maps FileLocs to lines. Does not parse.
#pragma once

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
  // text, "not a regular file", or the size) when it cannot be read. Devices, FIFOs and
  // directories are refused before they are opened, so /dev/zero or a pipe cannot hang it.
  std::optional<uint32_t> load(const std::string& path, FileLoc included_from, size_t max_bytes,
                               std::string& error);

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
};

}  // namespace glint
