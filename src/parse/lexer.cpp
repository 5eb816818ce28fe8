#include "glint/parse/lexer.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <string_view>

#include "glint/core/utf8.h"

namespace glint::parse {

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::identifier:
      return "identifier " + t.text;
    case TokenKind::number:
      return "number " + t.text;
    case TokenKind::string:
      return "string \"" + t.text + "\"";
    case TokenKind::param_ref:
      return "$" + t.text;
    case TokenKind::lbrace:
      return "'{'";
    case TokenKind::rbrace:
      return "'}'";
    case TokenKind::lbracket:
      return "'['";
    case TokenKind::rbracket:
      return "']'";
    case TokenKind::equals:
      return "'='";
    case TokenKind::expression:
      return "expression " + t.text;
    case TokenKind::dotdot:
      return "'..'";
    case TokenKind::eof:
      return "end of file";
  }
  return "token";
}

namespace {

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9');
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
// Characters that continue a value into an expression when glued to it: `2*$a`, `$i+1`.
bool is_operator(char c) {
  return c == '*' || c == '/' || c == '^' || c == '+' || c == '-';
}

class Lexer {
 public:
  Lexer(uint32_t file, std::string_view text, Diagnostics& diags, size_t begin,
        std::vector<Comment>* comments)
      : m_file(file), m_text(text), m_diags(diags), m_pos(begin), m_comments(comments) {
    // Line and column of `begin` (overrides start after `NAME=`).
    for (size_t i = 0; i < begin && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++m_line;
        m_line_start = i + 1;
      }
    }
  }

  std::vector<Token> run() {
    std::vector<Token> out;
    if (m_pos == 0 && m_text.substr(0, 3) == "\xEF\xBB\xBF") m_pos = 3;  // UTF-8 BOM
    while (true) {
      skip_space_and_comments();
      if (m_pos >= m_text.size()) break;
      Token t;
      if (after_include(out) && lex_unquoted_path(t)) {
        m_token_line = t.loc.line;
        out.push_back(std::move(t));
        continue;
      }
      if (lex_token(t)) {
        m_token_line = t.loc.line;
        out.push_back(std::move(t));
      }
    }
    Token eof;
    eof.kind = TokenKind::eof;
    eof.loc = loc_at(m_text.size(), 1);
    out.push_back(eof);
    return out;
  }

 private:
  FileLoc loc_at(size_t offset, size_t length) const {
    // Only called for offsets on the current line.
    return FileLoc{m_file, m_line, uint32_t(offset - m_line_start + 1),
                   uint32_t(std::max<size_t>(length, 1))};
  }

  void newline(size_t offset_of_newline) {
    ++m_line;
    m_line_start = offset_of_newline + 1;
  }

  void skip_space_and_comments() {
    while (m_pos < m_text.size()) {
      char c = m_text[m_pos];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++m_pos;
      } else if (c == '\n') {
        newline(m_pos);
        ++m_pos;
      } else if (c == '/' && m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '/') {
        const size_t start = m_pos;
        const FileLoc start_loc = loc_at(m_pos, 2);
        while (m_pos < m_text.size() && m_text[m_pos] != '\n') ++m_pos;
        keep_comment(start, start_loc);
      } else if (c == '/' && m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '*') {
        const size_t start_offset = m_pos;
        FileLoc start = loc_at(m_pos, 2);
        m_pos += 2;
        bool closed = false;
        while (m_pos < m_text.size()) {
          if (m_text[m_pos] == '*' && m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '/') {
            m_pos += 2;
            closed = true;
            break;
          }
          if (m_text[m_pos] == '\n') newline(m_pos);
          ++m_pos;
        }
        if (!closed) {
          m_diags.error(start, "unterminated comment", "add */ to close the comment started here");
        }
        keep_comment(start_offset, start);
      } else {
        break;
      }
    }
  }

  // True when the last token is an `include` that starts its line and the lexer is still on
  // that line: where a path is due.
  bool after_include(const std::vector<Token>& out) const {
    if (out.empty()) return false;
    const Token& inc = out.back();
    if (inc.kind != TokenKind::identifier || inc.text != "include" || inc.loc.line != m_line)
      return false;
    return out.size() == 1 || out[out.size() - 2].loc.line != inc.loc.line;
  }

  // `include common/lights.glint`: a path written without quotes, up to the next space, is
  // one identifier token, so that the parser reports it once (with a hint to quote it)
  // instead of the lexer reporting its '/' and '.'. False (nothing consumed) for a string or
  // a run that lexes as one ordinary token anyway.
  bool lex_unquoted_path(Token& t) {
    const size_t start = m_pos;
    size_t p = start;
    bool path_char = false;
    while (p < m_text.size()) {
      const char c = m_text[p];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '"' || c == '{' || c == '}' ||
          c == '[' || c == ']')
        break;
      path_char = path_char || c == '/' || c == '.' || c == '\\';
      ++p;
    }
    if (!path_char || m_text[start] == '$' || m_text.substr(start, 2) == "//" ||
        m_text.substr(start, 2) == "/*")
      return false;
    t.kind = TokenKind::identifier;
    t.text = std::string(m_text.substr(start, p - start));
    t.loc = loc_at(start, p - start);
    m_pos = p;
    return true;
  }

  // The comment from `start` to m_pos, when comments are collected.
  void keep_comment(size_t start, FileLoc start_loc) {
    if (!m_comments) return;
    std::string_view text = m_text.substr(start, m_pos - start);
    if (text.starts_with("//")) {
      while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
        text.remove_suffix(1);
    }
    start_loc.length = uint32_t(std::max<size_t>(
        std::min(text.size(),
                 text.find('\n') == std::string_view::npos ? text.size() : text.find('\n')),
        1));
    m_comments->push_back(
        Comment{start_loc, start, std::string(text), m_line, m_token_line == start_loc.line});
  }

  // Lexes one token at m_pos; returns false (after reporting) when the bytes there are not one.
  bool lex_token(Token& t) {
    size_t start = m_pos;
    char c = m_text[m_pos];
    auto single = [&](TokenKind k) {
      t.kind = k;
      t.loc = loc_at(start, 1);
      ++m_pos;
      return true;
    };
    switch (c) {
      case '{':
        return single(TokenKind::lbrace);
      case '}':
        return single(TokenKind::rbrace);
      case '[':
        return single(TokenKind::lbracket);
      case ']':
        return single(TokenKind::rbracket);
      case '=':
        return single(TokenKind::equals);
      case '(':
        return lex_expression(t, start);
      case '"':
        return lex_string(t);
      case '$': {
        ++m_pos;
        size_t name_start = m_pos;
        if (m_pos < m_text.size() && is_ident_start(m_text[m_pos])) {
          while (m_pos < m_text.size() && is_ident_char(m_text[m_pos])) ++m_pos;
        }
        if (m_pos == name_start) {
          m_diags.error(loc_at(start, 1), "expected a parameter name after '$'",
                        "write $NAME to use a parameter defined with `param NAME = VALUE`");
          return false;
        }
        if (continues_expression()) return lex_expression(t, start);
        t.kind = TokenKind::param_ref;
        t.text = std::string(m_text.substr(name_start, m_pos - name_start));
        t.loc = loc_at(start, m_pos - start);
        return true;
      }
      default:
        break;
    }
    if (c == '.' && m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '.') {
      t.kind = TokenKind::dotdot;
      t.loc = loc_at(start, 2);
      m_pos += 2;
      return true;
    }
    // `-$a`, `-(1+2)`: a sign before a parameter or a group is an operator.
    if ((c == '-' || c == '+') && m_pos + 1 < m_text.size() &&
        (m_text[m_pos + 1] == '$' || m_text[m_pos + 1] == '(')) {
      return lex_expression(t, start);
    }
    if (is_digit(c) || c == '-' || c == '+' || c == '.') {
      if (!lex_number(t)) return false;
      if (continues_expression()) return lex_expression(t, start);
      return true;
    }
    if (is_ident_start(c)) {
      while (m_pos < m_text.size() && is_ident_char(m_text[m_pos])) ++m_pos;
      // `sqrt(2)`: a function call starts an expression.
      if (m_pos < m_text.size() && m_text[m_pos] == '(') return lex_expression(t, start);
      t.kind = TokenKind::identifier;
      t.text = std::string(m_text.substr(start, m_pos - start));
      t.loc = loc_at(start, m_pos - start);
      return true;
    }
    report_bad_character();
    return false;
  }

  // After a number or $name: an operator or `(` glued to it makes the value an expression.
  bool continues_expression() const {
    if (m_pos >= m_text.size()) return false;
    const char c = m_text[m_pos];
    return is_operator(c) || c == '(';
  }

  // An expression from `start` (SPEC.md 9, "Arithmetic"): bare (`2*$a`, no spaces) or a
  // parenthesised group with anything but newlines, brackets, braces and quotes inside, glued to
  // more of the same. Its text is checked by the builder, which knows the parameters.
  bool lex_expression(Token& t, size_t start) {
    size_t p = start;
    int depth = 0;
    while (p < m_text.size()) {
      const char c = m_text[p];
      if (c == '(') {
        ++depth;
      } else if (c == ')') {
        if (depth == 0) break;
        --depth;
      } else if (c == '.' && p + 1 < m_text.size() && m_text[p + 1] == '.') {
        break;  // `0..$n`
      } else if (!(is_ident_char(c) || c == '.' || c == '$' || is_operator(c) ||
                   (depth > 0 && (c == ' ' || c == '\t' || c == ',')))) {
        break;
      }
      ++p;
    }
    std::string_view text = m_text.substr(start, p - start);
    // `($a*30)deg`: an angle unit after the closing parenthesis applies to the whole.
    ast::Unit unit = ast::Unit::none;
    for (auto [suffix, u] : {std::pair{std::string_view(")deg"), ast::Unit::deg},
                             std::pair{std::string_view(")rad"), ast::Unit::rad}}) {
      if (text.size() > suffix.size() && text.substr(text.size() - suffix.size()) == suffix) {
        unit = u;
        text.remove_suffix(3);
      }
    }
    t = Token{};
    t.kind = TokenKind::expression;
    t.loc = loc_at(start, text.size());
    t.text = std::string(text);
    t.unit = unit;
    m_pos = p;
    return true;
  }

  void report_bad_character() {
    size_t start = m_pos;
    auto b = static_cast<unsigned char>(m_text[m_pos]);
    if (b == 0) {
      m_diags.error(loc_at(start, 1), "NUL byte in source",
                    "scene files are UTF-8 text; is this a binary file?");
      ++m_pos;
      return;
    }
    if (b < 0x20 || b == 0x7f) {
      m_diags.error(loc_at(start, 1), fmt::format("unexpected control character 0x{:02X}", b));
      ++m_pos;
      return;
    }
    char32_t cp = 0;
    size_t n = decode_utf8(m_text, m_pos, cp);
    if (n == 0) {
      m_diags.error(loc_at(start, 1), fmt::format("invalid UTF-8 byte 0x{:02X}", b),
                    "scene files must be UTF-8 text");
      ++m_pos;
      return;
    }
    m_pos += n;
    if (cp == '#' || cp == ';') {
      m_diags.error(loc_at(start, n), fmt::format("unexpected character '{}'", char(cp)),
                    "comments start with // or are enclosed in /* */");
    } else if (cp < 0x80) {
      m_diags.error(loc_at(start, n), fmt::format("unexpected character '{}'", char(cp)));
    } else {
      m_diags.error(loc_at(start, n), fmt::format("unexpected character U+{:04X}", uint32_t(cp)),
                    "non-ASCII text is allowed only in strings and comments");
    }
  }

  bool lex_string(Token& t) {
    size_t start = m_pos;
    ++m_pos;
    std::string value;
    bool ok = true;
    while (true) {
      if (m_pos >= m_text.size() || m_text[m_pos] == '\n' || m_text[m_pos] == '\r') {
        m_diags.error(loc_at(start, 1), "unterminated string",
                      "strings end with \" on the same line (write \\n for a newline)");
        ok = false;
        break;
      }
      char c = m_text[m_pos];
      if (c == '"') {
        ++m_pos;
        break;
      }
      if (c == '\\') {
        if (m_pos + 1 >= m_text.size() || m_text[m_pos + 1] == '\n') {
          ++m_pos;
          continue;  // reported as unterminated on the next turn
        }
        char e = m_text[m_pos + 1];
        const size_t before = value.size();
        switch (e) {
          case '"':
            value += '"';
            break;
          case '\\':
            value += '\\';
            break;
          case 'n':
            value += '\n';
            break;
          case 't':
            value += '\t';
            break;
          default:
            m_diags.error(loc_at(m_pos, 2), fmt::format("unknown escape sequence \"\\{}\"", e),
                          "strings know \\\" \\\\ \\n \\t; write \\\\ for a backslash");
            ok = false;
            break;
        }
        if (value.size() > before) t.escapes.push_back(uint32_t(before));
        m_pos += 2;
        continue;
      }
      auto b = static_cast<unsigned char>(c);
      if (b == 0) {
        m_diags.error(loc_at(m_pos, 1), "NUL byte in string");
        ok = false;
        ++m_pos;
        continue;
      }
      if ((b < 0x20 && b != '\t') || b == 0x7f) {
        m_diags.error(loc_at(m_pos, 1), fmt::format("control character 0x{:02X} in string", b),
                      "write \\n or \\t for a line break or a tab");
        ok = false;
        ++m_pos;
        continue;
      }
      if (b < 0x80) {
        value += c;
        ++m_pos;
        continue;
      }
      char32_t cp = 0;
      size_t n = decode_utf8(m_text, m_pos, cp);
      if (n == 0) {
        m_diags.error(loc_at(m_pos, 1), fmt::format("invalid UTF-8 byte 0x{:02X} in string", b),
                      "scene files must be UTF-8 text");
        ok = false;
        ++m_pos;
        continue;
      }
      value.append(m_text.substr(m_pos, n));
      m_pos += n;
    }
    t.kind = TokenKind::string;
    t.text = std::move(value);
    t.loc = loc_at(start, m_pos - start);
    (void)ok;  // a broken string still yields a token, so that parsing goes on in step
    return true;
  }

  bool lex_number(Token& t) {
    size_t start = m_pos;
    size_t p = m_pos;
    if (m_text[p] == '-' || m_text[p] == '+') ++p;
    size_t int_digits = 0, frac_digits = 0;
    while (p < m_text.size() && is_digit(m_text[p])) ++p, ++int_digits;
    bool has_dot = false, has_exp = false;
    // `0..4` is a range: the number ends before the `..`.
    const bool range = p + 1 < m_text.size() && m_text[p] == '.' && m_text[p + 1] == '.';
    if (!range && p < m_text.size() && m_text[p] == '.') {
      has_dot = true;
      ++p;
      while (p < m_text.size() && is_digit(m_text[p])) ++p, ++frac_digits;
    }
    if (int_digits + frac_digits == 0) {
      m_pos = p > start ? p : start + 1;
      bool text_after = m_pos < m_text.size() && is_ident_start(m_text[m_pos]);
      m_diags.error(loc_at(start, m_pos - start),
                    fmt::format("unexpected '{}'", m_text.substr(start, m_pos - start)),
                    text_after ? "file names and other text go in quotes: \"out.png\""
                               : "numbers look like 42, -1.5 or 2.5e-3");
      return false;
    }
    bool bad = false;
    if (p < m_text.size() && (m_text[p] == 'e' || m_text[p] == 'E')) {
      size_t q = p + 1;
      if (q < m_text.size() && (m_text[q] == '-' || m_text[q] == '+')) ++q;
      if (q < m_text.size() && is_digit(m_text[q])) {
        has_exp = true;
        p = q;
        while (p < m_text.size() && is_digit(m_text[p])) ++p;
      } else {
        bad = true;  // `2e` / `2e+`: an exponent without digits
        p = q;
      }
    }
    size_t number_end = p;
    // A unit suffix follows without a space: 45deg, 0.7rad.
    size_t unit_start = p;
    while (p < m_text.size() && is_ident_char(m_text[p])) ++p;
    // `1.2.3` and `1.5..2` are not numbers.
    while (!range && p < m_text.size() && (m_text[p] == '.' || is_digit(m_text[p]))) {
      bad = true;
      ++p;
    }
    m_pos = p;
    std::string_view whole = m_text.substr(start, p - start);
    t.kind = TokenKind::number;
    t.loc = loc_at(start, p - start);
    t.text = std::string(whole);
    if (bad) {
      m_diags.error(t.loc, fmt::format("malformed number \"{}\"", whole),
                    "numbers look like 42, -1.5 or 2.5e-3");
      return true;  // keep a token so that arity splitting stays in step
    }
    std::string_view unit = m_text.substr(unit_start, p - unit_start);
    if (unit == "deg") {
      t.unit = ast::Unit::deg;
    } else if (unit == "rad") {
      t.unit = ast::Unit::rad;
    } else if (!unit.empty()) {
      m_diags.error(loc_at(unit_start, unit.size()), fmt::format("unknown unit \"{}\"", unit),
                    "the only units are angles: deg and rad (e.g. 45deg); separate a number "
                    "from a word with a space");
    }
    std::string_view digits = m_text.substr(start, number_end - start);
    if (digits.front() == '+') digits.remove_prefix(1);
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(v))) {
      m_diags.error(t.loc, fmt::format("number \"{}\" is out of range", whole),
                    "numbers must fit a double");
      v = 0.0;
    } else if (ec != std::errc() || ptr != digits.data() + digits.size()) {
      m_diags.error(t.loc, fmt::format("malformed number \"{}\"", whole));
      v = 0.0;
    }
    t.number = v;
    t.is_integer = !has_dot && !has_exp && t.unit == ast::Unit::none;
    return true;
  }

  uint32_t m_file;
  std::string_view m_text;
  Diagnostics& m_diags;
  size_t m_pos;
  std::vector<Comment>* m_comments;
  uint32_t m_line = 1;
  size_t m_line_start = 0;
  uint32_t m_token_line = 0;  // the line of the last token (0: none yet)
};

}  // namespace

std::vector<Token> lex(uint32_t file, const SourceManager& sources, Diagnostics& diags,
                       size_t begin, std::vector<Comment>* comments) {
  std::string_view text = sources.text(file);
  if (text.size() > kMaxSourceBytes) {
    diags.error(FileLoc{file, 1, 1, 1},
                fmt::format("file is too large ({} bytes; the limit is {} MiB)", text.size(),
                            kMaxSourceBytes >> 20),
                "split the scene with include, or use a coarser mesh");
    Token eof;
    eof.loc = FileLoc{file, 1, 1, 1};
    return {eof};
  }
  return Lexer(file, text, diags, begin, comments).run();
}

}  // namespace glint::parse
