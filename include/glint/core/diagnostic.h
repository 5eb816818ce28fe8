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

// The one "did you mean" heuristic: the candidate closest to `word`, or empty when none is
// close. Compared without regard to case; close means within about one edit per three
// characters (at least one). When nothing is that close, a candidate that contains a word of
// three or more characters ("aces" in "ACES 1.0 - SDR Video") is the answer, unless `word`
// itself is a candidate. A candidate spelled exactly as `word` is never suggested.
std::string suggest(std::string_view word, const std::vector<std::string>& candidates);

// The former name of suggest(), kept for callers outside core until they move.
inline std::string closest_match(const std::string& word,
                                 const std::vector<std::string>& candidates) {
  return suggest(word, candidates);
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace glint
