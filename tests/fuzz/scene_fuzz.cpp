// libFuzzer target: a scene text through the lexer, parser and builder, as `glint check` reads
// it. Lines of the form `//set NAME=VALUE` in the text become `--set` overrides, so the fuzzer
// mutates overrides and the scene together. Nothing is rendered.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/scene/load.h"

namespace {

// Overrides read from one input: more would only slow each run without reaching new code.
constexpr size_t kMaxOverrides = 8;

glint::scene::LoadOptions overrides_in(std::string_view text) {
  glint::scene::LoadOptions options;
  constexpr std::string_view kPrefix = "//set ";
  for (size_t at = text.find(kPrefix); at != std::string_view::npos;
       at = text.find(kPrefix, at + 1)) {
    if (options.overrides.size() == kMaxOverrides) break;
    std::string_view line = text.substr(at + kPrefix.size());
    line = line.substr(0, line.find('\n'));
    const size_t eq = line.find('=');
    if (eq == std::string_view::npos) continue;
    options.overrides.push_back(
        {std::string(line.substr(0, eq)), std::string(line.substr(eq + 1))});
  }
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  const glint::scene::LoadOptions options = overrides_in(text);
  glint::SourceManager sources;
  glint::Diagnostics diags;
  // A name inside the build tree's fuzz folder: relative includes find nothing there.
  (void)glint::scene::load_scene_text("fuzz/input.glint", std::move(text), options, sources, diags);
  (void)glint::format_diagnostics(diags, sources);  // the CLI prints every diagnostic
  return 0;
}
