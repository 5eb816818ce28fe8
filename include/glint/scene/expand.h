// `glint expand` (SPEC.md 18): a scene as one self-contained text, with what the builder
// resolves written out: includes inlined, `param` lines removed and `$NAME` replaced by its
// value, expressions evaluated to numbers, each `repeat` body written once per value with the
// names the builder gives it (`ball[2]`) and its references to those names made explicit.
// glTF entries stay entries. The expanded text builds to the same Scene as the original.
#pragma once

#include <optional>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"

namespace glint::scene {

// The expansion of `doc`, a document that builds without errors with `options` (its
// overrides apply). Relative paths of glTF entries and heightfield images spelled in an
// included file are rewritten relative to the main file's folder.
ast::Document expand(const ast::Document& doc, const LoadOptions& options, SourceManager& sources);

// Reads, parses and builds `path` (reporting to `diags` as load_scene does), then returns the
// text of its expansion. nullopt when `diags` has errors.
std::optional<std::string> expand_scene(const std::string& path, const LoadOptions& options,
                                        SourceManager& sources, Diagnostics& diags);

}  // namespace glint::scene
