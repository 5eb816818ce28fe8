// Recursive-descent parser for .glint files: tokens -> ast::Document, with `include`
// directives expanded in place (relative to the including file, cycles and missing files
// reported with the include chain). Recovers at the next entry or closing brace so that one
// run reports every syntax error. Does not interpret values (scene/build does).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"

namespace glint::parse {

// `{` and `[` nested deeper than this are an error. The schema itself allows 4 block levels
// and mesh vectors need 2; the cap keeps hostile input (100000 `[`) off the call stack.
inline constexpr int kMaxNestingDepth = 32;
// Include chains deeper than this are an error (cycles are caught separately, by path).
inline constexpr int kMaxIncludeDepth = 16;

struct ParseOptions {
  // Folders searched, in order, for an `include "PATH"` with a relative PATH that is not in
  // the including file's folder (the CLI's -I DIR and GLINT_PATH).
  std::vector<std::string> include_dirs;
  // False: an `include "PATH"` stays an entry of the document (key "include", values[0]
  // the path) and the file is not read (`glint format` prints the file as written).
  bool expand_includes = true;
};

// Parses file `file` (already in `sources`) and every file it includes (loaded into
// `sources`). Always returns a document; it is meaningful only when no errors were added.
ast::Document parse_document(uint32_t file, SourceManager& sources, Diagnostics& diags,
                             const ParseOptions& options = {});

// Parses exactly one value (number, string, identifier, vector or $ref) from byte `begin` of
// `file` to its end: the text of a `--set NAME=VALUE` override. nullopt after an error.
std::optional<ast::Value> parse_value(uint32_t file, size_t begin, SourceManager& sources,
                                      Diagnostics& diags);

}  // namespace glint::parse
