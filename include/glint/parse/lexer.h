// Turns the text of one source file into tokens with locations. Comments and whitespace are
// dropped; lexical mistakes (unterminated strings and comments, bad numbers or units, NUL
// bytes, invalid UTF-8, stray characters) become diagnostics and the lexer carries on.
// Does not parse: the token stream has no structure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/token.h"

namespace glint::parse {

// Larger sources are refused before they are read: parsing keeps about 120 bytes per source
// byte and ~2 s per MiB, and no hand-written scene comes near 16 MiB.
inline constexpr size_t kMaxSourceBytes = size_t(16) << 20;

// Tokens of `file` from byte `begin` on, always ending with one TokenKind::eof token.
std::vector<Token> lex(uint32_t file, const SourceManager& sources, Diagnostics& diags,
                       size_t begin = 0);

}  // namespace glint::parse
