#include "glint/parse/parser.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <string_view>

#include "glint/core/version.h"
#include "glint/parse/lexer.h"
#include "glint/parse/schema.h"

namespace glint::parse {

namespace {

namespace fs = std::filesystem;

using SeenKeys = std::map<std::string, FileLoc, std::less<>>;

// "a camera block", "an output block".
std::string a_block(std::string_view name) {
  bool vowel = !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return fmt::format("{} {} block", vowel ? "an" : "a", name);
}

// Keeps hints short: the list of keys is shown only when no close match exists.
std::string key_hint(const std::string& word, const BlockSchema& schema) {
  // GL's names first: "did you mean" would offer `shininess` for GL_SHININESS but nothing
  // for spot_cutoff.
  if (const GlKeyName* gl = gl_key_name(word)) {
    std::string hint = fmt::format("glint's key for OpenGL's {} is \"{}\"", gl->gl, gl->key);
    if (!schema.find(gl->key)) hint += fmt::format(", in {}", gl->home);
    if (!gl->note.empty()) hint += fmt::format(": {}", gl->note);
    return hint;
  }
  std::string best = suggest(word, schema.key_names());
  if (!best.empty()) return fmt::format("did you mean \"{}\"?", best);
  std::string all;
  for (const std::string& k : schema.key_names()) {
    // The top level's special forms are not listed; a sweep block's `param` is an entry.
    if ((k == "param" && schema.name == "top level") || k == "include" || k == "repeat") continue;
    if (!all.empty()) all += ", ";
    all += k;
  }
  return fmt::format("{} takes: {}",
                     schema.name == "top level" ? "the top level" : a_block(schema.name), all);
}

std::string where(const BlockSchema& schema) {
  return schema.name == "top level" ? std::string("at top level")
                                    : fmt::format("in {} block", schema.name);
}

// A location spanning from `a` to the end of `b` when both are on one line, else `a`.
FileLoc span(FileLoc a, FileLoc b) {
  if (a.file == b.file && a.line == b.line && b.column >= a.column) {
    a.length = b.column + b.length - a.column;
  }
  return a;
}

// True when the first token of `text` (after a byte-order mark, whitespace and comments) is
// the word `glint`: the test an included file passes before any of it is lexed or echoed.
bool starts_with_version_line(std::string_view text) {
  size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
    } else if (text.substr(i, 2) == "//") {
      i = text.find('\n', i);
    } else if (text.substr(i, 2) == "/*") {
      i = text.find("*/", i + 2);
      if (i != std::string_view::npos) i += 2;
    } else {
      break;
    }
  }
  if (i >= text.size() || text.substr(i, 5) != "glint") return false;
  const char after = i + 5 < text.size() ? text[i + 5] : ' ';
  return after == ' ' || after == '\t' || after == '\r' || after == '\n';
}

class FileParser {
 public:
  FileParser(uint32_t file, SourceManager& sources, Diagnostics& diags, int include_depth,
             size_t begin = 0, const ParseOptions* options = nullptr)
      : m_options(options),
        m_file(file),
        m_sources(sources),
        m_diags(diags),
        m_include_depth(include_depth),
        m_tokens(lex(file, sources, diags, begin)) {}

  // Parses a whole file into `root` (shared with the including file, so that included
  // entries land in place and duplicate top-level keys are caught across files).
  void parse_file(ast::Block& root, SeenKeys& root_seen, int* version) {
    parse_version(version);
    parse_entries(root_schema(), root, root_seen, 0, true);
  }

  std::optional<ast::Value> parse_single_value() {
    if (!is_value_start(peek(), nullptr)) {
      m_diags.error(peek().loc, fmt::format("expected a value, found {}", describe(peek())));
      return std::nullopt;
    }
    ast::Value v = parse_value(0);
    if (peek().kind != TokenKind::eof) {
      m_diags.error(peek().loc, fmt::format("unexpected {} after the value", describe(peek())),
                    "an override is one value: a number, \"string\", name or [vector]");
      return std::nullopt;
    }
    return v;
  }

 private:
  const Token& peek() const { return m_tokens[m_pos]; }
  const Token& next() {
    const Token& t = m_tokens[m_pos];
    if (t.kind != TokenKind::eof) ++m_pos;
    return t;
  }

  static bool is_value_start(const Token& t, const BlockSchema* schema) {
    switch (t.kind) {
      case TokenKind::number:
      case TokenKind::string:
      case TokenKind::param_ref:
      case TokenKind::expression:
      case TokenKind::lbracket:
        return true;
      case TokenKind::identifier:
        return schema == nullptr || schema->find(t.text) == nullptr;
      default:
        return false;
    }
  }

  void parse_version(int* version) {
    const Token& t = peek();
    if (t.kind == TokenKind::identifier && t.text == "glint") {
      next();
      const Token& v = peek();
      if (v.kind != TokenKind::number) {
        m_diags.error(v.loc,
                      fmt::format("expected a version number after glint, found {}", describe(v)),
                      "the first line of a scene file is \"glint 1\"");
        return;
      }
      next();
      if (!v.is_integer) {
        m_diags.error(v.loc, fmt::format("version \"{}\" is not an integer", v.text),
                      "the first line of a scene file is \"glint 1\"");
        return;
      }
      if (v.number != kFormatVersion) {
        m_diags.error(v.loc, fmt::format("unsupported format version {}", v.text),
                      fmt::format("this glint reads format version {} (\"glint {}\")",
                                  kFormatVersion, kFormatVersion));
        return;
      }
      if (version) *version = kFormatVersion;
      return;
    }
    FileLoc loc = t.kind == TokenKind::eof ? FileLoc{m_file, 1, 1, 1} : t.loc;
    m_diags.error(loc, "missing version line",
                  fmt::format("a scene file starts with the line \"glint {}\"", kFormatVersion));
  }

  // Parses entries until `}` (left for the caller) or end of file. Returns false when it
  // stopped early because the block looks unclosed (a top-level key at a line start).
  bool parse_entries(const BlockSchema& schema, ast::Block& block, SeenKeys& seen, int depth,
                     bool top) {
    while (true) {
      const Token& t = peek();
      if (t.kind == TokenKind::eof) return true;
      if (t.kind == TokenKind::rbrace) {
        if (!top) return true;
        m_diags.error(t.loc, "unmatched '}'");
        next();
        continue;
      }
      if (t.kind != TokenKind::identifier) {
        m_diags.error(t.loc, fmt::format("expected a key {}, found {}", where(schema), describe(t)),
                      t.kind == TokenKind::lbracket || t.kind == TokenKind::number
                          ? "a value must follow its key"
                          : "");
        skip_one();
        continue;
      }
      const KeySpec* spec = schema.find(t.text);
      if (!spec) {
        if (!top && root_schema().find(t.text) && first_on_line(m_pos)) return false;
        m_diags.error(t.loc, fmt::format("unknown key \"{}\" {}", t.text, where(schema)),
                      key_hint(t.text, schema));
        next();
        skip_entry_rest(schema);
        continue;
      }
      if (top && t.text == "glint") {
        m_diags.error(t.loc, "the version line must be the first line of the file, once");
        next();
        skip_entry_rest(schema);
        continue;
      }
      ast::Entry entry;
      if (top && t.text == "param") {
        entry = parse_param();
      } else if (top && t.text == "include") {
        if (m_options && !m_options->expand_includes) {
          ast::Entry inc = parse_include_entry();
          if (!inc.malformed) block.entries.push_back(std::move(inc));
          continue;
        }
        parse_include(block, seen);
        continue;
      } else if (t.text == "repeat") {
        entry = parse_repeat(*spec, depth);
      } else {
        entry = parse_entry(*spec, schema, depth);
      }
      if (!spec->repeatable) {
        auto [it, inserted] = seen.emplace(entry.key, entry.loc);
        if (!inserted) {
          m_diags.error(entry.loc, fmt::format("duplicate key \"{}\" {}", entry.key, where(schema)),
                        "each key may appear once per block");
          m_diags.note(it->second, "first given here");
          continue;
        }
      }
      block.entries.push_back(std::move(entry));
    }
  }

  // True for keys whose first value is a name (`material NAME`, `light NAME TYPE`), as their
  // usage in the schema says.
  static bool takes_name(const KeySpec& spec) {
    return spec.arity > 0 && spec.usage.size() > spec.key.size() &&
           spec.usage.substr(0, spec.key.size()) == spec.key &&
           spec.usage.substr(spec.key.size()).starts_with(" NAME");
  }

  // True when the next token is an identifier on the current entry's line that is a key of
  // `schema`, where a value was due: a name written without quotes that is also a key.
  bool is_key_as_name(const BlockSchema& schema) const {
    const Token& t = peek();
    return t.kind == TokenKind::identifier && schema.find(t.text) && !first_on_line(m_pos);
  }

  bool first_on_line(size_t index) const {
    return index == 0 || m_tokens[index - 1].loc.line != m_tokens[index].loc.line ||
           m_tokens[index - 1].loc.file != m_tokens[index].loc.file;
  }

  ast::Entry parse_entry(const KeySpec& spec, const BlockSchema& schema, int depth) {
    ast::Entry e;
    const Token& key = next();
    e.key = key.text;
    e.loc = key.loc;
    if (spec.block == BlockRule::instead && peek().kind == TokenKind::lbrace) {
      e.last_loc = e.loc;
      e.block = parse_block(*spec.child, depth, e.malformed);
      return e;
    }
    while (int(e.values.size()) < spec.arity && is_value_start(peek(), &schema)) {
      e.values.push_back(parse_value(depth, spec.name_list));
    }
    if (e.values.empty() && takes_name(spec) && is_key_as_name(schema)) {
      // `material cube`: the name is also a key of this block, so the parser saw the value
      // end there and `cube` start the next entry.
      const Token& word = peek();
      m_diags.error(
          word.loc,
          fmt::format("\"{}\" expects a value, found \"{}\", which is {}", e.key, word.text,
                      schema.name == "top level" ? std::string("a top-level key")
                                                 : fmt::format("a key of {} blocks", schema.name)),
          fmt::format("a name that is also a key must be quoted: write {} \"{}\"", e.key,
                      word.text));
      e.malformed = true;
      // Taken as the unquoted name with the rest of its entry, unless it starts an entry of
      // its own (`material cube 2` in an object: `cube 2`).
      const KeySpec& as_key = *schema.find(word.text);
      const Token& after = m_tokens[m_pos + 1];
      const bool named_block = spec.block == BlockRule::required && after.kind == TokenKind::lbrace;
      const bool own_entry =
          !named_block &&
          (as_key.arity > 0 ? is_value_start(after, &schema)
                            : as_key.block != BlockRule::none && after.kind == TokenKind::lbrace);
      if (!own_entry) {
        next();
        for (int i = 1; i < spec.arity && is_value_start(peek(), &schema); ++i) skip_one();
        if (spec.block == BlockRule::required && peek().kind == TokenKind::lbrace) skip_balanced();
      }
      return e;
    }
    e.last_loc = m_tokens[m_pos - 1].loc;
    if (int(e.values.size()) < spec.arity) {
      bool block_instead = spec.block == BlockRule::instead;
      std::string expects = spec.arity == 1
                                ? std::string(block_instead ? "a value or a block" : "a value")
                                : fmt::format("{} values", spec.arity);
      std::string found = e.values.empty() ? describe(peek()) : fmt::format("{}", e.values.size());
      m_diags.error(e.values.empty() ? span(e.loc, e.loc) : e.loc,
                    e.values.empty()
                        ? fmt::format("\"{}\" expects {}, found {}", e.key, expects, found)
                        : fmt::format("\"{}\" expects {}, found {}", e.key, expects, found),
                    fmt::format("usage: {}", spec.usage));
      e.malformed = true;
    } else if (is_value_start(peek(), &schema) && peek().kind != TokenKind::identifier) {
      // An identifier after a complete entry is taken as the next key (misspelled keys are
      // reported as unknown keys, with a hint); anything else is one value too many.
      const Token& extra = peek();
      m_diags.error(extra.loc,
                    fmt::format("too many values for \"{}\" (it takes {})", e.key, spec.arity),
                    fmt::format("usage: {}", spec.usage));
      e.malformed = true;
      while (is_value_start(peek(), &schema) && peek().kind != TokenKind::identifier) {
        if (peek().kind == TokenKind::lbracket) {
          skip_balanced();
        } else {
          next();
        }
      }
    }
    if (spec.block == BlockRule::required) {
      if (peek().kind == TokenKind::lbrace) {
        e.block = parse_block(*spec.child, depth, e.malformed);
      } else if (!e.malformed) {
        m_diags.error(peek().loc,
                      fmt::format("expected '{{' after \"{}\", found {}", e.key, describe(peek())),
                      fmt::format("usage: {}", spec.usage));
        e.malformed = true;
      }
    } else if (peek().kind == TokenKind::lbrace) {
      m_diags.error(peek().loc, fmt::format("\"{}\" takes no block", e.key),
                    fmt::format("usage: {}", spec.usage));
      e.malformed = true;
      skip_balanced();
    }
    return e;
  }

  std::unique_ptr<ast::Block> parse_block(const BlockSchema& schema, int depth, bool& malformed) {
    auto block = std::make_unique<ast::Block>();
    const Token& open = peek();
    block->open_loc = open.loc;
    if (depth + 1 > kMaxNestingDepth) {
      m_diags.error(open.loc, fmt::format("blocks nested more than {} deep", kMaxNestingDepth));
      skip_balanced();
      malformed = true;
      return block;
    }
    next();
    SeenKeys seen;
    bool closed = parse_entries(schema, *block, seen, depth + 1, false);
    if (peek().kind == TokenKind::rbrace) {
      block->close_loc = next().loc;
      return block;
    }
    block->close_loc = peek().loc;
    malformed = true;
    if (closed) {
      m_diags.error(open.loc, fmt::format("unterminated {} block: missing '}}'", schema.name),
                    "the block opened here is not closed before the end of the file");
    } else {
      m_diags.error(open.loc, fmt::format("unterminated {} block: missing '}}'", schema.name),
                    fmt::format("\"{}\" on line {} is not a key of {}; close the block before it",
                                peek().text, peek().loc.line, a_block(schema.name)));
    }
    return block;
  }

  // `names`: a vector may hold identifiers and strings (KeySpec::name_list).
  ast::Value parse_value(int depth, bool names = false) {
    const Token& t = peek();
    ast::Value v;
    v.loc = t.loc;
    switch (t.kind) {
      case TokenKind::number:
        v.kind = ast::ValueKind::number;
        v.number = t.number;
        v.unit = t.unit;
        v.is_integer = t.is_integer;
        v.text = t.text;
        next();
        return v;
      case TokenKind::string:
        v.kind = ast::ValueKind::string;
        v.text_loc = FileLoc{t.loc.file, t.loc.line, t.loc.column + 1, uint32_t(t.text.size())};
        v.escapes = t.escapes;
        break;
      case TokenKind::identifier:
        v.kind = ast::ValueKind::identifier;
        break;
      case TokenKind::param_ref:
        v.kind = ast::ValueKind::param_ref;
        break;
      case TokenKind::expression:
        v.kind = ast::ValueKind::expression;
        v.unit = t.unit;
        v.text_loc = t.loc;
        break;
      case TokenKind::lbracket:
        return parse_vector(depth, names);
      default:
        // Callers check is_value_start first.
        m_diags.error(t.loc, fmt::format("expected a value, found {}", describe(t)));
        next();
        return v;
    }
    v.text = t.text;
    next();
    return v;
  }

  ast::Value parse_vector(int depth, bool names) {
    ast::Value v;
    v.kind = ast::ValueKind::vector;
    const Token& open = peek();
    v.loc = open.loc;
    if (depth + 1 > kMaxNestingDepth) {
      m_diags.error(open.loc, fmt::format("vectors nested more than {} deep", kMaxNestingDepth));
      skip_balanced();
      return v;
    }
    next();
    while (true) {
      const Token& t = peek();
      switch (t.kind) {
        case TokenKind::rbracket:
          v.loc = span(v.loc, t.loc);
          next();
          return v;
        case TokenKind::number:
        case TokenKind::param_ref:
        case TokenKind::expression:
        case TokenKind::lbracket:
          v.elements.push_back(parse_value(depth + 1));
          continue;
        case TokenKind::identifier:
        case TokenKind::string:
          if (names) {
            v.elements.push_back(parse_value(depth + 1));
            continue;
          }
          m_diags.error(t.loc, fmt::format("{} is not allowed in a vector", describe(t)),
                        "vectors hold numbers, $parameters, expressions and vectors");
          next();
          continue;
        default:
          if (t.kind != TokenKind::eof || !m_reported_eof_in_vector) {
            m_diags.error(open.loc, "unterminated vector: missing ']'",
                          fmt::format("found {} before the closing ']'", describe(t)));
          }
          if (t.kind == TokenKind::eof) m_reported_eof_in_vector = true;
          return v;
      }
    }
  }

  ast::Entry parse_param() {
    ast::Entry e;
    const Token& key = next();
    e.key = key.text;
    e.loc = key.loc;
    if (peek().kind != TokenKind::identifier) {
      m_diags.error(
          peek().loc,
          fmt::format("expected a parameter name after param, found {}", describe(peek())),
          "usage: param NAME = VALUE");
      e.malformed = true;
      skip_entry_rest(root_schema());
      return e;
    }
    ast::Value name;
    name.kind = ast::ValueKind::identifier;
    name.loc = peek().loc;
    name.text = next().text;
    e.values.push_back(std::move(name));
    if (peek().kind != TokenKind::equals) {
      m_diags.error(peek().loc,
                    fmt::format("expected '=' after parameter name, found {}", describe(peek())),
                    "usage: param NAME = VALUE");
      e.malformed = true;
      skip_entry_rest(root_schema());
      return e;
    }
    next();
    if (!is_value_start(peek(), &root_schema())) {
      m_diags.error(peek().loc,
                    fmt::format("expected a value after '=', found {}", describe(peek())),
                    "usage: param NAME = VALUE");
      e.malformed = true;
      skip_entry_rest(root_schema());
      return e;
    }
    e.values.push_back(parse_value(0));
    e.last_loc = m_tokens[m_pos - 1].loc;
    if (is_value_start(peek(), &root_schema())) {
      m_diags.error(peek().loc, "too many values for \"param\" (it takes 1)",
                    "write vectors in brackets: param NAME = [1 2 3]");
      e.malformed = true;
      skip_entry_rest(root_schema());
    }
    return e;
  }

  // `repeat NAME FROM..TO { ... }`: values[0] the name, values[1] and [2] the bounds.
  ast::Entry parse_repeat(const KeySpec& spec, int depth) {
    ast::Entry e;
    const Token& key = next();
    e.key = key.text;
    e.loc = key.loc;
    auto fail = [&](std::string message) {
      m_diags.error(
          peek().loc, std::move(message),
          "usage: repeat NAME FROM..TO { ... }, e.g. repeat i 0..4 { object ball { ... } }");
      e.malformed = true;
      skip_entry_rest(root_schema());
      return std::move(e);
    };
    if (peek().kind != TokenKind::identifier) {
      return fail(fmt::format("expected a variable name after repeat, found {}", describe(peek())));
    }
    ast::Value name;
    name.kind = ast::ValueKind::identifier;
    name.loc = peek().loc;
    name.text = next().text;
    e.values.push_back(std::move(name));
    for (int bound = 0; bound < 2; ++bound) {
      if (bound == 1) {
        if (peek().kind != TokenKind::dotdot) {
          return fail(
              fmt::format("expected '..' in the range of repeat, found {}", describe(peek())));
        }
        next();
      }
      const Token& t = peek();
      if (t.kind != TokenKind::number && t.kind != TokenKind::param_ref &&
          t.kind != TokenKind::expression) {
        return fail(fmt::format("expected {} of the range, found {}",
                                bound == 0 ? "the first number" : "the last number", describe(t)));
      }
      e.values.push_back(parse_value(depth));
    }
    if (peek().kind != TokenKind::lbrace) {
      return fail(
          fmt::format("expected '{{' after the range of repeat, found {}", describe(peek())));
    }
    e.last_loc = m_tokens[m_pos - 1].loc;
    e.block = parse_block(*spec.child, depth, e.malformed);
    return e;
  }

  // `include "PATH"` kept as an entry, the file not read (ParseOptions::expand_includes).
  ast::Entry parse_include_entry() {
    ast::Entry e;
    const Token& key = next();
    e.key = key.text;
    e.loc = key.loc;
    if (peek().kind != TokenKind::string) {
      m_diags.error(
          peek().loc,
          fmt::format("include expects a file name in quotes, found {}", describe(peek())),
          "usage: include \"PATH\"");
      e.malformed = true;
      skip_entry_rest(root_schema());
      return e;
    }
    e.values.push_back(parse_value(0));
    e.last_loc = e.values.back().loc;
    if (is_value_start(peek(), &root_schema())) {
      m_diags.error(peek().loc, "too many values for \"include\" (it takes 1)",
                    "usage: include \"PATH\"");
      e.malformed = true;
      skip_entry_rest(root_schema());
    }
    return e;
  }

  void parse_include(ast::Block& root, SeenKeys& root_seen) {
    const Token& key = next();
    FileLoc include_loc = key.loc;
    if (peek().kind != TokenKind::string) {
      // `include common/lights.glint` (one identifier token, see the lexer) or `include x`:
      // the path without its quotes, reported once and taken with the include.
      const Token& bad = peek();
      const bool unquoted = (bad.kind == TokenKind::identifier || bad.kind == TokenKind::number ||
                             bad.kind == TokenKind::expression) &&
                            bad.loc.line == key.loc.line && bad.loc.file == key.loc.file;
      m_diags.error(bad.loc,
                    fmt::format("include expects a file name in quotes, found {}", describe(bad)),
                    unquoted ? fmt::format("paths are strings: write include \"{}\"", bad.text)
                             : std::string("usage: include \"PATH\""));
      if (unquoted) next();
      skip_entry_rest(root_schema());
      return;
    }
    const Token& path_tok = next();
    if (is_value_start(peek(), &root_schema())) {
      m_diags.error(peek().loc, "too many values for \"include\" (it takes 1)",
                    "usage: include \"PATH\"");
      skip_entry_rest(root_schema());
    }
    fs::path written(path_tok.text);
    fs::path full =
        written.is_absolute() ? written : fs::path(m_sources.name(m_file)).parent_path() / written;
    // Not next to the including file: the include directories, in order.
    std::error_code exists_ec;
    if (!written.is_absolute() && m_options && !fs::exists(full, exists_ec)) {
      for (const std::string& dir : m_options->include_dirs) {
        const fs::path candidate = fs::path(dir) / written;
        if (fs::exists(candidate, exists_ec)) {
          full = candidate;
          break;
        }
      }
    }
    std::string display = full.lexically_normal().generic_string();
    if (m_include_depth + 1 > kMaxIncludeDepth) {
      m_diags.error(path_tok.loc,
                    fmt::format("includes nested more than {} deep", kMaxIncludeDepth));
      return;
    }
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(full, ec);
    for (uint32_t f = m_file;;) {
      std::error_code ec2;
      if (fs::weakly_canonical(fs::path(m_sources.name(f)), ec2) == canonical) {
        m_diags.error(path_tok.loc,
                      fmt::format("include cycle: \"{}\" is already being read", display),
                      "a file cannot include itself, directly or through other files");
        return;
      }
      FileLoc from = m_sources.included_from(f);
      if (from.file == FileLoc::kNoFile) break;
      f = from.file;
    }
    std::string error;
    std::optional<uint32_t> id = m_sources.load(display, include_loc, kMaxSourceBytes, error);
    if (!id) {
      std::string dirs;
      if (m_options) {
        for (const std::string& dir : m_options->include_dirs) {
          dirs += (dirs.empty() ? "" : ", ") + fmt::format("\"{}\"", dir);
        }
      }
      m_diags.error(path_tok.loc,
                    fmt::format("cannot read included file \"{}\": {}", display, error),
                    m_sources.over_budget() ? std::string()
                    : dirs.empty() ? std::string("include paths are relative to the including file")
                                   : fmt::format("include paths are relative to the including "
                                                 "file, then to the include directories: {}",
                                                 dirs));
      return;
    }
    if (is_gltf(display, m_sources.text(*id))) {
      // Lexing a model would give one error per binary byte (hundreds) and say nothing useful.
      m_diags.error(path_tok.loc, fmt::format("\"{}\" is a glTF file, not a glint scene", display),
                    fmt::format("place it with `gltf NAME \"{}\" {{ }}`", path_tok.text));
      return;
    }
    // A file that is not a scene is refused before it is lexed, so that no diagnostic quotes
    // it (an include of /etc/shadow must not print its first lines).
    if (!starts_with_version_line(m_sources.text(*id))) {
      m_diags.error(path_tok.loc, fmt::format("included file \"{}\" is not a glint scene", display),
                    fmt::format("a scene file starts with the line \"glint {}\"", kFormatVersion));
      return;
    }
    FileParser sub(*id, m_sources, m_diags, m_include_depth + 1, 0, m_options);
    sub.parse_file(root, root_seen, nullptr);
  }

  // By the GLB magic, or the .gltf/.glb extension (a .gltf file is JSON).
  static bool is_gltf(const std::string& path, std::string_view text) {
    if (text.starts_with("glTF")) return true;
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".gltf" || ext == ".glb";
  }

  // Skips one token; an opening bracket or brace is skipped with everything up to its match.
  void skip_one() {
    if (peek().kind == TokenKind::lbrace || peek().kind == TokenKind::lbracket) {
      skip_balanced();
    } else {
      next();
    }
  }

  // Skips from an opening `{` or `[` to its match (or end of file), without recursion.
  void skip_balanced() {
    size_t depth = 0;
    do {
      const Token& t = next();
      if (t.kind == TokenKind::lbrace || t.kind == TokenKind::lbracket) ++depth;
      if (t.kind == TokenKind::rbrace || t.kind == TokenKind::rbracket) --depth;
      if (t.kind == TokenKind::eof) return;
    } while (depth > 0);
  }

  // After a bad key: skips its values and block, up to what looks like the next entry: a key
  // of `schema`, a near miss of one (reported next as unknown, with a hint), an identifier
  // that starts a line, or `}`.
  void skip_entry_rest(const BlockSchema& schema) {
    size_t start = m_pos;
    while (true) {
      const Token& t = peek();
      if (t.kind == TokenKind::eof || t.kind == TokenKind::rbrace) return;
      if (t.kind == TokenKind::identifier &&
          (schema.find(t.text) || (m_pos > start && first_on_line(m_pos)) ||
           !suggest(t.text, schema.key_names()).empty() || gl_key_name(t.text))) {
        return;
      }
      skip_one();
    }
  }

  const ParseOptions* m_options;
  uint32_t m_file;
  SourceManager& m_sources;
  Diagnostics& m_diags;
  int m_include_depth;
  std::vector<Token> m_tokens;
  size_t m_pos = 0;
  bool m_reported_eof_in_vector = false;
};

}  // namespace

ast::Document parse_document(uint32_t file, SourceManager& sources, Diagnostics& diags,
                             const ParseOptions& options) {
  ast::Document doc;
  doc.file = file;
  doc.root.open_loc = FileLoc{file, 1, 1, 1};
  SeenKeys seen;
  FileParser(file, sources, diags, 0, 0, &options).parse_file(doc.root, seen, &doc.version);
  return doc;
}

std::optional<ast::Value> parse_value(uint32_t file, size_t begin, SourceManager& sources,
                                      Diagnostics& diags) {
  size_t before = diags.error_count();
  FileParser p(file, sources, diags, kMaxIncludeDepth, begin);
  std::optional<ast::Value> v = p.parse_single_value();
  if (diags.error_count() != before) return std::nullopt;
  return v;
}

}  // namespace glint::parse
