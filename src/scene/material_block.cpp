// The `material NAME { ... }` block, the inline `material { ... }` of an object, the `back`
// material inside either, and the resolution of `material NAME` references.
#include <fmt/format.h>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

// Applies the keys of a material (or back material) block to `m`; `back` entries are left
// to the caller.
void material_keys(EntryReader& r, Material& m, Values& val) {
  for (const ast::Entry& e : r.entries()) {
    if (e.key == "back") continue;
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "ambient") set(val.rgb(*v, "ambient"), m.ambient);
    if (e.key == "diffuse") set(val.rgb(*v, "diffuse"), m.diffuse);
    if (e.key == "specular") set(val.rgb(*v, "specular"), m.specular);
    if (e.key == "emission") set(val.rgb(*v, "emission"), m.emission);
    if (e.key == "shininess") set(val.rgb(*v, "shininess"), m.shininess);
  }
}

}  // namespace

MaterialDef material_block(const ast::Entry& block, const std::string& name, BuildContext& cx) {
  MaterialDef def;
  def.loc = block.loc;
  def.front.name = name;
  def.front.loc = block.loc;
  EntryReader r(block, cx);
  material_keys(r, def.front, cx.values);
  for (const ast::Entry& e : r.entries()) {
    if (e.key != "back") continue;
    r.use(e);
    // The back material starts as a copy of the whole front one, whatever the key order.
    Material back = def.front;
    back.loc = e.loc;
    EntryReader back_reader(e, cx);
    material_keys(back_reader, back, cx.values);
    back_reader.finish();
    def.back = back;
    def.back_loc = e.loc;
    cx.back_materials.push_back(e.loc);
  }
  r.finish();
  return def;
}

void build_named_material(const ast::Entry& block, BuildContext& cx) {
  const std::optional<ast::Value> v = cx.header_value(block, 0);
  if (!v) return;
  auto name = cx.values.name_value(*v, "material");
  if (!name) return;
  *name += cx.name_scope;
  MaterialDef def = material_block(block, *name, cx);
  def.loc = v->loc;
  auto [it, inserted] = cx.materials.emplace(*name, def);
  if (!inserted) {
    cx.diags.error(v->loc, fmt::format("duplicate material name \"{}\"", *name));
    cx.diags.note(it->second.loc, "first defined here");
  }
}

void resolve_materials(BuildContext& cx) {
  std::vector<std::string> names;
  for (const auto& [n, def] : cx.materials) names.push_back(n);
  for (const PendingMaterial& p : cx.pending) {
    auto it = cx.materials.end();
    for (const std::string& n : scoped_candidates(p.name, p.scope)) {
      if (it == cx.materials.end()) it = cx.materials.find(n);
    }
    if (it == cx.materials.end()) {
      std::string best = suggest(p.name, names);
      cx.diags.error(p.loc, fmt::format("unknown material \"{}\"", p.name),
                     !best.empty()   ? fmt::format("did you mean \"{}\"?", best)
                     : names.empty() ? "define it with `material NAME { ... }`"
                                     : fmt::format("defined materials: {}", quoted_list(names)));
      continue;
    }
    Object& o = cx.scene.objects[p.object];
    o.front = it->second.front;
    o.back = it->second.back;
  }
}

void report_unused_back_materials(BuildContext& cx) {
  if (cx.scene.light_model.two_sided) return;
  for (const FileLoc& loc : cx.back_materials) {
    cx.diags.warning(loc, "the back material has no effect: the light model is one-sided",
                     "add `lighting { two_sided on }`, or remove the back material");
  }
}

}  // namespace glint::scene
