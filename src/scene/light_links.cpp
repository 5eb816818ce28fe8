// Light linking: `lights [key fill]` in an object names the lights that light it (SPEC.md 8,
// "Appearance"). Names are resolved once every light is known, so a light may be defined
// after the objects it lights; inside a repetition a name means that repetition's own light
// first (scoped_candidates).
#include <fmt/format.h>

#include <algorithm>

#include "scene/blocks.h"

namespace glint::scene {

void read_light_links(const ast::Value& v, size_t object, BuildContext& cx) {
  if (v.kind != ast::ValueKind::vector) {
    cx.values.type_error(v, "lights", "a list of light names in brackets",
                         "write lights [key fill], or lights [] for none");
    return;
  }
  PendingLights p{object, {}, cx.name_scope};
  bool ok = true;
  for (const ast::Value& el : v.elements) {
    auto name = cx.values.name_value(el, "light");
    if (!name) {
      ok = false;
      continue;
    }
    for (const auto& [seen, loc] : p.names) {
      if (seen == *name) {
        cx.diags.error(el.loc, fmt::format("light \"{}\" is listed twice", *name));
        cx.diags.note(loc, "first listed here");
        ok = false;
      }
    }
    p.names.emplace_back(*name, el.loc);
  }
  if (ok) cx.pending_lights.push_back(std::move(p));
}

void resolve_light_links(BuildContext& cx) {
  std::vector<std::string> names;
  for (const Light& l : cx.scene.lights) names.push_back(l.name);
  for (const PendingLights& p : cx.pending_lights) {
    std::vector<uint32_t> indices;
    for (const auto& [name, loc] : p.names) {
      std::optional<uint32_t> found;
      for (const std::string& n : scoped_candidates(name, p.scope)) {
        auto it = std::find(names.begin(), names.end(), n);
        if (!found && it != names.end()) found = uint32_t(it - names.begin());
      }
      if (!found) {
        const std::string best = suggest(name, names);
        cx.diags.error(loc, fmt::format("unknown light \"{}\"", name),
                       !best.empty()   ? fmt::format("did you mean \"{}\"?", best)
                       : names.empty() ? std::string("the scene defines no lights")
                                       : fmt::format("defined lights: {}", quoted_list(names)));
        continue;
      }
      indices.push_back(*found);
    }
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    cx.scene.objects[p.object].lights = std::move(indices);
  }
}

}  // namespace glint::scene
