#include "cli/scene_loading.h"

#include <cstdio>

#include "glint/core/error.h"

namespace glint::cli {

bool parse_sets(const std::vector<std::string>& sets, std::vector<scene::ParamOverride>& out) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr,
                   "glint: error: --set expects NAME=VALUE, got \"%s\"\n"
                   "hint: for example --set shininess=64\n",
                   s.c_str());
      return false;
    }
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return true;
}

std::optional<Scene> load_and_report(const std::string& path,
                                     const std::vector<scene::ParamOverride>& overrides,
                                     SourceManager& sources) {
  Diagnostics diags;
  scene::LoadOptions options;
  options.overrides = overrides;
  std::optional<Scene> s = scene::load_scene(path, options, sources, diags);
  if (!diags.items().empty()) {
    const std::string text = format_diagnostics(diags, sources);
    std::fwrite(text.data(), 1, text.size(), stderr);
  }
  if (diags.has_errors()) return std::nullopt;
  return s;
}

bool check_output_names(const Scene& scene, const color::ColorPipeline& pipeline,
                        const SourceManager& sources) {
  const OutputSettings& o = scene.output;
  if (o.colorspace.empty() && o.display.empty() && o.view.empty()) return true;
  try {
    pipeline.processor({o.colorspace, o.display, o.view});
    return true;
  } catch (const Error& e) {
    Diagnostics diags;
    diags.error(o.loc, e.what());
    const std::string text = format_diagnostics(diags, sources);
    std::fwrite(text.data(), 1, text.size(), stderr);
    return false;
  }
}

}  // namespace glint::cli
