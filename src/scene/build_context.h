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
#include "glint/geom/adjacency.h"
#include "glint/geom/mesh.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"
#include "glint/scene/scene.h"
#include "scene/params.h"
#include "scene/values.h"

namespace glint::scene {

// A material key that only one shading model reads (warm: gooch, bands: cel), for the
// located no-effect warning when no object using the material has that model.
struct ModelKey {
  std::string key;
  FileLoc loc;
  ShadingModel model;
};

struct MaterialDef {
  Material front;
  std::vector<ModelKey> model_keys;  // of the front and the back material
  std::optional<Material> back;
  FileLoc loc;
  FileLoc back_loc = kNoLoc;  // of the `back` key, when there is one
};

// The keys of one `lines { ... }` block; unset keys take the scene default's, then
// LineSettings' defaults.
struct LineKeys {
  std::optional<bool> silhouette, boundary, outline;
  std::optional<std::optional<float>> crease_deg;  // set to nullopt by `crease off`
  std::optional<float> width;
  std::optional<vec3> color;
};

// `material NAME` on an object, resolved once every named material is known.
struct PendingMaterial {
  size_t object;
  std::string name;
  FileLoc loc;
  std::string scope;  // BuildContext::name_scope where it was written
};

// `camera { gltf "NAME/CAMERA" }`, resolved once every gltf entry is built.
struct PendingCamera {
  std::string name;
  FileLoc loc;
};

// `lights [NAME ...]` on an object, resolved once every light is known.
struct PendingLights {
  size_t object;
  std::vector<std::pair<std::string, FileLoc>> names;
  std::string scope;  // BuildContext::name_scope where it was written
};

// Bodies of `repeat` that one document may build, nested ones counted each time: each makes
// its objects and lights anew, and 10000 is a 100 x 100 grid, beyond any figure.
inline constexpr uint64_t kMaxRepetitions = 10000;

// The names `name` may mean when written inside repetitions `scope` ("[2]" or "[1][3]"):
// the innermost repetition's own first (`m[1][3]`), then the enclosing ones, then `m`.
std::vector<std::string> scoped_candidates(const std::string& name, const std::string& scope);

struct BuildContext {
  BuildContext(const ast::Document& doc, const LoadOptions& load_options,
               SourceManager& source_files, Diagnostics& diagnostics)
      : options(load_options),
        sources(source_files),
        diags(diagnostics),
        values(diagnostics),
        params(doc, load_options, source_files, diagnostics) {
    values.set_param_names(params.declared_names());
  }

  // Value `i` of entry `e` itself (a block's header: `light NAME TYPE`, `icosphere 3`) with
  // its $parameters substituted; nullopt when the parser reported `e`, or after an error.
  std::optional<ast::Value> header_value(const ast::Entry& e, size_t i);

  // Records `name` (of a light or object, `what`) in `names`: an error with a note at the
  // first definition when it is already there.
  void claim_name(std::map<std::string, FileLoc>& names, const std::string& name, FileLoc loc,
                  std::string_view what);

  // The mesh stored under `key`, made by `make` the first time: identical geometry is
  // tessellated and stored once. Without LoadOptions::make_meshes, `make` is not called and
  // the mesh is unmade().
  std::shared_ptr<const geom::Mesh> cached(const std::string& key,
                                           const std::function<geom::Mesh()>& make);
  // The one empty mesh that stands for every mesh a load without LoadOptions::make_meshes
  // validated and did not make.
  std::shared_ptr<const geom::Mesh> unmade();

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
  std::vector<PendingLights> pending_lights;
  std::vector<FileLoc> back_materials;  // every `back` key, for the one-sided warning
  // The top-level `lines { ... }`: the default of every object (object keys override it).
  std::optional<LineKeys> default_lines;
  std::map<size_t, LineKeys> object_lines;  // by index into Scene::objects
  std::map<const geom::Mesh*, std::shared_ptr<const geom::Adjacency>> adjacencies;
  std::map<std::string, std::shared_ptr<const geom::Mesh>> meshes;
  std::shared_ptr<const geom::Mesh> unmade_mesh;  // made on the first unmade()
  std::map<std::string, FileLoc> gltf_names;      // gltf entries
  std::map<std::string, Camera> gltf_cameras;     // "NAME/CAMERA" of every gltf entry
  std::optional<PendingCamera> gltf_camera;
  uint64_t frame_triangles = 0;
  bool reported_frame_budget = false;
  // Inside `repeat` bodies: "[i]" per enclosing repetition, appended to the names of the
  // objects, lights and materials defined there (`ball[0]` .. `ball[4]`).
  std::string name_scope;
  uint64_t repetitions = 0;
  uint64_t expression_work = 0;  // heightfield expression nodes × vertices so far
};

}  // namespace glint::scene
