#include "glint/parse/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <limits>
#include <span>
#include <string_view>
#include <tuple>
#include <vector>

#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"

namespace glint::parse {

namespace {

// Characters of one number: fixed notation of the largest double is 309 digits and a sign.
constexpr size_t kMaxNumberChars = 400;

// Where something starts in the file being formatted, in reading order.
struct Pos {
  uint32_t line = 0;
  uint32_t column = 0;
  bool operator<(const Pos& o) const { return std::tie(line, column) < std::tie(o.line, o.column); }
};

Pos pos(FileLoc loc) {
  return {loc.line, loc.column};
}
constexpr Pos kEnd{std::numeric_limits<uint32_t>::max(), 0};

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string_view unit_suffix(ast::Unit unit) {
  switch (unit) {
    case ast::Unit::deg:
      return "deg";
    case ast::Unit::rad:
      return "rad";
    case ast::Unit::none:
      break;
  }
  return "";
}

// True when `text` is a plain integer (`-12`): a repeat range may follow it without spaces
// (`0..4`), while `1.5..2` would not lex.
bool plain_integer(std::string_view text) {
  return !text.empty() && text.find_first_not_of("-0123456789") == std::string_view::npos;
}

// An expression with a `(` left open (an error the builder reports) runs to the end of its
// line: whatever follows it must go on the next line, as it did in the source.
bool open_expression(const ast::Value& v) {
  return v.kind == ast::ValueKind::expression && std::count(v.text.begin(), v.text.end(), '(') >
                                                     std::count(v.text.begin(), v.text.end(), ')');
}

// Lines of `text` (1-based) that hold only blanks.
std::vector<bool> blank_lines(std::string_view text) {
  std::vector<bool> blank{false};  // line 0 does not exist
  bool only_blanks = true;
  for (char c : text) {
    if (c == '\n') {
      blank.push_back(only_blanks);
      only_blanks = true;
    } else if (c != ' ' && c != '\t' && c != '\r') {
      only_blanks = false;
    }
  }
  blank.push_back(only_blanks);
  return blank;
}

// Prints entries one per line, placing each comment before the first entry or `}` it
// precedes (own line) or at the end of the line of the code before it (same line).
class Writer {
 public:
  Writer(std::span<const Comment> comments, std::vector<bool> blank)
      : m_comments(comments), m_blank(std::move(blank)) {}

  void version(int version, FileLoc first, FileLoc last) {
    item(0, "glint " + std::to_string(version), first, last);
  }

  void entry(const ast::Entry& e, int indent) {
    std::string text = header(e, indent);
    if (!e.block) {
      item(indent, text, e.loc, e.last_loc);
      return;
    }
    const ast::Block& b = *e.block;
    // Comments before the entry are not inside it: they are written before it.
    bool comments_inside = false;
    for (size_t i = m_next; i < m_comments.size() && pos(m_comments[i].loc) < pos(b.close_loc);
         ++i) {
      comments_inside = comments_inside || !(pos(m_comments[i].loc) < pos(b.open_loc));
    }
    if (b.entries.empty() && (!comments_inside || !b.close_loc.valid())) {
      item(indent, text + " {}", e.loc, b.close_loc.valid() ? b.close_loc : e.last_loc);
      return;
    }
    item(indent, text + " {", e.loc, b.open_loc.valid() ? b.open_loc : e.last_loc);
    m_block_start = true;
    for (const ast::Entry& child : b.entries) entry(child, indent + 1);
    flush_before(indent + 1, b.close_loc.valid() ? pos(b.close_loc) : Pos{});
    line(indent, "}", b.close_loc.line);
  }

  // The comments after the last entry.
  std::string finish() {
    flush_before(0, kEnd);
    return std::move(m_out);
  }

 private:
  static std::string header(const ast::Entry& e, int indent) {
    std::string text = e.key;
    // `param NAME = VALUE` at the top level; a sweep block's `param NAME "VALUES"` is an
    // ordinary entry.
    if (e.key == "param" && e.values.size() == 2 && indent == 0) {
      text += ' ';
      text += e.values[0].text;
      text += " = ";
      text += write_value(e.values[1]);
      return text;
    }
    if (e.key == "repeat" && e.values.size() == 3) {
      const std::string from = write_value(e.values[1]);
      text += ' ';
      text += e.values[0].text;
      text += ' ';
      text += from;
      text += plain_integer(from) ? ".." : " .. ";
      text += write_value(e.values[2]);
      return text;
    }
    for (size_t i = 0; i < e.values.size(); ++i) {
      if (i > 0 && open_expression(e.values[i - 1])) {
        text += '\n';
        text.append(size_t(2 * (indent + 1)), ' ');
      } else {
        text += ' ';
      }
      text += write_value(e.values[i]);
    }
    return text;
  }

  // A line spelled in the source from `first` to `last`: the comments before it first (those
  // inside its span, e.g. in a vector written over several lines, go before it as well).
  void item(int indent, const std::string& text, FileLoc first, FileLoc last) {
    if (first.valid()) {
      flush_before(indent, pos(first));
      blank_line_before(first.line);
    }
    if (last.valid()) {
      while (m_next < m_comments.size() && pos(m_comments[m_next].loc) < pos(last)) {
        const Comment& c = m_comments[m_next++];
        line(indent, c.text, 0);
      }
    }
    line(indent, text, last.valid() ? last.line : 0);
    m_block_start = false;
  }

  void flush_before(int indent, Pos p) {
    while (m_next < m_comments.size() && pos(m_comments[m_next].loc) < p) {
      const Comment& c = m_comments[m_next++];
      if (c.after_code && c.loc.line == m_last_line && !m_out.empty()) {
        m_out.pop_back();  // the '\n' of the line the comment ends
        m_out += " " + c.text + "\n";
        m_last_line = c.end_line;
      } else {
        blank_line_before(c.loc.line);
        line(indent, c.text, c.end_line);
        m_block_start = false;
      }
    }
  }

  // One empty line where the source has blank lines between the last thing written and
  // `line`, except at the start of a block.
  void blank_line_before(uint32_t line) {
    if (m_block_start || m_last_line == 0 || line <= m_last_line || line >= m_blank.size()) return;
    for (uint32_t l = m_last_line + 1; l < line; ++l) {
      if (m_blank[l]) {
        m_out += '\n';
        return;
      }
    }
  }

  void line(int indent, std::string_view text, uint32_t source_line) {
    m_out.append(size_t(2 * indent), ' ');
    m_out += text;
    m_out += '\n';
    if (source_line != 0) m_last_line = source_line;
  }

  std::span<const Comment> m_comments;
  std::vector<bool> m_blank;
  size_t m_next = 0;         // the first comment not yet written
  uint32_t m_last_line = 0;  // the source line of what was written last (0: none)
  bool m_block_start = true;
  std::string m_out;
};

}  // namespace

std::string number_text(double x, bool integer, ast::Unit unit) {
  std::array<char, kMaxNumberChars> buf{};
  const auto r =
      integer ? std::to_chars(buf.data(), buf.data() + buf.size(), x, std::chars_format::fixed)
              : std::to_chars(buf.data(), buf.data() + buf.size(), x);
  std::string text(buf.data(), r.ptr);
  if (!integer && unit == ast::Unit::none && text.find_first_of(".e") == std::string::npos) {
    text += ".0";
  }
  return text + std::string(unit_suffix(unit));
}

std::string write_value(const ast::Value& v) {
  switch (v.kind) {
    case ast::ValueKind::number:
      return number_text(v.number, v.is_integer, v.unit);
    case ast::ValueKind::string:
      return quoted(v.text);
    case ast::ValueKind::identifier:
      return v.text;
    case ast::ValueKind::param_ref:
      return "$" + v.text;
    case ast::ValueKind::expression:
      return v.text + std::string(unit_suffix(v.unit));
    case ast::ValueKind::vector: {
      std::string text = "[";
      for (size_t i = 0; i < v.elements.size(); ++i) {
        if (i > 0) text += open_expression(v.elements[i - 1]) ? '\n' : ' ';
        text += write_value(v.elements[i]);
      }
      if (!v.elements.empty() && open_expression(v.elements.back())) text += '\n';
      return text + "]";
    }
  }
  return {};
}

std::string write_document(const ast::Document& doc) {
  Writer w({}, {});
  w.version(doc.version, kNoLoc, kNoLoc);
  for (const ast::Entry& e : doc.root.entries) w.entry(e, 0);
  return w.finish();
}

std::optional<std::string> format_source(uint32_t file, SourceManager& sources,
                                         Diagnostics& diags) {
  const size_t errors_before = diags.error_count();
  ParseOptions options;
  options.expand_includes = false;
  const ast::Document doc = parse_document(file, sources, diags, options);
  if (diags.error_count() != errors_before) return std::nullopt;
  // Lexed a second time for its comments: the parser's tokens are the same, without them.
  std::vector<Comment> comments;
  Diagnostics none;
  const std::vector<Token> tokens = lex(file, sources, none, 0, &comments);
  Writer w(comments, blank_lines(sources.text(file)));
  // No errors: the file starts with `glint N`.
  w.version(doc.version, tokens[0].loc, tokens[1].loc);
  for (const ast::Entry& e : doc.root.entries) w.entry(e, 0);
  return w.finish();
}

}  // namespace glint::parse
