// Reads a .glint scene from a file or a string: parse (with includes), then build. The one
// call the CLI and the batch driver make. Never prints; everything goes to Diagnostics.
#pragma once

#include <optional>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/scene/build.h"
#include "glint/scene/scene.h"

namespace glint::scene {

// Reads `path`, parses it, expands includes and builds. Returns nullopt when `diags` has
// errors. Scene::source_path is `path` as given.
std::optional<Scene> load_scene(const std::string& path, const LoadOptions& options,
                                SourceManager& sources, Diagnostics& diags);

// The same for text that is not on disk (tests, generated scenes). Includes resolve relative
// to the directory part of `name`.
std::optional<Scene> load_scene_text(const std::string& name, std::string text,
                                     const LoadOptions& options, SourceManager& sources,
                                     Diagnostics& diags);

}  // namespace glint::scene
