#include <cstdio>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/scene/expand.h"

namespace glint::cli {

int run_expand(const ExpandArgs& args) {
  scene::LoadOptions options = args.limits;
  if (!parse_sets(args.sets, options.overrides)) return kExitScene;
  options.include_dirs = include_path(args.include_dirs);
  SourceManager sources;
  Diagnostics diags;
  const std::optional<std::string> text = scene::expand_scene(args.scene, options, sources, diags);
  print_diagnostics(diags, sources);
  if (!text) return kExitScene;
  std::fwrite(text->data(), 1, text->size(), stdout);
  return kExitOk;
}

}  // namespace glint::cli
