#include "glint/serve/param_choices.h"

#include <array>
#include <string_view>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"
#include "glint/scene/build.h"
#include "glint/scene/load.h"
// scene/ keeps its word tables private (src/scene/); they are the one list of the words.
#include "glint/scene/enum_words.h"

namespace glint::serve {

namespace {

using Choices = std::map<std::string, std::vector<std::string>>;

template <typename Table>
std::pair<std::string_view, std::vector<std::string>> words_of(const Table& table) {
  std::vector<std::string> words;
  for (const auto& w : table.words) words.emplace_back(w.word);
  return {table.key, std::move(words)};
}

// The enumerated keys whose value may be a parameter. (The light type is not: it decides
// which keys the light takes.)
const std::vector<std::pair<std::string_view, std::vector<std::string>>>& enum_keys() {
  static const std::vector<std::pair<std::string_view, std::vector<std::string>>> keys = {
      words_of(scene::kShadingWords),   words_of(scene::kCullWords),
      words_of(scene::kNormalsWords),   words_of(scene::kProjectionWords),
      words_of(scene::kWeightingWords), words_of(scene::kSphereNormalsWords)};
  return keys;
}

void collect(const ast::Block& block, Choices& out) {
  for (const ast::Entry& e : block.entries) {
    if (e.values.size() == 1 && e.values[0].kind == ast::ValueKind::param_ref) {
      for (const auto& [key, words] : enum_keys()) {
        if (e.key == key) out.emplace(e.values[0].text, words);  // the first use decides
      }
    }
    if (e.block) collect(*e.block, out);
  }
}

}  // namespace

Choices param_choices(const ast::Document& doc) {
  Choices out;
  collect(doc.root, out);
  return out;
}

Choices param_choices(const std::string& path) {
  if (scene::is_gltf_path(path)) return {};  // a glTF file on its own has no parameters
  SourceManager sources;
  // The load's own budgets: the render's load has already reported any excess.
  sources.set_budget(scene::kMaxIncludeFiles, scene::kMaxTotalSourceBytes, "", "");
  Diagnostics ignored;  // the render's load reports them
  std::string error;
  const std::optional<uint32_t> file = sources.load(path, kNoLoc, parse::kMaxSourceBytes, error);
  if (!file) return {};
  return param_choices(parse::parse_document(*file, sources, ignored));
}

}  // namespace glint::serve
