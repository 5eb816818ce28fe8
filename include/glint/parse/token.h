// Tokens of the .glint language, as the lexer produces them. Each keeps its FileLoc.
// Does not know which keys exist (parse/schema.h) or what values mean (scene/build).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "glint/core/file_loc.h"
#include "glint/parse/ast.h"

namespace glint::parse {

enum class TokenKind {
  identifier,  // key, keyword value or name: [A-Za-z_][A-Za-z0-9_]*
  number,      // -1.5e3, 42, 45deg, 0.7rad
  string,      // "..." with the escapes already resolved
  param_ref,   // $name (text holds the name without '$')
  lbrace,      // {
  rbrace,      // }
  lbracket,    // [
  rbracket,    // ]
  equals,      // =
  expression,  // (2*$a), $i*2.5, 2^$k: text holds the expression as written (SPEC.md 9,
               // "Arithmetic")
  dotdot,      // .. (in `repeat i 0..4`)
  eof,
};

struct Token {
  TokenKind kind = TokenKind::eof;
  FileLoc loc = kNoLoc;
  std::string text;  // identifier, string contents, param name
  double number = 0.0;
  ast::Unit unit = ast::Unit::none;
  bool is_integer = false;        // written without '.', exponent or unit
  std::vector<uint32_t> escapes;  // string: offsets in `text` of bytes written as escapes
};

// How a token is named in messages: `number 4`, `identifier foo`, `'{'`, `end of file`.
std::string describe(const Token& t);

}  // namespace glint::parse
