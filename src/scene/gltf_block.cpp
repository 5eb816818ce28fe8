// The `gltf NAME "PATH" { ... }` block: loads the file (io/gltf), maps it (scene/gltf_import),
// places it by the block's transforms and applies the block's settings and overrides to each
// object, in this order: the import's own values, the block's material/shading/cull/lines,
// then every `override` and `override_material` that matches, in file order (the last one to
// set a key wins; `lines` keys one by one, over the top-level `lines` default). Also `camera { gltf
// "NAME/CAMERA" }`, resolved after every entry is built.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "glint/io/gltf.h"
#include "glint/scene/gltf_import.h"
#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

namespace fs = std::filesystem;

// What the block itself, or one override, sets on the objects it applies to.
struct Appearance {
  std::optional<MaterialDef> material;  // inline `material { ... }`
  std::optional<std::string> named;     // `material NAME`
  FileLoc named_loc = kNoLoc;
  std::optional<ShadingModel> shading;
  std::optional<CullMode> cull;
  std::optional<LineKeys> lines;  // `lines { ... }`: only the keys it sets
};

struct Override {
  bool by_material = false;  // override_material: matched against the glTF material's name
  std::string pattern;
  FileLoc loc = kNoLoc;
  Appearance look;
  bool matched = false;
};

// Reads a material, shading, cull or lines entry into `look`; false for any other key.
bool appearance_key(const ast::Entry& e, EntryReader& r, const std::string& owner, Appearance& look,
                    BuildContext& cx) {
  Values& val = cx.values;
  if (e.key == "material") {
    if (e.block) {
      r.use(e);
      look.material = material_block(e, owner, cx);
    } else if (auto v = r.value(e)) {
      if (auto n = val.name_value(*v, "material")) {
        look.named = *n;
        look.named_loc = v->loc;
      }
    }
    return true;
  }
  if (e.key == "shading") {
    if (auto v = r.value(e)) look.shading = val.choice(*v, kShadingWords);
    return true;
  }
  if (e.key == "cull") {
    if (auto v = r.value(e)) look.cull = val.choice(*v, kCullWords);
    return true;
  }
  if (e.key == "lines") {
    r.use(e);
    look.lines = lines_block(e, cx);
    return true;
  }
  return false;
}

// Applies `look` to object `index` of the scene; a named material becomes a pending reference
// (a later one replaces an earlier one for the same object).
void apply(const Appearance& look, size_t index, std::vector<PendingMaterial>& pending,
           BuildContext& cx) {
  Object& o = cx.scene.objects[index];
  if (look.material) {
    o.front = look.material->front;
    o.back = look.material->back;
    std::erase_if(pending, [&](const PendingMaterial& p) { return p.object == index; });
  }
  if (look.named) {
    std::erase_if(pending, [&](const PendingMaterial& p) { return p.object == index; });
    pending.push_back({index, *look.named, look.named_loc});
  }
  if (look.shading) o.shading = *look.shading;
  if (look.cull) o.cull = *look.cull;
  // Key by key, as an object's own `lines` over the default (resolve_lines).
  if (look.lines) overlay_lines(cx.object_lines[index], *look.lines);
}

// The file named by string value `v`, relative to the scene file that holds it.
std::string resolve_path(const ast::Value& v, BuildContext& cx) {
  const fs::path written(v.text);
  if (written.is_absolute()) return written.string();
  return (fs::path(cx.sources.name(v.loc.file)).parent_path() / written)
      .lexically_normal()
      .string();
}

}  // namespace

bool gltf_name_matches(std::string_view glob, std::string_view name) {
  // Iterative wildcard match: on a mismatch, retry from the last `*` one character later.
  size_t g = 0, n = 0, star = std::string_view::npos, resume = 0;
  while (n < name.size()) {
    if (g < glob.size() && (glob[g] == '?' || glob[g] == name[n])) {
      ++g;
      ++n;
    } else if (g < glob.size() && glob[g] == '*') {
      star = g++;
      resume = n;
    } else if (star != std::string_view::npos) {
      g = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (g < glob.size() && glob[g] == '*') ++g;
  return g == glob.size();
}

void build_gltf(const ast::Entry& block, BuildContext& cx) {
  if (block.malformed || block.values.size() < 2) return;
  Values& val = cx.values;
  const size_t errors_before = cx.diags.error_count();
  std::string name;
  FileLoc name_loc = block.loc;
  if (const std::optional<ast::Value> v = cx.header_value(block, 0)) {
    if (auto n = val.name_value(*v, "gltf")) {
      name = *n;
      name_loc = v->loc;
      cx.claim_name(cx.gltf_names, name, v->loc, "gltf");
    }
  }
  // A duplicate entry would repeat the error for each of its objects' names.
  if (cx.diags.error_count() != errors_before) return;
  std::string path;
  FileLoc path_loc = block.loc;
  if (const std::optional<ast::Value> v = cx.header_value(block, 1)) {
    if (auto p = val.string_value(*v, "gltf")) {
      path = resolve_path(*v, cx);
      path_loc = v->loc;
    }
  }

  io::GltfLoadOptions load;
  GltfImportOptions import;
  import.name_prefix = name;
  Appearance look;
  bool import_lights = true;
  std::vector<Override> overrides;
  const ast::Entry* crease = nullptr;
  const ast::Entry* light_scale = nullptr;
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    if (is_transform(e.key)) {
      transform(e, r, import.placement, cx);
      continue;
    }
    if (appearance_key(e, r, name, look, cx)) continue;
    if (e.key == "override" || e.key == "override_material") {
      Override ov;
      ov.by_material = e.key == "override_material";
      ov.loc = e.loc;
      if (auto v = r.value(e)) {
        if (auto p = val.string_value(*v, e.key)) ov.pattern = *p;
      }
      EntryReader orr(e, cx);
      for (const ast::Entry& oe : orr.entries()) appearance_key(oe, orr, name, ov.look, cx);
      orr.finish();
      overrides.push_back(std::move(ov));
      continue;
    }
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "scene") {
      set(val.string_value(*v, "scene"), load.scene);
      load.scene_loc = v->loc;
    } else if (e.key == "node") {
      set(val.string_value(*v, "node"), load.node);
      load.node_loc = v->loc;
    } else if (e.key == "crease") {
      crease = &e;
      if (auto a = val.angle_deg(*v, "crease")) import.smooth_crease_deg = float(*a);
    } else if (e.key == "lights") {
      set(val.boolean(*v, "lights"), import_lights);
    } else if (e.key == "light_scale") {
      light_scale = &e;
      if (auto s = val.positive(*v, "light_scale")) import.light_intensity_scale = float(*s);
    }
  }
  r.finish();
  if (look.shading) import.shading = *look.shading;
  if (cx.diags.error_count() != errors_before || path.empty()) return;

  std::optional<io::GltfModel> model = io::load_gltf(path, load, path_loc, cx.diags);
  if (!model) return;
  GltfImport imported = import_gltf(*model, import, path_loc, cx.diags);
  const bool any_without_normals =
      std::any_of(model->geometries.begin(), model->geometries.end(),
                  [](const io::GltfGeometry& g) { return g.normals.empty(); });
  if (crease && !any_without_normals) {
    cx.diags.warning(crease->loc,
                     "\"crease\" has no effect: every primitive of this file has its own normals",
                     "crease shapes the normals glint generates for primitives without NORMAL");
  }
  if (light_scale && (!import_lights || model->lights.empty())) {
    cx.diags.warning(light_scale->loc,
                     import_lights ? "\"light_scale\" has no effect: this file has no lights"
                                   : "\"light_scale\" has no effect with `lights off`",
                     "remove it");
  }

  uint64_t triangles = 0;
  for (const Object& o : imported.objects) triangles += o.mesh->triangle_count();
  if (!cx.claim_triangles(block, triangles)) return;

  const size_t first = cx.scene.objects.size();
  std::vector<std::string> object_names;
  std::vector<std::string> material_names;
  for (size_t i = 0; i < imported.objects.size(); ++i) {
    Object& o = imported.objects[i];
    o.loc = name_loc;
    object_names.push_back(o.name);
    const int m = imported.object_material[i];
    material_names.push_back(m >= 0 ? model->materials[size_t(m)].name
                                    : gltf_default_material().name);
    cx.claim_name(cx.object_names, o.name, name_loc, "object");
    cx.scene.objects.push_back(std::move(o));
  }

  std::vector<PendingMaterial> pending;
  for (size_t i = 0; i < imported.objects.size(); ++i) {
    apply(look, first + i, pending, cx);
    for (Override& ov : overrides) {
      const std::string& subject = ov.by_material ? material_names[i] : object_names[i];
      if (!gltf_name_matches(ov.pattern, subject)) continue;
      ov.matched = true;
      apply(ov.look, first + i, pending, cx);
    }
  }
  for (const Override& ov : overrides) {
    if (ov.matched) continue;
    std::vector<std::string>& candidates = ov.by_material ? material_names : object_names;
    const std::string best = suggest(ov.pattern, candidates);
    cx.diags.error(ov.loc,
                   fmt::format("{} \"{}\" matches no {} of gltf \"{}\"",
                               ov.by_material ? "override_material" : "override", ov.pattern,
                               ov.by_material ? "material" : "object", name),
                   !best.empty() ? fmt::format("did you mean \"{}\"?", best)
                   : ov.by_material
                       ? "patterns match whole glTF material names; * matches any run of "
                         "characters, ? one"
                       : fmt::format("patterns match whole object names, such as \"{}\"; * "
                                     "matches any run of characters, ? one",
                                     object_names.empty() ? name + "/NODE/0" : object_names[0]));
  }
  cx.pending.insert(cx.pending.end(), pending.begin(), pending.end());

  // One glTF light (or camera) may hang from several nodes: the second and later uses are
  // told apart by their node, `NAME/LIGHT[7]`, as nodes sharing a name are.
  std::set<std::string> used;
  auto unique_name = [&](const std::string& base, int node) {
    std::string n = name + "/" + base;
    if (!used.insert(n).second) {
      n = fmt::format("{}/{}[{}]", name, base, node);
      used.insert(n);
    }
    return n;
  };
  if (import_lights) {
    for (size_t i = 0; i < imported.lights.size(); ++i) {
      Light& l = imported.lights[i];
      l.name = unique_name(l.name, model->lights[i].node);
      l.loc = name_loc;
      cx.claim_name(cx.light_names, l.name, name_loc, "light");
      cx.scene.lights.push_back(std::move(l));
    }
  }
  used.clear();
  for (size_t i = 0; i < imported.cameras.size(); ++i) {
    cx.gltf_cameras.emplace(unique_name(imported.cameras[i].name, model->cameras[i].node),
                            imported.cameras[i].camera);
  }
}

void resolve_gltf_camera(BuildContext& cx) {
  if (!cx.gltf_camera) return;
  const PendingCamera& p = *cx.gltf_camera;
  auto it = cx.gltf_cameras.find(p.name);
  if (it != cx.gltf_cameras.end()) {
    cx.scene.camera = it->second;
    return;
  }
  std::vector<std::string> names;
  for (const auto& [n, c] : cx.gltf_cameras) names.push_back(n);
  const std::string best = suggest(p.name, names);
  cx.diags.error(p.loc, fmt::format("no glTF camera is named \"{}\"", p.name),
                 !best.empty()   ? fmt::format("did you mean \"{}\"?", best)
                 : names.empty() ? "no gltf entry of this scene has a camera"
                                 : fmt::format("glTF cameras: {}", quoted_list(names)));
}

}  // namespace glint::scene
