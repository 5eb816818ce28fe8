// Turns a parsed document into the immutable Scene: checks every key's type, arity and range,
// resolves parameters (with --set overrides) and material names, bakes transforms and
// tessellates geometry through geom/. Reports every mistake it finds, not only the first.
// Does not read files or parse text (parse/ does), apart from lexing override values.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/scene.h"

namespace glint::scene {

// `--set NAME=VALUE` from the command line; the value text is lexed as a scene value.
struct ParamOverride {
  std::string name;
  std::string value_text;
};

struct LoadOptions {
  std::vector<ParamOverride> overrides;
};

// Largest image side accepted: keeps width * height * samples * channels far from overflow
// and catches typos such as `size 80000 600`.
inline constexpr int kMaxImageSize = 16384;
// Largest user mesh accepted inline: bigger meshes belong in a glTF file.
inline constexpr size_t kMaxInlineMeshVertices = size_t(1) << 22;

// Builds the scene of `doc`. Returns nullopt when `diags` has errors (including ones that
// were already there). Scene::source_path is the name of doc.file in `sources`.
std::optional<Scene> build(const ast::Document& doc, const LoadOptions& options,
                           SourceManager& sources, Diagnostics& diags);

}  // namespace glint::scene
