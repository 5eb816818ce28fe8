#include "glint/scene/load.h"

#include <fmt/format.h>

#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"

namespace glint::scene {

namespace {

// The flags that raise the budgets, named in the errors that report an excess.
constexpr const char* kIncludesFlag = "--max-includes N";
constexpr const char* kSourceBytesFlag = "--max-source-bytes N";

// The source budget of this load, on top of what `sources` already holds.
void set_source_budget(const LoadOptions& options, SourceManager& sources) {
  const auto add = [](size_t a, size_t b) { return b > SIZE_MAX - a ? SIZE_MAX : a + b; };
  sources.set_budget(add(sources.file_count(), options.max_include_files),
                     add(sources.total_bytes(), options.max_source_bytes), kIncludesFlag,
                     kSourceBytesFlag);
}

std::optional<Scene> parse_and_build(uint32_t file, const LoadOptions& options,
                                     SourceManager& sources, Diagnostics& diags) {
  ast::Document doc =
      parse::parse_document(file, sources, diags, parse::ParseOptions{options.include_dirs});
  // Stop between stages: building a document with syntax errors would only add noise.
  if (diags.has_errors()) return std::nullopt;
  return build(doc, options, sources, diags);
}

std::optional<uint32_t> load_file(const std::string& path, const LoadOptions& options,
                                  SourceManager& sources, Diagnostics& diags) {
  set_source_budget(options, sources);
  std::string error;
  std::optional<uint32_t> file = sources.load(path, kNoLoc, parse::kMaxSourceBytes, error);
  if (!file) diags.error(kNoLoc, fmt::format("cannot read scene file \"{}\": {}", path, error));
  return file;
}

}  // namespace

std::optional<Scene> load_scene(const std::string& path, const LoadOptions& options,
                                SourceManager& sources, Diagnostics& diags) {
  if (is_gltf_path(path)) return load_gltf_scene(path, options, diags);
  std::optional<uint32_t> file = load_file(path, options, sources, diags);
  if (!file) return std::nullopt;
  return parse_and_build(*file, options, sources, diags);
}

std::optional<ast::Document> parse_scene(const std::string& path, const LoadOptions& options,
                                         SourceManager& sources, Diagnostics& diags) {
  std::optional<uint32_t> file = load_file(path, options, sources, diags);
  if (!file) return std::nullopt;
  ast::Document doc =
      parse::parse_document(*file, sources, diags, parse::ParseOptions{options.include_dirs});
  if (diags.has_errors()) return std::nullopt;
  return doc;
}

std::optional<ast::Document> parse_scene_text(const std::string& name, std::string text,
                                              const LoadOptions& options, SourceManager& sources,
                                              Diagnostics& diags) {
  set_source_budget(options, sources);
  const uint32_t file = sources.add(name, std::move(text));
  ast::Document doc =
      parse::parse_document(file, sources, diags, parse::ParseOptions{options.include_dirs});
  if (diags.has_errors()) return std::nullopt;
  return doc;
}

std::optional<Scene> load_scene_text(const std::string& name, std::string text,
                                     const LoadOptions& options, SourceManager& sources,
                                     Diagnostics& diags) {
  set_source_budget(options, sources);
  uint32_t file = sources.add(name, std::move(text));
  return parse_and_build(file, options, sources, diags);
}

}  // namespace glint::scene
