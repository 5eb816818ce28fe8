// libFuzzer target: one glTF file (.glb or .gltf, told apart by the loader from the first bytes)
// through io::load_gltf and scene::import_gltf, as a scene's gltf entry reads it. The loader
// reads only files, so the input is written to one temp file per process under /tmp, reused
// for every input; a .gltf input's relative buffer URIs resolve next to it and find nothing.
// Nothing is rendered.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/io/gltf.h"
#include "glint/scene/gltf_import.h"

namespace {

const std::string& input_path() {
  static const std::string path = "/tmp/glint-fuzz-gltf-" + std::to_string(getpid()) + ".gltf";
  return path;
}

bool write_input(const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(input_path().c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!write_input(data, size)) return 0;
  glint::SourceManager sources;
  glint::Diagnostics diags;
  const std::optional<glint::io::GltfModel> model =
      glint::io::load_gltf(input_path(), glint::io::GltfLoadOptions{}, glint::kNoLoc, diags);
  if (model) {
    glint::scene::GltfImportOptions options;
    options.name_prefix = "fuzz";
    (void)glint::scene::import_gltf(*model, options, glint::kNoLoc, diags);
    options.smooth_crease_deg = 30.0f;  // the averaged-normal path as well as the flat one
    (void)glint::scene::import_gltf(*model, options, glint::kNoLoc, diags);
  }
  (void)glint::format_diagnostics(diags, sources);  // the CLI prints every diagnostic
  return 0;
}
