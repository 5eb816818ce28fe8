#include <cstdio>
#include <cstdlib>

#include "cli/commands.h"
#include "cli/scene_loading.h"

namespace glint::cli {

int run_check(const CheckArgs& args) {
  std::vector<scene::ParamOverride> overrides;
  if (!parse_sets(args.sets, overrides)) return kExitScene;
  const char* env = std::getenv("OCIO");
  const color::ColorPipeline pipeline = color::ColorPipeline::open(args.ocio, env ? env : "");
  int bad = 0;
  for (const std::string& path : args.scenes) {
    SourceManager sources;
    const std::optional<Scene> scene = load_and_report(path, overrides, sources);
    if (scene && check_output_names(*scene, pipeline, sources)) {
      if (args.verbosity != Verbosity::quiet) std::printf("%s: ok\n", path.c_str());
    } else {
      ++bad;
    }
  }
  return bad == 0 ? kExitOk : kExitScene;
}

}  // namespace glint::cli
