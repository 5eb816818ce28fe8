// Reads a .glint scene from a file or a string: parse (with includes), then build. The one
// call the CLI and the batch driver make. Never prints; everything goes to Diagnostics.
#pragma once

#include <optional>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"
#include "glint/scene/scene.h"

namespace glint::scene {

// Reads `path`, parses it, expands includes and builds. Returns nullopt when `diags` has
// errors. Scene::source_path is `path` as given. A glTF file (is_gltf_path) is handed to
// load_gltf_scene instead.
std::optional<Scene> load_scene(const std::string& path, const LoadOptions& options,
                                SourceManager& sources, Diagnostics& diags);

// The first half of load_scene: reads and parses `path` with its includes (under the
// budgets of `options`). nullopt when `diags` has errors. For `glint expand`, which builds
// the document and then writes it out.
std::optional<ast::Document> parse_scene(const std::string& path, const LoadOptions& options,
                                         SourceManager& sources, Diagnostics& diags);

// parse_scene for text that is not on disk (`glint render -`); includes resolve relative to
// the directory part of `name`.
std::optional<ast::Document> parse_scene_text(const std::string& name, std::string text,
                                              const LoadOptions& options, SourceManager& sources,
                                              Diagnostics& diags);

// The same for text that is not on disk (tests, generated scenes). Includes resolve relative
// to the directory part of `name`.
std::optional<Scene> load_scene_text(const std::string& name, std::string text,
                                     const LoadOptions& options, SourceManager& sources,
                                     Diagnostics& diags);

// True when `path` ends in .gltf or .glb (any case) or starts with the GLB magic.
bool is_gltf_path(const std::string& path);

// A glTF file on its own, as `glint render model.glb` draws it (rules in format/SPEC.md,
// "glTF import", "A glTF file on its own"): every primitive of its default scene, Phong shaded;
// a camera that frames its world bounds; its own lights scaled so that the brightest gives
// 1 at the bounds' radius, or a key/fill/back setup when it has none. `options.overrides`
// must be empty (a glTF file has no parameters). Returns nullopt when `diags` has errors.
std::optional<Scene> load_gltf_scene(const std::string& path, const LoadOptions& options,
                                     Diagnostics& diags);

}  // namespace glint::scene
