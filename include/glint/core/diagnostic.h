// Diagnostics: located errors, warnings and notes collected by every stage, and their
// compiler-style rendering. Does not print: callers decide where the text goes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "glint/core/file_loc.h"

namespace glint {

class SourceManager;

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  FileLoc loc = kNoLoc;
  std::string message;
  std::string hint;  // optional, printed as "hint: ..." after the caret line
};

class Diagnostics {
 public:
  // Errors beyond this many in one run are counted but not kept: a file full of garbage
  // must not produce megabytes of text.
  static constexpr size_t kMaxErrors = 50;

  void error(FileLoc loc, std::string message, std::string hint = {});
  void warning(FileLoc loc, std::string message, std::string hint = {});
  void note(FileLoc loc, std::string message);
  void append(const Diagnostics& other);

  bool has_errors() const { return m_error_count > 0; }
  size_t error_count() const { return m_error_count; }
  bool at_cap() const { return m_error_count >= kMaxErrors; }
  const std::vector<Diagnostic>& items() const { return m_items; }

 private:
  std::vector<Diagnostic> m_items;
  size_t m_error_count = 0;
  bool m_dropping = false;  // the last error was over the cap: drop the notes that follow it
};

// Renders one diagnostic like a compiler:
//   scenes/a.glint:12:5: error: unknown material "chrom"
//      12 |   material chrom
//         |            ^~~~~
//   hint: did you mean "chrome"?
//   scenes/main.glint:3:1: note: included from here
std::string format_diagnostic(const Diagnostic& d, const SourceManager& sources);

// All diagnostics, plus a final "N errors generated." line when more than the cap occurred.
std::string format_diagnostics(const Diagnostics& d, const SourceManager& sources);

// Closest candidate by edit distance, for "did you mean" hints; empty when none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace glint
