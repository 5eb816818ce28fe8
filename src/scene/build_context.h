// What the block builders share while one document is built: the diagnostics, the typed value
// reader, the parameters, the scene being filled, the names seen so far and the mesh cache.
// Private to scene/.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/geom/mesh.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"
#include "glint/scene/scene.h"
#include "scene/params.h"
#include "scene/values.h"

namespace glint::scene {

struct MaterialDef {
  Material front;
  std::optional<Material> back;
  FileLoc loc;
  FileLoc back_loc = kNoLoc;  // of the `back` key, when there is one
};

// `material NAME` on an object, resolved once every named material is known.
struct PendingMaterial {
  size_t object;
  std::string name;
  FileLoc loc;
};

struct BuildContext {
  BuildContext(const ast::Document& doc, const LoadOptions& load_options,
               SourceManager& source_files, Diagnostics& diagnostics)
      : options(load_options),
        sources(source_files),
        diags(diagnostics),
        values(diagnostics),
        params(doc, load_options, source_files, diagnostics) {}

  // Value `i` of entry `e` itself (a block's header: `light NAME TYPE`, `icosphere 3`) with
  // its $parameters substituted; nullopt when the parser reported `e`, or after an error.
  std::optional<ast::Value> header_value(const ast::Entry& e, size_t i);

  // Records `name` (of a light or object, `what`) in `names`: an error with a note at the
  // first definition when it is already there.
  void claim_name(std::map<std::string, FileLoc>& names, const std::string& name, FileLoc loc,
                  std::string_view what);

  // The mesh stored under `key`, made by `make` the first time: identical geometry is
  // tessellated and stored once.
  std::shared_ptr<const geom::Mesh> cached(const std::string& key,
                                           const std::function<geom::Mesh()>& make);

  // Adds the `triangles` geometry `g` will make to the frame's count, before it is made.
  // False when the frame is over its budget: an error at `g` the first time, and after it
  // every geometry is refused untessellated (geometry.cpp).
  bool claim_triangles(const ast::Entry& g, uint64_t triangles);

  const LoadOptions& options;
  SourceManager& sources;
  Diagnostics& diags;
  Values values;
  Params params;
  Scene scene;
  std::map<std::string, FileLoc> light_names;
  std::map<std::string, FileLoc> object_names;
  std::map<std::string, MaterialDef> materials;
  std::vector<PendingMaterial> pending;
  std::vector<FileLoc> back_materials;  // every `back` key, for the one-sided warning
  std::map<std::string, std::shared_ptr<const geom::Mesh>> meshes;
  uint64_t frame_triangles = 0;
  bool reported_frame_budget = false;
  uint64_t expression_work = 0;  // heightfield expression nodes × vertices so far
};

}  // namespace glint::scene
