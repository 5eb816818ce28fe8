// Shared by the subcommands: turns --set flags into overrides and loads a scene, printing
// its diagnostics.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/color/color_pipeline.h"
#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/scene/load.h"
#include "glint/scene/scene.h"

namespace glint::cli {

// Splits NAME=VALUE; returns false (and prints why) when a flag has no '=' or no name.
bool parse_sets(const std::vector<std::string>& sets, std::vector<scene::ParamOverride>& out);

// Loads `path`; prints every diagnostic to stderr. nullopt when the scene has errors.
std::optional<Scene> load_and_report(const std::string& path,
                                     const std::vector<scene::ParamOverride>& overrides,
                                     SourceManager& sources);

// Validates the colour space or display/view named in the scene's output block against
// `pipeline`; prints a located error (at the output block) and returns false if one is unknown.
bool check_output_names(const Scene& scene, const color::ColorPipeline& pipeline,
                        const SourceManager& sources);

}  // namespace glint::cli
