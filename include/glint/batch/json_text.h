// JSON text as glint writes it: the sweep manifest, the batch report and serve's replies.
// One escaper for all of them, nlohmann's serializer (already what batch/ and serve/ build
// their documents with), behind glint's one UTF-8 decoder (glint/core/utf8.h): text that is
// not UTF-8 (a file name, an OCIO config's names) is repaired the same way everywhere instead
// of making nlohmann throw. Does not parse JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace glint::batch {

// `s` as a JSON string literal, quotes included: `"` and `\` escaped, control characters
// (below U+0020) as \b \f \n \r \t or \u00XX, valid UTF-8 as it is, and each byte that
// decode_utf8 rejects as U+FFFD (valid_utf8).
std::string json_string(std::string_view s);

// `doc` as JSON text, as nlohmann's dump(indent) writes it (-1: one line), every string and
// object key in it repaired as json_string repairs them first.
std::string json_text(const nlohmann::ordered_json& doc, int indent = -1);

}  // namespace glint::batch
