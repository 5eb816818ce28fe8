#include "glint/core/diagnostic.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "glint/core/source_manager.h"
#include "glint/core/utf8.h"

namespace glint {

namespace {

// Tabs in echoed source lines expand to this many columns, so that the caret line (which is
// made of spaces) lines up whatever the terminal's tab setting.
constexpr uint32_t kTabWidth = 8;
// Echoed lines longer than this many columns are cut to a window around the caret (a
// minified or hostile file can have a 100000-character line).
constexpr uint32_t kMaxEchoColumns = 100;
// How much of the line before the caret the window keeps.
constexpr uint32_t kEchoContext = 40;
static_assert(kEchoContext < kMaxEchoColumns);

// Stored messages and hints longer than this many bytes are cut (at a character boundary)
// and end in "…": a 1 MB identifier must not print a 1 MB line.
constexpr size_t kMaxMessageBytes = 512;

// Code points a terminal would act on rather than show: C0 and C1 controls, DEL, the line
// and paragraph separators and the bidirectional overrides and isolates (text that reads
// differently from what it is).
bool is_unsafe(char32_t cp) {
  return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f) || cp == 0x2028 || cp == 0x2029 ||
         (cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069);
}

// The printable form of the character at s[i], and its length in bytes: itself when it is
// valid UTF-8 and safe, `\xHH` for a control byte or a byte that is not valid UTF-8, and
// `\u{HHHH}` for the other unsafe code points.
std::string shown_char(std::string_view s, size_t i, size_t& length) {
  char32_t cp = 0;
  length = decode_utf8(s, i, cp);
  if (length == 0) {
    length = 1;
    return fmt::format("\\x{:02X}", static_cast<unsigned char>(s[i]));
  }
  if (!is_unsafe(cp)) return std::string(s.substr(i, length));
  if (cp < 0x80) return fmt::format("\\x{:02X}", uint32_t(cp));
  return fmt::format("\\u{{{:X}}}", uint32_t(cp));
}

// `s` with every unsafe or invalid character escaped (shown_char).
std::string printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    size_t n = 0;
    out += shown_char(s, i, n);
    i += n;
  }
  return out;
}

// `s` cut to at most kMaxMessageBytes (plus the ellipsis) without splitting a character.
std::string bounded(std::string s) {
  if (s.size() <= kMaxMessageBytes) return s;
  size_t end = kMaxMessageBytes;
  while (end > 0 && (static_cast<unsigned char>(s[end]) & 0xc0) == 0x80) --end;
  s.resize(end);
  s += "\u2026";
  return s;
}

// A source line made printable: tabs expanded, control characters and invalid UTF-8 bytes
// escaped (shown_char). `columns[i]` is the display column (0-based) of byte i;
// columns[size] = end.
struct DisplayLine {
  std::string text;
  std::vector<uint32_t> columns;
  std::vector<size_t> offsets;  // offsets[c] = byte offset in `text` of display column c
};

DisplayLine make_display_line(std::string_view line) {
  DisplayLine d;
  d.columns.resize(line.size() + 1);
  uint32_t col = 0;
  size_t i = 0;
  while (i < line.size()) {
    auto b = static_cast<unsigned char>(line[i]);
    if (b == '\t') {
      uint32_t next = (col / kTabWidth + 1) * kTabWidth;
      d.columns[i] = col;
      for (uint32_t c = col; c < next; ++c) d.offsets.push_back(d.text.size() + (c - col));
      d.text.append(next - col, ' ');
      col = next;
      ++i;
      continue;
    }
    size_t n = 0;
    const std::string shown = shown_char(line, i, n);
    for (size_t k = 0; k < n; ++k) d.columns[i + k] = col;
    if (shown.size() == n && (n > 1 || b >= 0x20)) {
      d.offsets.push_back(d.text.size());
      d.text += shown;
      ++col;  // one column per code point (no East Asian wide characters in scene keywords)
    } else {
      // An escape: one column per ASCII character of it.
      for (char c : shown) {
        d.offsets.push_back(d.text.size());
        d.text += c;
        ++col;
      }
    }
    i += n;
  }
  d.columns[line.size()] = col;
  d.offsets.push_back(d.text.size());
  return d;
}

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::error:
      return "error";
    case Severity::warning:
      return "warning";
    case Severity::note:
      return "note";
  }
  return "error";
}

std::string location_prefix(FileLoc loc, const SourceManager& sources) {
  if (loc.file == FileLoc::kNoFile || loc.file >= sources.file_count()) return {};
  const std::string name = printable(sources.name(loc.file));
  if (loc.line == 0) return name + ": ";
  return fmt::format("{}:{}:{}: ", name, loc.line, loc.column);
}

}  // namespace

void Diagnostics::error(FileLoc loc, std::string message, std::string hint) {
  ++m_error_count;
  m_dropping = m_error_count > kMaxErrors;
  if (m_dropping) return;
  m_items.push_back({Severity::error, loc, bounded(std::move(message)), bounded(std::move(hint))});
}

void Diagnostics::warning(FileLoc loc, std::string message, std::string hint) {
  m_dropping = m_error_count >= kMaxErrors;
  if (m_dropping) return;
  m_items.push_back(
      {Severity::warning, loc, bounded(std::move(message)), bounded(std::move(hint))});
}

void Diagnostics::note(FileLoc loc, std::string message) {
  if (m_dropping) return;  // notes belong to the diagnostic before them
  m_items.push_back({Severity::note, loc, bounded(std::move(message)), {}});
}

void Diagnostics::append(const Diagnostics& other) {
  size_t replayed = 0;
  for (const Diagnostic& d : other.m_items) {
    switch (d.severity) {
      case Severity::error:
        error(d.loc, d.message, d.hint);
        ++replayed;
        break;
      case Severity::warning:
        warning(d.loc, d.message, d.hint);
        break;
      case Severity::note:
        note(d.loc, d.message);
        break;
    }
  }
  // Errors `other` counted but did not keep still count here.
  m_error_count += other.m_error_count - replayed;
}

std::string format_diagnostic(const Diagnostic& d, const SourceManager& sources) {
  std::string out = location_prefix(d.loc, sources);
  out += severity_name(d.severity);
  out += ": ";
  out += printable(d.message);
  out += '\n';
  if (d.loc.valid() && d.loc.file < sources.file_count()) {
    std::string_view line = sources.line_text(d.loc.file, d.loc.line);
    DisplayLine shown = make_display_line(line);
    size_t first = std::min<size_t>(d.loc.column > 0 ? d.loc.column - 1 : 0, line.size());
    size_t last = std::min<size_t>(first + std::max<uint32_t>(d.loc.length, 1), line.size());
    uint32_t start_col = shown.columns[first];
    uint32_t end_col = last > first ? shown.columns[last] : start_col + 1;
    if (end_col <= start_col) end_col = start_col + 1;
    uint32_t total = uint32_t(shown.offsets.size() - 1);
    uint32_t begin = 0, end = total;
    if (total > kMaxEchoColumns) {
      begin = start_col > kEchoContext ? std::min(start_col - kEchoContext, total) : 0;
      end = std::min(total, begin + kMaxEchoColumns);
    }
    std::string echo =
        shown.text.substr(shown.offsets[begin], shown.offsets[end] - shown.offsets[begin]);
    uint32_t shift = 0;
    if (begin > 0) {
      echo = "..." + echo;
      shift = 3;
    }
    if (end < total) echo += "...";
    out += fmt::format("{:>5} | {}\n", d.loc.line, echo);
    end_col = std::max(std::min(end_col, std::max(end, start_col + 1)), start_col + 1);
    out += "      | ";
    out.append(start_col - begin + shift, ' ');
    out += '^';
    out.append(end_col - start_col - 1, '~');
    out += '\n';
  }
  if (!d.hint.empty()) out += "hint: " + printable(d.hint) + "\n";
  // The include chain of the file the diagnostic is in, innermost first. Bounded by the file
  // count so that a corrupt chain cannot loop.
  if (d.loc.file != FileLoc::kNoFile && d.loc.file < sources.file_count()) {
    FileLoc from = sources.included_from(d.loc.file);
    for (size_t guard = 0; from.file != FileLoc::kNoFile && from.file < sources.file_count() &&
                           guard < sources.file_count();
         ++guard) {
      out += location_prefix(from, sources) + "note: included from here\n";
      from = sources.included_from(from.file);
    }
  }
  return out;
}

std::string format_diagnostics(const Diagnostics& d, const SourceManager& sources) {
  std::string out;
  for (const Diagnostic& item : d.items()) out += format_diagnostic(item, sources);
  size_t kept = size_t(std::count_if(d.items().begin(), d.items().end(), [](const Diagnostic& x) {
    return x.severity == Severity::error;
  }));
  if (d.error_count() > kept) {
    out += fmt::format("{} error{} generated.\n", d.error_count(), d.error_count() == 1 ? "" : "s");
  }
  return out;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> dp(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) dp[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) dp[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      dp[i][j] = std::min({dp[i - 1][j] + 1, dp[i][j - 1] + 1, dp[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        dp[i][j] = std::min(dp[i][j], dp[i - 2][j - 2] + 1);
      }
    }
  }
  return dp[a.size()][b.size()];
}

namespace {

// Words longer than this are not compared: the quadratic table must stay small.
constexpr size_t kMaxMatchLength = 64;
// A shorter word found inside a candidate is a coincidence, not a hint ("on" in "none").
constexpr size_t kMinContainedLength = 3;

std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string suggest(std::string_view word, const std::vector<std::string>& candidates) {
  if (word.empty() || word.size() > kMaxMatchLength) return {};
  const std::string key = ascii_lower(word);
  // Allow about one edit per three characters, at least one.
  const size_t limit = std::max<size_t>(1, word.size() / 3);
  const std::string* best = nullptr;
  size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    if (c == word || c.size() > kMaxMatchLength) continue;
    const size_t dist = edit_distance(key, ascii_lower(c));
    if (dist < best_distance) {
      best_distance = dist;
      best = &c;
    }
  }
  if (best) return *best;
  if (key.size() < kMinContainedLength) return {};
  if (std::find(candidates.begin(), candidates.end(), word) != candidates.end()) return {};
  for (const std::string& c : candidates) {
    if (ascii_lower(c).find(key) != std::string::npos) return c;
  }
  return {};
}

}  // namespace glint
