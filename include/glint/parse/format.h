// The canonical text of a scene (`glint format`, SPEC.md 18): one entry per line, two spaces
// of indent per block level, values as the parser reads them back (numbers shortest
// round-trip), comments and single blank lines kept where they were. Also the writer of
// scenes made in memory (`glint expand`). Does not interpret values (scene/ does).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"

namespace glint::parse {

// A number as the lexer reads it back to the same double: shortest round-trip digits, an
// integer without '.', a non-integer with one (`1.0`), the angle unit after it (`45deg`).
std::string number_text(double x, bool integer, ast::Unit unit = ast::Unit::none);

// One value in canonical form: `1.5`, `"a \"b\""`, `name`, `$p`, `[1 2 3]`, `2*$a` (an
// expression as written).
std::string write_value(const ast::Value& v);

// `doc` in canonical layout, without comments: the text of a scene built in memory.
std::string write_document(const ast::Document& doc);

// Parses `file` (already in `sources`) without expanding its includes and returns it in
// canonical layout with its comments. nullopt when parsing added errors to `diags`.
std::optional<std::string> format_source(uint32_t file, SourceManager& sources, Diagnostics& diags);

}  // namespace glint::parse
