// The one UTF-8 decoder: the lexer validates scene text with it, diagnostics use it to echo
// source lines safely, the expression lexer to size a stray character, JSON output to repair
// text that is not UTF-8. Does not transcode.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace glint {

// The largest Unicode code point.
inline constexpr char32_t kMaxCodePoint = 0x10FFFF;

// Decodes the UTF-8 sequence starting at s[i] (i < s.size()). Returns its length in bytes and
// stores the code point in `cp`; returns 0 when the bytes there are not valid UTF-8: a stray
// continuation or invalid lead byte, a truncated sequence, an overlong form, a surrogate
// (U+D800..U+DFFF) or a code point above U+10FFFF.
size_t decode_utf8(std::string_view s, size_t i, char32_t& cp);

// `s` with each byte decode_utf8 rejects replaced by U+FFFD, one per byte, resynchronising
// at the next byte as diagnostics do (where each such byte shows as \xHH); valid UTF-8 is
// copied unchanged. For text that must be UTF-8, such as JSON (batch/json_text.h).
std::string valid_utf8(std::string_view s);

// The same, for callers that need only the length.
inline size_t utf8_length(std::string_view s, size_t i) {
  char32_t cp = 0;
  return decode_utf8(s, i, cp);
}

}  // namespace glint
