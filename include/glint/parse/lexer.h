// Turns the text of one source file into tokens with locations. Comments and whitespace are
// dropped (or, for the formatter, collected on the side); lexical mistakes (unterminated strings
// and comments, bad numbers or units, NUL bytes, invalid UTF-8, stray characters) become
// diagnostics and the lexer carries on. Does not parse: the token stream has no structure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/token.h"

namespace glint::parse {

// Larger sources are refused before they are read: parsing keeps about 120 bytes per source
// byte and ~2 s per MiB, and no hand-written scene comes near 16 MiB.
inline constexpr size_t kMaxSourceBytes = size_t(16) << 20;

// A `// ...` or `/* ... */` comment, as `glint format` keeps it.
struct Comment {
  FileLoc loc = kNoLoc;     // of its first byte (length: its bytes on that line)
  size_t offset = 0;        // of its first byte in the file
  std::string text;         // as written, `//` or `/*` included, trailing blanks of `//` removed
  uint32_t end_line = 0;    // the line of its last byte (a `/* */` may span lines)
  bool after_code = false;  // a token precedes it on its first line
};

// Tokens of `file` from byte `begin` on, always ending with one TokenKind::eof token. With
// `comments`, every comment is appended to it in file order (the tokens are the same).
std::vector<Token> lex(uint32_t file, const SourceManager& sources, Diagnostics& diags,
                       size_t begin = 0, std::vector<Comment>* comments = nullptr);

}  // namespace glint::parse
