#include <cstdio>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/io/image_writer.h"
#include "glint/parse/format.h"
#include "glint/parse/lexer.h"
#include "glint/scene/load.h"

namespace glint::cli {

int run_format(const FormatArgs& args) {
  if (args.scenes.size() > 1 && !args.check && !args.in_place) {
    std::fprintf(stderr,
                 "glint: error: format prints one scene, and %zu were given\n"
                 "hint: use --check or -i for several files\n",
                 args.scenes.size());
    return kExitScene;
  }
  int code = kExitOk;
  for (const std::string& path : args.scenes) {
    SourceManager sources;
    Diagnostics diags;
    std::string error;
    const std::optional<uint32_t> file = sources.load(path, kNoLoc, parse::kMaxSourceBytes, error);
    std::optional<std::string> text;
    if (!file) {
      diags.error(kNoLoc, "cannot read scene file \"" + path + "\": " + error);
    } else if (scene::is_gltf_path(path)) {
      // Lexed, a model gives one error per binary byte.
      diags.error(kNoLoc, "\"" + path + "\" is a glTF file, not a glint scene");
    } else {
      text = parse::format_source(*file, sources, diags);
    }
    print_diagnostics(diags, sources);
    if (!text) {
      code = kExitScene;
      continue;
    }
    const bool canonical = *text == sources.text(*file);
    if (args.check) {
      if (!canonical) {
        std::printf("%s\n", path.c_str());
        if (code == kExitOk) code = kExitRuntime;
      }
    } else if (args.in_place) {
      Diagnostics write_diags;
      if (!canonical && !io::write_file_atomic(path, *text, write_diags)) {
        print_diagnostics(write_diags, sources);
        if (code == kExitOk) code = kExitRuntime;
      }
    } else {
      std::fwrite(text->data(), 1, text->size(), stdout);
    }
  }
  return code;
}

}  // namespace glint::cli
