#include "glint/scene/load.h"

#include <fmt/format.h>

#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"

namespace glint::scene {

namespace {

std::optional<Scene> parse_and_build(uint32_t file, const LoadOptions& options,
                                     SourceManager& sources, Diagnostics& diags) {
  ast::Document doc =
      parse::parse_document(file, sources, diags, parse::ParseOptions{options.include_dirs});
  // Stop between stages: building a document with syntax errors would only add noise.
  if (diags.has_errors()) return std::nullopt;
  return build(doc, options, sources, diags);
}

}  // namespace

std::optional<Scene> load_scene(const std::string& path, const LoadOptions& options,
                                SourceManager& sources, Diagnostics& diags) {
  if (is_gltf_path(path)) return load_gltf_scene(path, options, diags);
  std::string error;
  std::optional<uint32_t> file = sources.load(path, kNoLoc, parse::kMaxSourceBytes, error);
  if (!file) {
    diags.error(kNoLoc, fmt::format("cannot read scene file \"{}\": {}", path, error));
    return std::nullopt;
  }
  return parse_and_build(*file, options, sources, diags);
}

std::optional<Scene> load_scene_text(const std::string& name, std::string text,
                                     const LoadOptions& options, SourceManager& sources,
                                     Diagnostics& diags) {
  uint32_t file = sources.add(name, std::move(text));
  return parse_and_build(file, options, sources, diags);
}

}  // namespace glint::scene
