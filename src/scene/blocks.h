// One builder per block of a scene file, each in its own file and each reading its entries
// through an EntryReader: image_block.cpp (image, lighting, ambient), camera_block.cpp,
// light_block.cpp, material_block.cpp, object_block.cpp (with transforms), geometry.cpp
// (procedural shapes and mesh), heightfield.cpp, output_block.cpp. Private to scene/.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>

#include "glint/geom/mesh.h"
#include "glint/geom/primitives.h"
#include "glint/parse/ast.h"
#include "scene/build_context.h"
#include "scene/entry_reader.h"

namespace glint::scene {

void build_image(const ast::Entry& block, BuildContext& cx);
void build_lighting(const ast::Entry& block, BuildContext& cx);
void build_camera(const ast::Entry& block, BuildContext& cx);
void build_light(const ast::Entry& block, BuildContext& cx);
void build_named_material(const ast::Entry& block, BuildContext& cx);
void build_object(const ast::Entry& block, BuildContext& cx);
void build_output(const ast::Entry& block, BuildContext& cx);
// `sweep { ... }` (sweep_block.cpp): Scene::sweep, checked as read_sweep_block does.
void build_sweep(const ast::Entry& block, BuildContext& cx);
// Confinement, as POV-Ray's I/O restrictions (output_block.cpp): a file a scene writes must
// resolve (symbolic links followed, `..` applied) to a path under the main scene file's
// folder. nullopt when it does, else what it resolves to.
std::optional<std::string> outside_scene_folder(const std::string& file,
                                                const std::string& scene_path);
// `gltf NAME "PATH" { ... }` (gltf_block.cpp): one object per drawn glTF primitive, the
// file's lights, and its cameras for `camera { gltf "NAME/CAMERA" }`.
void build_gltf(const ast::Entry& block, BuildContext& cx);
// Gives the scene the glTF camera a `camera { gltf ... }` named, once every entry is built.
void resolve_gltf_camera(BuildContext& cx);

// The material of a `material NAME { ... }` or inline `material { ... }` block.
MaterialDef material_block(const ast::Entry& block, const std::string& name, BuildContext& cx);
// A located no-effect warning at each key of `def` read only by a shading model that none of
// `shadings` (the models of the objects using it) is; `users` ends the message.
void report_model_keys(const MaterialDef& def, std::span<const ShadingModel> shadings,
                       std::string_view users, BuildContext& cx);
// The keys of a `lines { ... }` block (top level or object).
LineKeys lines_block(const ast::Entry& block, BuildContext& cx);
// Sets every key that `over` sets on `under` (an object's keys over the default, an
// override's over a gltf entry's).
void overlay_lines(LineKeys& under, const LineKeys& over);
// Gives every object its LineSettings (its own keys over the top-level default) and, when it
// draws mesh edges, the adjacency of its mesh (built once per mesh).
void resolve_lines(BuildContext& cx);
// `repeat NAME FROM..TO { ... }`: its body once per value, NAME bound to it (repeat_block.cpp).
void build_repeat(const ast::Entry& block, BuildContext& cx);

// The material of a `material NAME { ... }` or inline `material { ... }` block.
MaterialDef material_block(const ast::Entry& block, const std::string& name, BuildContext& cx);
// Reads the object's `lights [NAME ...]` (light_links.cpp), resolved by resolve_light_links
// once every light is known.
void read_light_links(const ast::Value& v, size_t object, BuildContext& cx);
void resolve_light_links(BuildContext& cx);
// Gives each object its `material NAME`, once every named material is known.
void resolve_materials(BuildContext& cx);
// A warning at each `back` material when the light model is one-sided (it is never used).
void report_unused_back_materials(BuildContext& cx);

// True for translate, rotate, scale and matrix.
bool is_transform(std::string_view key);
// Applies transform entry `e` to `model` (post-multiplied, as GL's matrix stack does).
void transform(const ast::Entry& e, EntryReader& r, mat4& model, BuildContext& cx);

// True for the keys of an object that give its geometry (icosphere, ..., heightfield, mesh).
bool is_geometry(std::string_view key);
// The mesh of geometry entry `g`, or null after an error. `flat` says the object is shaded
// with face normals, so keys that only shape vertex normals have no effect.
std::shared_ptr<const geom::Mesh> build_geometry(const ast::Entry& g, geom::SphereNormals sn,
                                                 bool flat, BuildContext& cx);
std::shared_ptr<const geom::Mesh> build_heightfield(const ast::Entry& g, BuildContext& cx);

}  // namespace glint::scene
