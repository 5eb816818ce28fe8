// build(): the top level of a document, in file order, handed to one builder per block
// (scene/blocks.h); then material references are resolved and unused input is reported.
#include "glint/scene/build.h"

#include <fmt/format.h>

#include "scene/blocks.h"
#include "scene/build_context.h"
#include "scene/entry_reader.h"

namespace glint::scene {

std::shared_ptr<const geom::Mesh> BuildContext::cached(const std::string& key,
                                                       const std::function<geom::Mesh()>& make) {
  if (!options.make_meshes) return unmade();
  auto it = meshes.find(key);
  if (it != meshes.end()) return it->second;
  auto mesh = std::make_shared<const geom::Mesh>(make());
  meshes.emplace(key, mesh);
  return mesh;
}

std::shared_ptr<const geom::Mesh> BuildContext::unmade() {
  if (!unmade_mesh) unmade_mesh = std::make_shared<const geom::Mesh>();
  return unmade_mesh;
}

std::optional<ast::Value> BuildContext::header_value(const ast::Entry& e, size_t i) {
  if (e.malformed || i >= e.values.size()) return std::nullopt;
  ast::Value v = e.values[i];
  if (!params.substitute(v)) return std::nullopt;
  return v;
}

void BuildContext::claim_name(std::map<std::string, FileLoc>& names, const std::string& name,
                              FileLoc loc, std::string_view what) {
  auto [it, inserted] = names.emplace(name, loc);
  if (inserted) return;
  diags.error(loc, fmt::format("duplicate {} name \"{}\"", what, name));
  diags.note(it->second, "first defined here");
}

namespace {

void top_level(const ast::Entry& e, EntryReader& r, BuildContext& cx) {
  r.use(e);
  if (e.key == "param") {
    cx.params.define(e);
  } else if (e.key == "image") {
    build_image(e, cx);
  } else if (e.key == "camera") {
    build_camera(e, cx);
  } else if (e.key == "ambient") {
    if (auto v = r.value(e)) set(cx.values.rgb(*v, "ambient"), cx.scene.light_model.ambient);
  } else if (e.key == "lighting") {
    build_lighting(e, cx);
  } else if (e.key == "light") {
    build_light(e, cx);
  } else if (e.key == "material") {
    build_named_material(e, cx);
  } else if (e.key == "object") {
    build_object(e, cx);
  } else if (e.key == "output") {
    build_output(e, cx);
  } else if (e.key == "sweep") {
    build_sweep(e, cx);
  } else if (e.key == "gltf") {
    build_gltf(e, cx);
  } else if (e.key == "lines") {
    cx.default_lines = lines_block(e, cx);
  } else if (e.key == "repeat") {
    build_repeat(e, cx);
  } else {
    // The parser's schema and this switch list the same keys; a new key must reach both.
    cx.diags.error(e.loc, fmt::format("internal: key \"{}\" has no builder", e.key));
  }
}

}  // namespace

std::optional<Scene> build(const ast::Document& doc, const LoadOptions& options,
                           SourceManager& sources, Diagnostics& diags) {
  BuildContext cx(doc, options, sources, diags);
  cx.scene.source_path = doc.file < sources.file_count() ? sources.name(doc.file) : "";
  EntryReader root(doc.root.entries, "the top level", cx);
  for (const ast::Entry& e : root.entries()) top_level(e, root, cx);
  root.finish();
  resolve_materials(cx);
  resolve_gltf_camera(cx);
  resolve_lines(cx);
  resolve_light_links(cx);
  // After an error a parameter may look unused only because its use was misspelled
  // (undefined_param) or its line was rejected: the warning would point the wrong way.
  if (!diags.has_errors()) cx.params.report_unused();
  report_unused_back_materials(cx);
  cx.scene.params = cx.params.texts();
  cx.scene.triangle_count = cx.frame_triangles;
  if (diags.has_errors()) return std::nullopt;
  return std::move(cx.scene);
}

}  // namespace glint::scene
