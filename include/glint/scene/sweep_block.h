// Reads the scene's `sweep { ... }` block (format/SPEC.md §17; the record is SweepBlock in
// scene.h) as written: which declared
// parameters it sweeps and the text of their VALUES, zip, and the output pattern, contact
// sheet and manifest paths, each string with where every byte of it is spelled. Checks the
// block's shape: keys and types, each name a declared `param` (did-you-mean otherwise), no
// parameter swept twice, a manifest's extension, non-empty paths, and (unless allow_outside)
// that every path stays under the scene file's folder. Does not read the VALUES or pattern
// language (batch/sweep.h does, later, at the locations kept here) and renders nothing.
#pragma once

#include <optional>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"
#include "glint/scene/scene.h"

namespace glint::scene {

// The top-level `sweep` entry of `doc` read as above, or nullopt when the document has none
// or after an error (`diags` says which). `options` gives allow_outside; paths are confined
// to the folder of `sources.name(doc.file)`. What the builder does for Scene::sweep, without
// building the rest: a sweep needs its parameters before it can build its first frame.
std::optional<SweepBlock> read_sweep_block(const ast::Document& doc, const LoadOptions& options,
                                           const SourceManager& sources, Diagnostics& diags);

// True when `doc` has a top-level `sweep` entry (included files count).
bool declares_sweep(const ast::Document& doc);

}  // namespace glint::scene
