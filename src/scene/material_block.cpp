// The `material NAME { ... }` block, the inline `material { ... }` of an object, the `back`
// material inside either, and the resolution of `material NAME` references.
#include <fmt/format.h>

#include <algorithm>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

// Most cel bands or thresholds: a ramp is a handful of tones; more is a smooth ramp.
constexpr int kMaxCelBands = 256;
constexpr size_t kMaxCelThresholds = 256;

bool is_gooch_lecture(std::string_view key) {
  return key == "warm" || key == "cool";
}
bool is_gooch_paper(std::string_view key) {
  return key == "k_blue" || key == "k_yellow" || key == "alpha" || key == "beta";
}
bool is_cel(std::string_view key) {
  return key == "bands" || key == "thresholds" || key == "palette";
}

// `thresholds [T ...]`: numbers in [0, 1], strictly ascending.
std::optional<std::vector<float>> thresholds(const ast::Value& v, Values& val) {
  if (v.kind != ast::ValueKind::vector || v.elements.empty()) {
    val.type_error(v, "thresholds", "a vector of numbers", "e.g. thresholds [0.3 0.7]");
    return std::nullopt;
  }
  if (v.elements.size() > kMaxCelThresholds) {
    val.diags().error(v.loc,
                      fmt::format("\"thresholds\" has more than {} entries", kMaxCelThresholds));
    return std::nullopt;
  }
  std::vector<float> out;
  double last = 0.0;  // as written, for the message
  for (const ast::Value& el : v.elements) {
    auto t = val.number_in(el, "thresholds", 0.0, 1.0);
    if (!t) return std::nullopt;
    if (!out.empty() && float(*t) <= out.back()) {
      val.diags().error(
          el.loc,
          fmt::format("\"thresholds\" must ascend: {} follows {}", fmt_num(*t), fmt_num(last)),
          "list the thresholds from dark to light, each above the one before");
      return std::nullopt;
    }
    out.push_back(float(*t));
    last = *t;
  }
  return out;
}

// `palette [[R G B] ...]`: one colour per cel band.
std::optional<std::vector<vec3>> palette(const ast::Value& v, Values& val) {
  if (v.kind != ast::ValueKind::vector || v.elements.empty()) {
    val.type_error(v, "palette", "a vector of [R G B] colours",
                   "e.g. palette [[0.1 0.1 0.3] [0.8 0.8 0.9]]");
    return std::nullopt;
  }
  if (v.elements.size() > kMaxCelThresholds + 1) {
    val.diags().error(v.loc,
                      fmt::format("\"palette\" has more than {} entries", kMaxCelThresholds + 1));
    return std::nullopt;
  }
  std::vector<vec3> out;
  for (const ast::Value& el : v.elements) {
    auto c = val.rgb(el, "palette");
    if (!c) return std::nullopt;
    out.push_back(*c);
  }
  return out;
}

// Applies the keys of a material (or back material) block to `m`; `back` entries are left
// to the caller. Keys read by one shading model only are added to `model_keys`.
void material_keys(EntryReader& r, Material& m, Values& val, std::vector<ModelKey>& model_keys) {
  const ast::Entry *lecture = nullptr, *paper = nullptr, *warm = nullptr, *cool = nullptr;
  const ast::Entry *bands = nullptr, *thresh = nullptr, *pal = nullptr;
  std::optional<std::vector<float>> new_thresholds;
  std::optional<std::vector<vec3>> new_palette;
  std::optional<int> new_bands;
  std::optional<vec3> warm_c, cool_c;
  for (const ast::Entry& e : r.entries()) {
    if (e.key == "back") continue;
    auto v = r.value(e);
    if (!v) continue;
    if (is_gooch_lecture(e.key) || is_gooch_paper(e.key))
      model_keys.push_back({e.key, e.loc, ShadingModel::gooch});
    if (is_cel(e.key)) model_keys.push_back({e.key, e.loc, ShadingModel::cel});
    if (e.key == "ambient") set(val.rgb(*v, "ambient"), m.ambient);
    if (e.key == "diffuse") set(val.rgb(*v, "diffuse"), m.diffuse);
    if (e.key == "specular") set(val.rgb(*v, "specular"), m.specular);
    if (e.key == "emission") set(val.rgb(*v, "emission"), m.emission);
    if (e.key == "shininess") set(val.rgb(*v, "shininess"), m.shininess);
    if (e.key == "warm") warm = &e, warm_c = val.rgb(*v, "warm");
    if (e.key == "cool") cool = &e, cool_c = val.rgb(*v, "cool");
    if (is_gooch_lecture(e.key) && !lecture) lecture = &e;
    if (is_gooch_paper(e.key) && !paper) paper = &e;
    auto unit = [&](float& out) {
      if (auto x = val.number_in(*v, e.key, 0.0, 1.0)) out = float(*x);
    };
    if (e.key == "k_blue") unit(m.gooch_paper.blue);
    if (e.key == "k_yellow") unit(m.gooch_paper.yellow);
    if (e.key == "alpha") unit(m.gooch_paper.alpha);
    if (e.key == "beta") unit(m.gooch_paper.beta);
    if (e.key == "bands") bands = &e, new_bands = val.integer(*v, "bands", 1, kMaxCelBands);
    if (e.key == "thresholds") thresh = &e, new_thresholds = thresholds(*v, val);
    if (e.key == "palette") pal = &e, new_palette = palette(*v, val);
  }
  Diagnostics& diags = val.diags();
  if (lecture && paper) {
    diags.error(
        paper->loc,
        fmt::format("\"{}\" and \"{}\" are two forms of the Gooch tones", paper->key, lecture->key),
        "give warm and cool (the lecture's form), or k_blue, k_yellow, alpha and beta "
        "(the paper's form)");
  } else if (lecture && (!warm || !cool)) {
    const ast::Entry* given = warm ? warm : cool;
    diags.error(given->loc,
                fmt::format("\"{}\" needs \"{}\": the lecture's form gives both tones", given->key,
                            warm ? "cool" : "warm"),
                "add the other tone, or use the paper's form (k_blue, k_yellow, alpha, beta)");
  } else if (warm_c && cool_c) {
    m.gooch = GoochTones{*cool_c, *warm_c};
  } else if (paper) {
    m.gooch.reset();  // a back material's paper form replaces the front's tones
  }
  if (bands && (thresh || pal)) {
    const ast::Entry* other = thresh ? thresh : pal;
    diags.error(other->loc,
                fmt::format("\"{}\" and \"bands\" are two forms of the cel ramp", other->key),
                "give bands N (equal bands of the diffuse colour), or thresholds with a palette");
  } else if (thresh && !pal) {
    diags.error(thresh->loc, "\"thresholds\" needs a \"palette\": one colour per band",
                "add palette [[R G B] ...] with one more colour than thresholds");
  } else if (pal && !thresh) {
    diags.error(pal->loc, "\"palette\" needs \"thresholds\": where each band begins",
                "add thresholds [...] with one fewer entry than the palette");
  } else if (new_thresholds && new_palette) {
    if (new_palette->size() != new_thresholds->size() + 1) {
      diags.error(
          pal->loc,
          fmt::format("\"palette\" has {} colours; {} thresholds make {} bands",
                      new_palette->size(), new_thresholds->size(), new_thresholds->size() + 1),
          "give one more colour than thresholds");
    } else {
      m.cel.thresholds = std::move(*new_thresholds);
      m.cel.palette = std::move(*new_palette);
    }
  } else if (new_bands) {
    m.cel = CelRamp{*new_bands, {}, {}};
  }
}

}  // namespace

MaterialDef material_block(const ast::Entry& block, const std::string& name, BuildContext& cx) {
  MaterialDef def;
  def.loc = block.loc;
  def.front.name = name;
  def.front.loc = block.loc;
  EntryReader r(block, cx);
  material_keys(r, def.front, cx.values, def.model_keys);
  for (const ast::Entry& e : r.entries()) {
    if (e.key != "back") continue;
    r.use(e);
    // The back material starts as a copy of the whole front one, whatever the key order.
    Material back = def.front;
    back.loc = e.loc;
    EntryReader back_reader(e, cx);
    material_keys(back_reader, back, cx.values, def.model_keys);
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

void report_model_keys(const MaterialDef& def, std::span<const ShadingModel> shadings,
                       std::string_view users, BuildContext& cx) {
  for (const ModelKey& k : def.model_keys) {
    if (std::find(shadings.begin(), shadings.end(), k.model) != shadings.end()) continue;
    const std::string_view model = word_of(kShadingWords, k.model);
    cx.diags.warning(
        k.loc,
        fmt::format("\"{}\" has no effect: only shading {} reads it, and {}", k.key, model, users),
        fmt::format("shade the object with `shading {}`, or remove the key", model));
  }
}

void resolve_materials(BuildContext& cx) {
  std::map<std::string, std::vector<ShadingModel>> used;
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
    used[it->first].push_back(o.shading);  // the scoped name: `tile` may mean `tile[1]`
  }
  for (const auto& [name, shadings] : used) {
    report_model_keys(cx.materials.at(name), shadings,
                      fmt::format("no object with material \"{}\" is shaded so", name), cx);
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
