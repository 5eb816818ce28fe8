#include "glint/scene/build.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <string_view>
#include <system_error>

#include "glint/core/error.h"
#include "glint/geom/primitives.h"
#include "glint/io/image_writer.h"
#include "glint/parse/parser.h"
#include "glint/scene/expression.h"

namespace glint::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Two directions closer than this (|cross| of unit vectors) count as parallel.
constexpr float kParallelEpsilon = 1e-6f;
// An angle within this many degrees of 180 counts as "exactly 180" (so that 3.14159265rad
// means "no cone" too).
constexpr double kCutoff180Tolerance = 1e-6;

using ast::Entry;
using ast::Value;
using ast::ValueKind;

std::string describe(const Value& v) {
  switch (v.kind) {
    case ValueKind::number:
      return "number " + (v.text.empty() ? fmt::format("{}", v.number) : v.text);
    case ValueKind::string:
      return "string \"" + v.text + "\"";
    case ValueKind::identifier:
      return "identifier " + v.text;
    case ValueKind::vector:
      return fmt::format("a vector of {}", v.elements.size());
    case ValueKind::param_ref:
      return "$" + v.text;
  }
  return "value";
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

std::string fmt_num(double d) {
  return fmt::format("{}", d);
}

std::optional<float> to_float(std::optional<double> d) {
  if (!d) return std::nullopt;
  return float(*d);
}

struct ParamDef {
  Value value;  // resolved (no $refs left)
  FileLoc loc;  // of the name in the definition
};

struct MaterialDef {
  Material front;
  std::optional<Material> back;
  FileLoc loc;
};

struct PendingMaterial {
  size_t object;
  std::string name;
  FileLoc loc;
};

// A parameter's value as the user would write it (for image metadata): 32, [0.1 0.2 0.3],
// "a.png", phong. Numbers print in the shortest form that reads back to the same double.
std::string value_text(const ast::Value& v) {
  switch (v.kind) {
    case ValueKind::number: {
      std::string t = fmt::format("{}", v.number);
      if (v.unit == ast::Unit::deg) t += "deg";
      if (v.unit == ast::Unit::rad) t += "rad";
      return t;
    }
    case ValueKind::string:
      return fmt::format("\"{}\"", v.text);
    case ValueKind::identifier:
      return v.text;
    case ValueKind::param_ref:
      return fmt::format("${}", v.text);
    case ValueKind::vector: {
      std::vector<std::string> parts;
      for (const ast::Value& e : v.elements) parts.push_back(value_text(e));
      return fmt::format("[{}]", fmt::join(parts, " "));
    }
  }
  return {};
}

class Builder {
 public:
  Builder(const ast::Document& doc, const LoadOptions& options, SourceManager& sources,
          Diagnostics& diags)
      : m_doc(doc), m_options(options), m_sources(sources), m_diags(diags) {}

  std::optional<Scene> run() {
    m_scene.source_path = m_doc.file < m_sources.file_count() ? m_sources.name(m_doc.file) : "";
    collect_param_names();
    parse_overrides();
    for (const Entry& e : m_doc.root.entries) top_level(e);
    resolve_materials();
    for (const auto& [name, def] : m_params) m_scene.params[name] = value_text(def.value);
    if (m_diags.has_errors()) return std::nullopt;
    return std::move(m_scene);
  }

 private:
  // ---- parameters ------------------------------------------------------------------------

  void collect_param_names() {
    for (const Entry& e : m_doc.root.entries) {
      if (e.key == "param" && !e.values.empty()) {
        m_declared_params.emplace(e.values[0].text, e.values[0].loc);
      }
    }
  }

  std::vector<std::string> declared_names() const {
    std::vector<std::string> names;
    for (const auto& [n, loc] : m_declared_params) names.push_back(n);
    return names;
  }

  void parse_overrides() {
    for (const ParamOverride& o : m_options.overrides) {
      uint32_t file = m_sources.add("<--set>", o.name + "=" + o.value_text);
      FileLoc name_loc{file, 1, 1, uint32_t(std::max<size_t>(o.name.size(), 1))};
      if (!m_declared_params.count(o.name)) {
        std::string best = closest_match(o.name, declared_names());
        std::string hint =
            !best.empty() ? fmt::format("did you mean \"{}\"?", best)
            : m_declared_params.empty()
                ? std::string("the scene defines no parameters")
                : fmt::format("the scene's parameters are: {}", quoted_list(declared_names()));
        m_diags.error(name_loc, fmt::format("--set names no parameter \"{}\"", o.name), hint);
        continue;
      }
      if (m_overrides.count(o.name)) {
        m_diags.error(name_loc, fmt::format("parameter \"{}\" is set twice", o.name));
        m_diags.note(m_overrides[o.name].loc, "first set here");
        continue;
      }
      std::optional<Value> v = parse::parse_value(file, o.name.size() + 1, m_sources, m_diags);
      if (!v) continue;
      m_overrides[o.name] = ParamDef{std::move(*v), name_loc};
    }
  }

  void define_param(const Entry& e) {
    if (e.malformed || e.values.size() != 2) return;
    const Value& name = e.values[0];
    if (auto it = m_params.find(name.text); it != m_params.end()) {
      m_diags.error(name.loc, fmt::format("duplicate parameter \"{}\"", name.text));
      m_diags.note(it->second.loc, "first defined here");
      return;
    }
    Value v;
    if (auto o = m_overrides.find(name.text); o != m_overrides.end()) {
      v = o->second.value;
    } else {
      v = e.values[1];
    }
    if (v.kind == ValueKind::vector && v.elements.empty()) {
      m_diags.error(v.loc, "a parameter cannot be an empty vector");
      return;
    }
    if (!substitute(v)) {
      // Define it anyway so that its uses do not report "undefined" as well.
    }
    m_params.emplace(name.text, ParamDef{std::move(v), name.loc});
  }

  // Replaces every $ref in `v` by its parameter's value. False after an error.
  bool substitute(Value& v) {
    if (v.kind == ValueKind::param_ref) {
      auto it = m_params.find(v.text);
      if (it == m_params.end()) {
        if (auto d = m_declared_params.find(v.text); d != m_declared_params.end()) {
          m_diags.error(v.loc,
                        fmt::format("parameter \"{}\" is used before its definition", v.text),
                        "move the param line above its first use");
          m_diags.note(d->second, "defined here");
        } else {
          std::string best = closest_match(v.text, declared_names());
          m_diags.error(v.loc, fmt::format("undefined parameter \"${}\"", v.text),
                        best.empty() ? "define it with `param " + v.text + " = VALUE`"
                                     : fmt::format("did you mean \"${}\"?", best));
        }
        return false;
      }
      FileLoc use = v.loc;
      v = it->second.value;
      v.loc = use;  // errors about the value point at the use
      return true;
    }
    bool ok = true;
    for (Value& el : v.elements) ok = substitute(el) && ok;
    return ok;
  }

  // The value of entry `e`'s i-th slot with parameters substituted, or nullopt after an error.
  std::optional<Value> value(const Entry& e, size_t i) {
    if (e.malformed || i >= e.values.size()) return std::nullopt;
    Value v = e.values[i];
    if (!substitute(v)) return std::nullopt;
    return v;
  }

  // ---- typed values ------------------------------------------------------------------------

  void type_error(const Value& v, std::string_view key, std::string_view expected,
                  std::string hint = {}) {
    m_diags.error(v.loc, fmt::format("\"{}\" expects {}, found {}", key, expected, describe(v)),
                  std::move(hint));
  }

  std::optional<double> number(const Value& v, std::string_view key) {
    if (v.kind != ValueKind::number) {
      type_error(v, key, "a number",
                 v.kind == ValueKind::vector ? "this key takes a single number" : "");
      return std::nullopt;
    }
    if (v.unit != ast::Unit::none) {
      m_diags.error(v.loc, fmt::format("\"{}\" takes a plain number, not an angle", key),
                    "remove the unit suffix");
      return std::nullopt;
    }
    if (!fits_float(v, key)) return std::nullopt;
    return v.number;
  }

  // The scene is float (as GL is): a number beyond float's range would become infinity.
  bool fits_float(const Value& v, std::string_view key) {
    if (std::abs(v.number) <= double(std::numeric_limits<float>::max())) return true;
    m_diags.error(v.loc, fmt::format("\"{}\" is too large for a float: {}", key, fmt_num(v.number)),
                  "numbers must lie within ±3.4e38");
    return false;
  }

  std::optional<double> number_in(const Value& v, std::string_view key, double lo, double hi) {
    auto n = number(v, key);
    if (!n) return std::nullopt;
    if (*n < lo || *n > hi) {
      m_diags.error(v.loc, fmt::format("\"{}\" must be in [{}, {}], found {}", key, fmt_num(lo),
                                       fmt_num(hi), v.text.empty() ? fmt_num(*n) : v.text));
      return std::nullopt;
    }
    return n;
  }

  std::optional<double> positive(const Value& v, std::string_view key) {
    auto n = number(v, key);
    if (!n) return std::nullopt;
    if (!(*n > 0.0)) {
      m_diags.error(v.loc, fmt::format("\"{}\" must be greater than 0, found {}", key,
                                       v.text.empty() ? fmt_num(*n) : v.text));
      return std::nullopt;
    }
    return n;
  }

  std::optional<int> integer(const Value& v, std::string_view key, int lo, int hi) {
    if (v.kind != ValueKind::number || !v.is_integer) {
      type_error(v, key, "an integer");
      return std::nullopt;
    }
    if (v.number < lo || v.number > hi) {
      m_diags.error(v.loc, fmt::format("\"{}\" must be between {} and {}, found {}", key, lo, hi,
                                       v.text.empty() ? fmt_num(v.number) : v.text));
      return std::nullopt;
    }
    return int(v.number);
  }

  // An angle in degrees; a number without deg/rad is an error (45 could be either).
  std::optional<double> angle_deg(const Value& v, std::string_view key) {
    if (v.kind != ValueKind::number) {
      type_error(v, key, "an angle");
      return std::nullopt;
    }
    if (v.unit == ast::Unit::none) {
      std::string t = v.text.empty() ? fmt_num(v.number) : v.text;
      m_diags.error(v.loc, fmt::format("angle without a unit: \"{}\" needs deg or rad", key),
                    fmt::format("write {}deg for degrees (or {}rad for radians)", t, t));
      return std::nullopt;
    }
    if (!fits_float(v, key)) return std::nullopt;
    return v.unit == ast::Unit::deg ? v.number : v.number * (180.0 / kPi);
  }

  std::optional<vec3> vector3(const Value& v, std::string_view key, bool scalar_ok,
                              std::string_view what = "[X Y Z]") {
    if (scalar_ok && v.kind == ValueKind::number) {
      auto n = number(v, key);
      if (!n) return std::nullopt;
      return vec3(float(*n));
    }
    if (v.kind != ValueKind::vector) {
      type_error(v, key, scalar_ok ? fmt::format("a number or {}", what) : std::string(what));
      return std::nullopt;
    }
    if (v.elements.size() != 3) {
      m_diags.error(v.loc,
                    fmt::format("\"{}\" expects 3 numbers, found {}", key, v.elements.size()),
                    fmt::format("write {}", what));
      return std::nullopt;
    }
    vec3 out;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      auto n = number(v.elements[size_t(i)], key);
      if (n) {
        out[i] = float(*n);
      } else {
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    return out;
  }

  // A colour or coefficient triple: a number means [x x x]; every component >= 0.
  std::optional<vec3> rgb(const Value& v, std::string_view key) {
    auto c = vector3(v, key, true, "[R G B]");
    if (!c) return std::nullopt;
    for (int i = 0; i < 3; ++i) {
      if ((*c)[i] < 0.0f) {
        const Value& at = v.kind == ValueKind::vector ? v.elements[size_t(i)] : v;
        m_diags.error(at.loc, fmt::format("\"{}\" must not be negative, found {}", key,
                                          at.text.empty() ? fmt_num((*c)[i]) : at.text));
        return std::nullopt;
      }
    }
    return c;
  }

  std::optional<vec3> nonzero_direction(const Value& v, std::string_view key) {
    auto d = vector3(v, key, false);
    if (!d) return std::nullopt;
    if (glm::length(*d) == 0.0f) {
      m_diags.error(v.loc, fmt::format("\"{}\" must not be the zero vector", key));
      return std::nullopt;
    }
    return d;
  }

  std::optional<std::string> string_value(const Value& v, std::string_view key) {
    if (v.kind != ValueKind::string) {
      type_error(v, key, "a string in quotes");
      return std::nullopt;
    }
    return v.text;
  }

  // A name: identifier or string.
  std::optional<std::string> name_value(const Value& v, std::string_view what) {
    if (v.kind != ValueKind::identifier && v.kind != ValueKind::string) {
      m_diags.error(v.loc, fmt::format("{} name expected, found {}", what, describe(v)));
      return std::nullopt;
    }
    if (v.text.empty()) {
      m_diags.error(v.loc, fmt::format("{} name must not be empty", what));
      return std::nullopt;
    }
    return v.text;
  }

  // One of a fixed set of words; `what` names the set in the message ("shading model").
  std::optional<size_t> choice(const Value& v, std::string_view key, std::string_view what,
                               const std::vector<std::string>& words) {
    if (v.kind != ValueKind::identifier) {
      type_error(v, key, fmt::format("one of {}", quoted_list(words)));
      return std::nullopt;
    }
    for (size_t i = 0; i < words.size(); ++i) {
      if (words[i] == v.text) return i;
    }
    std::string best = closest_match(v.text, words);
    m_diags.error(v.loc, fmt::format("unknown {} \"{}\"", what, v.text),
                  best.empty() ? fmt::format("expected one of: {}", quoted_list(words))
                               : fmt::format("did you mean \"{}\"?", best));
    return std::nullopt;
  }

  std::optional<bool> boolean(const Value& v, std::string_view key) {
    if (v.kind == ValueKind::identifier) {
      if (v.text == "on" || v.text == "true") return true;
      if (v.text == "off" || v.text == "false") return false;
    }
    type_error(v, key, "on or off", "write on, off, true or false");
    return std::nullopt;
  }

  template <typename T>
  void set(std::optional<T> v, T& out) {
    if (v) out = *v;
  }

  // ---- top level ---------------------------------------------------------------------------

  void top_level(const Entry& e) {
    if (e.key == "param") {
      define_param(e);
    } else if (e.key == "image") {
      image(e);
    } else if (e.key == "camera") {
      camera(e);
    } else if (e.key == "ambient") {
      if (auto v = value(e, 0)) set(rgb(*v, "ambient"), m_scene.light_model.ambient);
    } else if (e.key == "lighting") {
      lighting(e);
    } else if (e.key == "light") {
      light(e);
    } else if (e.key == "material") {
      named_material(e);
    } else if (e.key == "object") {
      object(e);
    } else if (e.key == "output") {
      output(e);
    } else {
      // The parser's schema and this switch list the same keys; a new key must reach both.
      m_diags.error(e.loc, fmt::format("internal: key \"{}\" has no builder", e.key));
    }
  }

  const std::vector<Entry>& entries(const Entry& e) {
    static const std::vector<Entry> kNone;
    return e.block ? e.block->entries : kNone;
  }

  void image(const Entry& block) {
    ImageSettings& im = m_scene.image;
    for (const Entry& e : entries(block)) {
      if (e.key == "size") {
        auto w = value(e, 0);
        auto h = value(e, 1);
        if (w) set(integer(*w, "size", 1, kMaxImageSize), im.width);
        if (h) set(integer(*h, "size", 1, kMaxImageSize), im.height);
      } else if (e.key == "samples") {
        if (auto v = value(e, 0)) {
          auto n = integer(*v, "samples", 1, 16);
          if (n && *n != 1 && *n != 4 && *n != 16) {
            m_diags.error(v->loc, fmt::format("\"samples\" must be 1, 4 or 16, found {}", *n));
          } else {
            set(n, im.samples);
          }
        }
      } else if (e.key == "background") {
        if (auto v = value(e, 0)) set(rgb(*v, "background"), im.background);
      }
    }
    const uint64_t samples = uint64_t(im.width) * uint64_t(im.height) * uint64_t(im.samples);
    if (samples > kMaxFrameSamples)
      m_diags.error(block.loc,
                    fmt::format("the image needs {}x{}x{} = {} samples; the limit is {} "
                                "(8 bytes each for visibility alone)",
                                im.width, im.height, im.samples, samples, kMaxFrameSamples),
                    "lower the size or the samples per pixel");
  }

  // False (with an error at `at`) when a procedural mesh of `triangles` is over the budget.
  bool mesh_budget(const Value& at, std::string_view key, uint64_t triangles) {
    if (triangles <= kMaxMeshTriangles) return true;
    m_diags.error(at.loc,
                  fmt::format("\"{}\" would make {} triangles; one mesh may have at most {}", key,
                              triangles, kMaxMeshTriangles),
                  "use a coarser tessellation");
    return false;
  }

  void camera(const Entry& block) {
    Camera& c = m_scene.camera;
    const Entry* fov = nullptr;
    const Entry* height = nullptr;
    FileLoc near_loc = block.loc, far_loc = block.loc, up_loc = block.loc, look_loc = block.loc;
    bool far_given = false;
    bool planes_ok = true;
    bool ok = true;
    auto track = [&](auto opt, auto& out) {
      if (opt) {
        out = *opt;
      } else {
        ok = false;
      }
    };
    for (const Entry& e : entries(block)) {
      auto v = value(e, 0);
      if (!v) {
        ok = false;
        continue;
      }
      if (e.key == "projection") {
        auto i = choice(*v, "projection", "projection", {"perspective", "orthographic"});
        if (i) c.projection = *i == 0 ? Projection::perspective : Projection::orthographic;
      } else if (e.key == "position") {
        track(vector3(*v, "position", false), c.position);
      } else if (e.key == "look_at") {
        look_loc = v->loc;
        track(vector3(*v, "look_at", false), c.look_at);
      } else if (e.key == "up") {
        up_loc = v->loc;
        track(nonzero_direction(*v, "up"), c.up);
      } else if (e.key == "fov") {
        fov = &e;
        auto a = angle_deg(*v, "fov");
        if (a && !(*a > 0.0 && *a < 180.0)) {
          m_diags.error(v->loc, fmt::format("\"fov\" must be between 0deg and 180deg "
                                            "(exclusive), found {}",
                                            v->text));
        } else if (a) {
          c.fov_y_deg = float(*a);
        }
      } else if (e.key == "height") {
        height = &e;
        set(to_float(positive(*v, "height")), c.ortho_height);
      } else if (e.key == "near") {
        near_loc = v->loc;
        auto n = positive(*v, "near");
        if (n) {
          c.near_plane = float(*n);
        } else {
          planes_ok = false;
        }
      } else if (e.key == "far") {
        far_loc = v->loc;
        far_given = true;
        auto f = to_float(number(*v, "far"));
        if (f) {
          c.far_plane = *f;
        } else {
          planes_ok = false;
        }
      }
    }
    if (fov && c.projection == Projection::orthographic) {
      m_diags.error(fov->loc, "\"fov\" applies to perspective cameras; this one is orthographic",
                    "an orthographic camera takes height (the view height in world units)");
    }
    if (height && c.projection == Projection::perspective) {
      m_diags.error(height->loc,
                    "\"height\" applies to orthographic cameras; this one is perspective",
                    "add `projection orthographic`, or use fov for a perspective camera");
    }
    if (planes_ok && !(c.far_plane > c.near_plane)) {
      m_diags.error(far_given ? far_loc : near_loc,
                    fmt::format("\"far\" ({}) must be greater than \"near\" ({})",
                                fmt_num(c.far_plane), fmt_num(c.near_plane)),
                    far_given ? "" : "far defaults to 100");
    }
    if (!ok) return;
    vec3 view = c.look_at - c.position;
    if (glm::length(view) == 0.0f) {
      m_diags.error(look_loc, "the camera's look_at equals its position",
                    "the view direction is look_at - position");
      return;
    }
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) < kParallelEpsilon) {
      m_diags.error(up_loc, "the camera's up vector is parallel to its view direction",
                    "choose an up vector that is not along look_at - position");
    }
  }

  void lighting(const Entry& block) {
    LightModel& lm = m_scene.light_model;
    for (const Entry& e : entries(block)) {
      auto v = value(e, 0);
      if (!v) continue;
      if (e.key == "two_sided") set(boolean(*v, e.key), lm.two_sided);
      if (e.key == "local_viewer") set(boolean(*v, e.key), lm.local_viewer);
      if (e.key == "clamp") set(boolean(*v, e.key), lm.clamp);
    }
  }

  // ---- lights ------------------------------------------------------------------------------

  void light(const Entry& block) {
    if (block.malformed || block.values.size() != 2) return;
    Light l;
    l.loc = block.loc;
    auto name_v = value(block, 0);
    auto type_v = value(block, 1);
    std::optional<std::string> name = name_v ? name_value(*name_v, "light") : std::nullopt;
    std::optional<size_t> type =
        type_v ? choice(*type_v, "light", "light type", {"point", "directional", "spot"})
               : std::nullopt;
    if (name) {
      l.name = *name;
      auto [it, inserted] = m_light_names.emplace(*name, name_v->loc);
      if (!inserted) {
        m_diags.error(name_v->loc, fmt::format("duplicate light name \"{}\"", *name));
        m_diags.note(it->second, "first defined here");
      }
    }
    if (!type) return;
    const size_t type_index = type.value();
    l.type = type_index == 0   ? LightType::point
             : type_index == 1 ? LightType::directional
                               : LightType::spot;
    const char* type_name = type_index == 0 ? "point" : type_index == 1 ? "directional" : "spot";
    l.cutoff_deg = l.type == LightType::spot ? 45.0f : kNoSpotCutoffDeg;
    bool has_position = false, has_direction = false;
    for (const Entry& e : entries(block)) {
      bool positional = l.type != LightType::directional;
      auto only_for = [&](bool allowed, const char* types, const char* why) {
        if (allowed) return true;
        m_diags.error(e.loc, fmt::format("\"{}\" is not allowed on {} lights", e.key, type_name),
                      fmt::format("\"{}\" applies to {} lights{}", e.key, types, why));
        return false;
      };
      if (e.key == "position") {
        has_position = true;
        if (!only_for(positional, "point and spot", "; a directional light has only a direction"))
          continue;
      } else if (e.key == "direction") {
        has_direction = true;
        if (!only_for(l.type != LightType::point, "directional and spot",
                      "; a point light shines in all directions"))
          continue;
      } else if (e.key == "attenuation") {
        if (!only_for(positional, "point and spot",
                      ": a directional light is infinitely far away, so it has no distance to "
                      "attenuate by"))
          continue;
      } else if (e.key == "cutoff" || e.key == "exponent") {
        if (!only_for(l.type == LightType::spot, "spot", "")) continue;
      }
      auto v = value(e, 0);
      if (!v) continue;
      if (e.key == "position") {
        set(vector3(*v, "position", false), l.position);
      } else if (e.key == "direction") {
        auto d = nonzero_direction(*v, "direction");
        if (d) l.direction = glm::normalize(*d);
      } else if (e.key == "ambient") {
        set(rgb(*v, "ambient"), l.ambient);
      } else if (e.key == "diffuse") {
        set(rgb(*v, "diffuse"), l.diffuse);
      } else if (e.key == "specular") {
        set(rgb(*v, "specular"), l.specular);
      } else if (e.key == "attenuation") {
        auto a = vector3(*v, "attenuation", false, "[CONSTANT LINEAR QUADRATIC]");
        if (!a) continue;
        bool ok = true;
        for (int i = 0; i < 3 && ok; ++i) {
          if ((*a)[i] < 0.0f) {
            const Value& at = v->elements[size_t(i)];
            m_diags.error(at.loc, fmt::format("attenuation coefficients must not be negative, "
                                              "found {}",
                                              at.text));
            ok = false;
          }
        }
        if (ok && *a == vec3(0.0f)) {
          m_diags.error(v->loc, "attenuation [0 0 0] divides by zero",
                        "at least one coefficient must be positive; [1 0 0] means none");
          ok = false;
        }
        if (ok) {
          l.constant_attenuation = (*a)[0];
          l.linear_attenuation = (*a)[1];
          l.quadratic_attenuation = (*a)[2];
        }
      } else if (e.key == "cutoff") {
        auto a = angle_deg(*v, "cutoff");
        if (!a) continue;
        if (std::abs(*a - 180.0) < kCutoff180Tolerance) {
          l.cutoff_deg = kNoSpotCutoffDeg;
        } else if (*a < 0.0 || *a > 90.0) {
          m_diags.error(v->loc,
                        fmt::format("\"cutoff\" must be in [0deg, 90deg] or exactly "
                                    "180deg, found {}",
                                    v->text),
                        "the cutoff is the half-angle of the cone; 180deg means no cone");
        } else {
          l.cutoff_deg = float(*a);
        }
      } else if (e.key == "exponent") {
        set(to_float(number_in(*v, "exponent", 0.0, 128.0)), l.exponent);
      }
    }
    if (l.type != LightType::directional && !has_position) {
      m_diags.error(block.loc, fmt::format("{} light \"{}\" has no position", type_name, l.name),
                    "add position [X Y Z] (world space)");
    }
    if (l.type != LightType::point && !has_direction) {
      m_diags.error(block.loc, fmt::format("{} light \"{}\" has no direction", type_name, l.name),
                    l.type == LightType::spot
                        ? "add direction [X Y Z]: the axis of the cone, world space"
                        : "add direction [X Y Z]: the direction the light travels, world space");
    }
    m_scene.lights.push_back(std::move(l));
  }

  // ---- materials ---------------------------------------------------------------------------

  // Applies the keys of a material (or back material) block to `m`.
  void material_keys(const std::vector<Entry>& block, Material& m) {
    for (const Entry& e : block) {
      if (e.key == "back") continue;
      auto v = value(e, 0);
      if (!v) continue;
      if (e.key == "ambient") set(rgb(*v, "ambient"), m.ambient);
      if (e.key == "diffuse") set(rgb(*v, "diffuse"), m.diffuse);
      if (e.key == "specular") set(rgb(*v, "specular"), m.specular);
      if (e.key == "emission") set(rgb(*v, "emission"), m.emission);
      if (e.key == "shininess") set(rgb(*v, "shininess"), m.shininess);
    }
  }

  MaterialDef material_block(const Entry& block, const std::string& name) {
    MaterialDef def;
    def.loc = block.loc;
    def.front.name = name;
    def.front.loc = block.loc;
    material_keys(entries(block), def.front);
    for (const Entry& e : entries(block)) {
      if (e.key != "back") continue;
      // The back material starts as a copy of the whole front one, whatever the key order.
      Material back = def.front;
      back.loc = e.loc;
      material_keys(entries(e), back);
      def.back = back;
    }
    return def;
  }

  void named_material(const Entry& block) {
    if (block.malformed || block.values.empty()) return;
    auto v = value(block, 0);
    if (!v) return;
    auto name = name_value(*v, "material");
    if (!name) return;
    MaterialDef def = material_block(block, *name);
    def.loc = v->loc;
    auto [it, inserted] = m_materials.emplace(*name, def);
    if (!inserted) {
      m_diags.error(v->loc, fmt::format("duplicate material name \"{}\"", *name));
      m_diags.note(it->second.loc, "first defined here");
    }
  }

  void resolve_materials() {
    std::vector<std::string> names;
    for (const auto& [n, def] : m_materials) names.push_back(n);
    for (const PendingMaterial& p : m_pending) {
      auto it = m_materials.find(p.name);
      if (it == m_materials.end()) {
        std::string best = closest_match(p.name, names);
        m_diags.error(p.loc, fmt::format("unknown material \"{}\"", p.name),
                      !best.empty()   ? fmt::format("did you mean \"{}\"?", best)
                      : names.empty() ? "define it with `material NAME { ... }`"
                                      : fmt::format("defined materials: {}", quoted_list(names)));
        continue;
      }
      Object& o = m_scene.objects[p.object];
      o.front = it->second.front;
      o.back = it->second.back;
    }
  }

  // ---- objects -----------------------------------------------------------------------------

  static bool is_geometry(std::string_view key) {
    static constexpr std::string_view kKeys[] = {"icosphere", "uv_sphere",   "cube",
                                                 "plane",     "cylinder",    "cone",
                                                 "torus",     "heightfield", "mesh"};
    return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
  }

  void object(const Entry& block) {
    if (block.malformed || block.values.empty()) return;
    Object o;
    o.loc = block.loc;
    auto name_v = value(block, 0);
    if (name_v) {
      if (auto name = name_value(*name_v, "object")) {
        o.name = *name;
        auto [it, inserted] = m_object_names.emplace(*name, name_v->loc);
        if (!inserted) {
          m_diags.error(name_v->loc, fmt::format("duplicate object name \"{}\"", *name));
          m_diags.note(it->second, "first defined here");
        }
      }
    }
    size_t errors_before = m_diags.error_count();
    const Entry* geometry = nullptr;
    const Entry* sphere_normals = nullptr;
    std::optional<PendingMaterial> pending;
    for (const Entry& e : entries(block)) {
      if (is_geometry(e.key)) {
        if (geometry) {
          m_diags.error(e.loc,
                        fmt::format("object \"{}\" has two geometries: \"{}\" and \"{}\"", o.name,
                                    geometry->key, e.key),
                        "an object has exactly one geometry; use two objects");
          m_diags.note(geometry->loc, "first geometry given here");
        } else {
          geometry = &e;
        }
        continue;
      }
      if (e.key == "sphere_normals") {
        sphere_normals = &e;
        continue;
      }
      if (e.key == "material") {
        if (e.block) {
          MaterialDef def = material_block(e, o.name);
          o.front = def.front;
          o.back = def.back;
        } else if (auto v = value(e, 0)) {
          if (auto n = name_value(*v, "material")) {
            pending = PendingMaterial{m_scene.objects.size(), *n, v->loc};
          }
        }
        continue;
      }
      if (e.key == "translate" || e.key == "rotate" || e.key == "scale" || e.key == "matrix") {
        transform(e, o.model);
        continue;
      }
      auto v = value(e, 0);
      if (!v) continue;
      if (e.key == "shading") {
        auto i = choice(*v, "shading", "shading model",
                        {"flat", "flat_provoking", "gouraud", "phong", "blinn_phong"});
        if (i) o.shading = ShadingModel(*i);
      } else if (e.key == "cull") {
        auto i = choice(*v, "cull", "cull mode", {"none", "back", "front"});
        if (i) o.cull = CullMode(*i);
      } else if (e.key == "normals") {
        auto i = choice(*v, "normals", "normals policy", {"normalize", "rescale", "none"});
        if (i) o.normals = NormalsPolicy(*i);
      }
    }
    if (!geometry) {
      m_diags.error(block.loc, fmt::format("object \"{}\" has no geometry", o.name),
                    "add one of: icosphere, uv_sphere, cube, plane, cylinder, cone, torus, "
                    "heightfield, mesh");
    }
    geom::SphereNormals sn = geom::SphereNormals::averaged;
    if (sphere_normals) {
      if (!geometry || geometry->key != "icosphere") {
        m_diags.error(sphere_normals->loc, "\"sphere_normals\" applies only to icosphere");
      } else if (auto v = value(*sphere_normals, 0)) {
        auto i = choice(*v, "sphere_normals", "sphere normals mode", {"averaged", "exact"});
        if (i) sn = *i == 0 ? geom::SphereNormals::averaged : geom::SphereNormals::exact;
      }
    }
    if (geometry && m_diags.error_count() == errors_before) o.mesh = make_geometry(*geometry, sn);
    if (o.mesh) {
      m_frame_triangles += o.mesh->triangle_count();
      if (m_frame_triangles > kMaxFrameTriangles && !m_reported_frame_budget) {
        m_reported_frame_budget = true;
        m_diags.error(geometry->loc,
                      fmt::format("with this object the scene has {} triangles; a frame may "
                                  "have at most {}",
                                  m_frame_triangles, kMaxFrameTriangles),
                      "use fewer or coarser objects");
      }
    }
    if (pending) m_pending.push_back(*pending);
    m_scene.objects.push_back(std::move(o));
  }

  void transform(const Entry& e, mat4& model) {
    auto v = value(e, 0);
    if (!v) return;
    if (e.key == "translate") {
      if (auto t = vector3(*v, "translate", false)) model = glm::translate(model, *t);
    } else if (e.key == "rotate") {
      auto a = angle_deg(*v, "rotate");
      auto axis_v = value(e, 1);
      if (!axis_v) return;
      auto axis = nonzero_direction(*axis_v, "rotate");
      if (a && axis) {
        // Radians in float, as glRotatef (and glref) compute them.
        model = glm::rotate(model, glm::radians(float(*a)), glm::normalize(*axis));
      }
    } else if (e.key == "scale") {
      auto s = vector3(*v, "scale", true, "[SX SY SZ]");
      if (!s) return;
      if ((*s).x == 0.0f || (*s).y == 0.0f || (*s).z == 0.0f) {
        m_diags.error(v->loc, "\"scale\" must not be zero in any axis",
                      "a zero scale flattens the object and has no normal matrix");
        return;
      }
      model = glm::scale(model, *s);
    } else if (e.key == "matrix") {
      if (v->kind != ValueKind::vector || v->elements.size() != 16) {
        m_diags.error(
            v->loc,
            fmt::format("\"matrix\" expects 16 numbers, found {}",
                        v->kind == ValueKind::vector ? fmt::format("{}", v->elements.size())
                                                     : describe(*v)),
            "write the 4x4 matrix column by column, as glLoadMatrixf takes it");
        return;
      }
      float m[16];
      for (size_t i = 0; i < 16; ++i) {
        auto n = number(v->elements[i], "matrix");
        if (!n) return;
        m[i] = float(*n);
      }
      mat4 mm = glm::make_mat4(m);
      if (m[3] != 0.0f || m[7] != 0.0f || m[11] != 0.0f || m[15] != 1.0f) {
        m_diags.error(v->loc, "\"matrix\" must be affine: its bottom row must be 0 0 0 1",
                      "the elements are column-major, so elements 4, 8, 12 and 16 form the "
                      "bottom row");
        return;
      }
      if (glm::determinant(mat3(mm)) == 0.0f) {
        m_diags.error(v->loc, "\"matrix\" is singular", "its upper 3x3 part has no inverse");
        return;
      }
      model = model * mm;
    }
  }

  std::shared_ptr<const geom::Mesh> cached(const std::string& key,
                                           const std::function<geom::Mesh()>& make) {
    auto it = m_mesh_cache.find(key);
    if (it != m_mesh_cache.end()) return it->second;
    auto mesh = std::make_shared<const geom::Mesh>(make());
    m_mesh_cache.emplace(key, mesh);
    return mesh;
  }

  std::shared_ptr<const geom::Mesh> make_geometry(const Entry& g, geom::SphereNormals sn) {
    using namespace geom;
    if (g.key == "heightfield") return heightfield_geometry(g);
    if (g.key == "mesh") return mesh_geometry(g);
    auto v = value(g, 0);
    if (!v) return nullptr;
    if (g.key == "icosphere") {
      auto n = integer(*v, "icosphere", 0, kMaxIcosphereSubdiv);
      if (!n) return nullptr;
      return cached(fmt::format("icosphere {} {}", *n, int(sn)), [&] { return icosphere(*n, sn); });
    }
    if (g.key == "plane" || g.key == "cube") {
      auto n = integer(*v, g.key, 1, kMaxGridSubdiv);
      if (!n) return nullptr;
      bool is_plane = g.key == "plane";
      if (!mesh_budget(*v, g.key, uint64_t(is_plane ? 2 : 12) * uint64_t(*n) * uint64_t(*n)))
        return nullptr;
      return cached(fmt::format("{} {}", g.key, *n),
                    [&] { return is_plane ? plane(*n) : cube(*n); });
    }
    if (g.key == "cylinder" || g.key == "cone") {
      auto n = integer(*v, g.key, 3, kMaxRadialSegments);
      if (!n) return nullptr;
      bool is_cylinder = g.key == "cylinder";
      return cached(fmt::format("{} {}", g.key, *n),
                    [&] { return is_cylinder ? cylinder(*n) : cone(*n); });
    }
    if (g.key == "uv_sphere") {
      if (v->kind != ValueKind::vector || v->elements.size() != 2) {
        type_error(*v, "uv_sphere", "[SEGMENTS RINGS]");
        return nullptr;
      }
      auto s = integer(v->elements[0], "uv_sphere", 3, kMaxRadialSegments);
      auto r = integer(v->elements[1], "uv_sphere", 2, kMaxRadialSegments);
      if (!s || !r || !mesh_budget(*v, "uv_sphere", 2 * uint64_t(*s) * uint64_t(*r)))
        return nullptr;
      return cached(fmt::format("uv_sphere {} {}", *s, *r), [&] { return uv_sphere(*s, *r); });
    }
    if (g.key == "torus") {
      if (v->kind != ValueKind::vector || v->elements.size() != 4) {
        type_error(*v, "torus", "[MAJOR_SEGMENTS MINOR_SEGMENTS MAJOR_RADIUS MINOR_RADIUS]");
        return nullptr;
      }
      auto ms = integer(v->elements[0], "torus", 3, kMaxRadialSegments);
      auto ns = integer(v->elements[1], "torus", 3, kMaxRadialSegments);
      auto mr = positive(v->elements[2], "torus");
      auto nr = positive(v->elements[3], "torus");
      if (!ms || !ns || !mr || !nr || !mesh_budget(*v, "torus", 2 * uint64_t(*ms) * uint64_t(*ns)))
        return nullptr;
      return cached(fmt::format("torus {} {} {} {}", *ms, *ns, *mr, *nr),
                    [&] { return torus(*ms, *ns, float(*mr), float(*nr)); });
    }
    return nullptr;
  }

  // The location of bytes [offset, offset + length) of string value `v`'s text. Exact when
  // the string is written where it is used, escapes included (the raw literal is re-read from
  // the source); the whole value when its text came from a $parameter, whose use is all that
  // `v.loc` knows.
  FileLoc string_loc(const Value& v, size_t offset, size_t length) {
    if (!v.loc.valid() || v.loc.file >= m_sources.file_count()) return v.loc;
    std::string_view line = m_sources.line_text(v.loc.file, v.loc.line);
    if (v.loc.column == 0 || v.loc.column > line.size()) return v.loc;
    std::string_view raw = line.substr(v.loc.column - 1, v.loc.length);
    if (raw.size() < 2 || raw.front() != '"') return v.loc;
    std::string decoded;
    std::vector<size_t> raw_at;  // raw index of decoded byte i; one more for the closing quote
    size_t i = 1;
    while (i < raw.size() && raw[i] != '"') {
      raw_at.push_back(i);
      if (raw[i] == '\\' && i + 1 < raw.size()) {
        const char e = raw[i + 1];
        decoded += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        i += 2;
      } else {
        decoded += raw[i++];
      }
    }
    raw_at.push_back(i);
    if (decoded != v.text) return v.loc;
    const size_t first = raw_at[std::min(offset, decoded.size())];
    const size_t last = raw_at[std::min(offset + length, decoded.size())];
    FileLoc loc = v.loc;
    loc.column += uint32_t(first);
    loc.length = uint32_t(std::max<size_t>(last > first ? last - first : 1, 1));
    return loc;
  }

  std::shared_ptr<const geom::Mesh> heightfield_geometry(const Entry& g) {
    const Entry* height_e = nullptr;
    const Entry* image_e = nullptr;
    const Entry* subdiv_e = nullptr;
    const Entry* scale_e = nullptr;
    std::optional<Value> height_v, image_v;
    std::optional<int> subdiv;
    double scale = 1.0;
    bool ok = true;
    for (const Entry& e : entries(g)) {
      auto v = value(e, 0);
      if (!v) {
        ok = false;
        continue;
      }
      if (e.key == "subdiv") {
        subdiv_e = &e;
        subdiv = integer(*v, "subdiv", 1, geom::kMaxGridSubdiv);
        ok = ok && subdiv.has_value();
      } else if (e.key == "scale") {
        scale_e = &e;
        auto n = number(*v, "scale");
        ok = ok && n.has_value();
        if (n) scale = *n;
      } else if (e.key == "height" || e.key == "image") {
        (e.key == "height" ? height_e : image_e) = &e;
        auto s = string_value(*v, e.key);
        if (s && s->empty()) {
          m_diags.error(v->loc, fmt::format("\"{}\" must not be empty", e.key),
                        e.key == "height" ? "write a formula in x and z, e.g. \"0.2*sin(3*x)\""
                                          : "give the path of an image file");
          s.reset();
        }
        ok = ok && s.has_value();
        (e.key == "height" ? height_v : image_v) = v;
      }
    }
    if (height_e && image_e) {
      const Entry* second =
          height_e->loc.line > image_e->loc.line || (height_e->loc.line == image_e->loc.line &&
                                                     height_e->loc.column > image_e->loc.column)
              ? height_e
              : image_e;
      const Entry* first = second == height_e ? image_e : height_e;
      m_diags.error(second->loc, "heightfield has both \"height\" and \"image\"",
                    "give one: an expression in x and z, or an image of heights");
      m_diags.note(first->loc, fmt::format("\"{}\" given here", first->key));
      return nullptr;
    }
    if (!height_e && !image_e) {
      if (ok) {
        m_diags.error(g.loc, "heightfield has no height or image",
                      "add height \"EXPRESSION in x and z\" with subdiv N, or image \"PATH\"");
      }
      return nullptr;
    }
    if (image_e) {
      if (subdiv_e) {
        m_diags.error(subdiv_e->loc, "\"subdiv\" does not apply to image heightfields",
                      "the grid is the image's: one vertex per pixel");
        ok = false;
      }
      if (!ok) return nullptr;
      return image_heightfield(*image_v, scale);
    }
    if (scale_e) {
      m_diags.error(scale_e->loc, "\"scale\" applies only to image heightfields",
                    "multiply the expression instead: height \"0.5*(...)\"");
      ok = false;
    }
    if (!subdiv_e) {
      if (ok) {
        m_diags.error(g.loc, "heightfield has no subdiv", "add subdiv N (the grid is N x N)");
      }
      return nullptr;
    }
    if (!ok) return nullptr;
    return expression_heightfield(*height_v, *subdiv);
  }

  std::shared_ptr<const geom::Mesh> expression_heightfield(const Value& v, int n) {
    std::vector<ExpressionError> errors;
    std::optional<Expression> expr = Expression::parse(v.text, errors);
    for (const ExpressionError& e : errors) {
      m_diags.error(string_loc(v, e.offset, e.length), e.message, e.hint);
    }
    if (!expr) return nullptr;
    const std::string key = fmt::format("heightfield {} {}", n, v.text);
    if (auto it = m_mesh_cache.find(key); it != m_mesh_cache.end()) return it->second;
    std::optional<std::pair<float, float>> bad_at;  // the first vertex without a finite height
    double bad_value = 0.0;
    geom::Mesh mesh = geom::heightfield(n, [&](float x, float z) {
      const double y = expr->evaluate(x, z);
      if (std::isfinite(float(y))) return float(y);
      if (!bad_at) bad_at.emplace(x, z), bad_value = y;
      return 0.0f;
    });
    if (bad_at) {
      m_diags.error(v.loc,
                    fmt::format("height expression is {} at x = {}, z = {}",
                                std::isnan(bad_value)      ? "not a number"
                                : std::isfinite(bad_value) ? fmt::format("too large for a float "
                                                                         "({})",
                                                                         bad_value)
                                : bad_value > 0            ? "infinite (+inf)"
                                                           : "infinite (-inf)",
                                bad_at->first, bad_at->second),
                    "every grid vertex needs a finite height (watch log, sqrt, asin, acos of "
                    "values out of their domain, and division by zero)");
      return nullptr;
    }
    auto mesh_ptr = std::make_shared<const geom::Mesh>(std::move(mesh));
    m_mesh_cache.emplace(key, mesh_ptr);
    return mesh_ptr;
  }

  // Why `path` cannot be opened, in the operating system's words; empty when it can.
  static std::string open_error(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return "it is a directory";
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return std::error_code(errno, std::generic_category()).message();
    std::fclose(f);
    return {};
  }

  std::shared_ptr<const geom::Mesh> image_heightfield(const Value& v, double scale) {
    namespace fs = std::filesystem;
    const fs::path written(v.text);
    const fs::path full = written.is_absolute()
                              ? written
                              : fs::path(m_sources.name(v.loc.file)).parent_path() / written;
    const std::string path = full.lexically_normal().generic_string();
    const std::string key = fmt::format("heightfield image {} {}", path, scale);
    if (auto it = m_mesh_cache.find(key); it != m_mesh_cache.end()) return it->second;
    constexpr const char* kPathHint = "image paths are relative to the scene file";
    if (std::string why = open_error(path); !why.empty()) {
      m_diags.error(v.loc, fmt::format("cannot read heightfield image \"{}\": {}", path, why),
                    kPathHint);
      return nullptr;
    }
    // io's messages start with `cannot read "PATH": `; keep only the reason after it.
    auto reason = [&](const Error& e) {
      std::string what = e.what();
      const std::string prefix = fmt::format("cannot read \"{}\": ", path);
      return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
    };
    FloatImage img;
    try {
      const io::ImageFileInfo info = io::read_image_info(path);
      if (info.width < 2 || info.height < 2 || info.width > kMaxHeightfieldImageSize ||
          info.height > kMaxHeightfieldImageSize) {
        m_diags.error(v.loc,
                      fmt::format("heightfield image \"{}\" is {}x{} pixels; it must be between "
                                  "2x2 and {}x{}",
                                  path, info.width, info.height, kMaxHeightfieldImageSize,
                                  kMaxHeightfieldImageSize),
                      "one pixel is one grid vertex");
        return nullptr;
      }
      img = io::read_image(path);
    } catch (const Error& e) {
      m_diags.error(v.loc, fmt::format("cannot read heightfield image \"{}\": {}", path, reason(e)),
                    kPathHint);
      return nullptr;
    }
    if (img.channels() < 1 || img.width < 2 || img.height < 2) {
      m_diags.error(v.loc, fmt::format("heightfield image \"{}\" has no pixels", path));
      return nullptr;
    }
    // Channel 0: R of an RGB(A) file, the grey value of a greyscale one.
    std::vector<float> heights(size_t(img.width) * size_t(img.height));
    for (int row = 0; row < img.height; ++row) {
      for (int col = 0; col < img.width; ++col) {
        const float h = float(double(img.pixel(col, row)[0]) * scale);
        if (!std::isfinite(h)) {
          m_diags.error(v.loc, fmt::format("heightfield image \"{}\" has a non-finite height at "
                                           "pixel ({}, {})",
                                           path, col, row));
          return nullptr;
        }
        heights[size_t(row) * size_t(img.width) + size_t(col)] = h;
      }
    }
    auto mesh =
        std::make_shared<const geom::Mesh>(geom::heightfield(heights, img.width, img.height));
    m_mesh_cache.emplace(key, mesh);
    return mesh;
  }

  std::optional<std::vector<vec3>> vec3_list(const Value& v, std::string_view key) {
    if (v.kind != ValueKind::vector) {
      type_error(v, key, "a vector of [X Y Z] vectors");
      return std::nullopt;
    }
    if (v.elements.size() > kMaxInlineMeshVertices) {
      m_diags.error(v.loc,
                    fmt::format("\"{}\" has more than {} entries", key, kMaxInlineMeshVertices),
                    "split the scene with include, or use a coarser mesh");
      return std::nullopt;
    }
    std::vector<vec3> out;
    out.reserve(v.elements.size());
    for (const Value& el : v.elements) {
      auto p = vector3(el, key, false);
      if (!p) return std::nullopt;
      out.push_back(*p);
    }
    return out;
  }

  std::shared_ptr<const geom::Mesh> mesh_geometry(const Entry& g) {
    std::optional<std::vector<vec3>> positions, normals;
    std::optional<std::vector<uint32_t>> indices;
    geom::NormalWeighting weighting = geom::NormalWeighting::uniform;
    double crease = 180.0;
    const Entry* normals_e = nullptr;
    const Entry* smoothing_e = nullptr;
    bool ok = true;
    for (const Entry& e : entries(g)) {
      auto v = value(e, 0);
      if (!v) {
        ok = false;
        continue;
      }
      if (e.key == "positions") {
        positions = vec3_list(*v, "positions");
        ok = ok && positions.has_value();
      } else if (e.key == "normals") {
        normals_e = &e;
        normals = vec3_list(*v, "normals");
        ok = ok && normals.has_value();
      } else if (e.key == "indices") {
        if (v->kind != ValueKind::vector) {
          type_error(*v, "indices", "a vector of integers");
          ok = false;
          continue;
        }
        std::vector<uint32_t> idx;
        for (const Value& el : v->elements) {
          auto i = integer(el, "indices", 0, int(kMaxInlineMeshVertices) - 1);
          if (!i) {
            ok = false;
            break;
          }
          idx.push_back(uint32_t(*i));
        }
        if (ok && (idx.empty() || idx.size() % 3 != 0)) {
          m_diags.error(v->loc,
                        fmt::format("\"indices\" must hold 3 per triangle, found {}", idx.size()));
          ok = false;
        }
        if (ok) indices = std::move(idx);
      } else if (e.key == "weighting") {
        smoothing_e = &e;
        auto i = choice(*v, "weighting", "normal weighting", {"uniform", "area", "angle"});
        if (i) weighting = geom::NormalWeighting(*i);
        ok = ok && i.has_value();
      } else if (e.key == "crease") {
        smoothing_e = &e;
        auto a = angle_deg(*v, "crease");
        if (a && (*a < 0.0 || *a > 180.0)) {
          m_diags.error(v->loc,
                        fmt::format("\"crease\" must be in [0deg, 180deg], found {}", v->text));
          a.reset();
        }
        if (a) crease = *a;
        ok = ok && a.has_value();
      }
    }
    if (!positions && ok) {
      m_diags.error(g.loc, "mesh has no positions", "add positions [[X Y Z] ...]");
      ok = false;
    }
    if (!indices && ok) {
      m_diags.error(g.loc, "mesh has no indices", "add indices [I J K ...], 3 per triangle");
      ok = false;
    }
    if (!ok) return nullptr;
    for (uint32_t i : *indices) {
      if (i >= positions->size()) {
        m_diags.error(g.loc,
                      fmt::format("mesh index {} is out of range: the mesh has {} "
                                  "positions",
                                  i, positions->size()),
                      "indices start at 0");
        return nullptr;
      }
    }
    if (normals) {
      if (normals->size() != positions->size()) {
        m_diags.error(
            normals_e->loc,
            fmt::format("mesh has {} normals for {} positions", normals->size(), positions->size()),
            "give one normal per position, or leave normals out to compute them");
        return nullptr;
      }
      if (smoothing_e) {
        m_diags.error(smoothing_e->loc,
                      fmt::format("\"{}\" has no effect when normals are given", smoothing_e->key),
                      "remove it, or remove normals to have them computed");
        return nullptr;
      }
      for (vec3& n : *normals) {
        if (glm::length(n) == 0.0f) {
          m_diags.error(normals_e->loc, "mesh normals must not be zero vectors");
          return nullptr;
        }
        n = glm::normalize(n);
      }
    }
    return std::make_shared<const geom::Mesh>(geom::triangle_mesh(
        std::move(*positions), std::move(*indices),
        normals ? std::move(*normals) : std::vector<vec3>{}, weighting, float(crease)));
  }

  // ---- output ------------------------------------------------------------------------------

  void output(const Entry& block) {
    OutputSettings& out = m_scene.output;
    out.loc = block.loc;
    const Entry* colorspace = nullptr;
    const Entry* display = nullptr;
    const Entry* view = nullptr;
    const Entry* file = nullptr;
    std::optional<Value> depth_v;
    for (const Entry& e : entries(block)) {
      auto v = value(e, 0);
      if (!v) continue;
      if (e.key == "bit_depth") {
        depth_v = v;
        out.bit_depth_loc = v->loc;
        continue;
      }
      auto s = string_value(*v, e.key);
      if (!s) continue;
      if (s->empty()) {
        m_diags.error(v->loc, fmt::format("\"{}\" must not be empty", e.key));
        continue;
      }
      if (e.key == "file") file = &e, out.path = *s, out.file_loc = v->loc;
      if (e.key == "colorspace") colorspace = &e, out.colorspace = *s, out.colorspace_loc = v->loc;
      if (e.key == "display") display = &e, out.display = *s, out.display_loc = v->loc;
      if (e.key == "view") view = &e, out.view = *s, out.view_loc = v->loc;
    }
    if (colorspace && (display || view)) {
      m_diags.error((display ? display : view)->loc,
                    "\"colorspace\" and \"display\"/\"view\" are alternatives",
                    "give either colorspace, or display and view");
    } else if (display && !view) {
      m_diags.error(display->loc, "\"display\" needs a \"view\"", "add view \"NAME\"");
    } else if (view && !display) {
      m_diags.error(view->loc, "\"view\" needs a \"display\"", "add display \"NAME\"");
    }
    const std::string path = out.path.empty() ? "x.png" : out.path;
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    const std::vector<int> depths = io::supported_bit_depths(path);
    if (depths.empty()) {
      m_diags.error(file ? file->values[0].loc : block.loc,
                    fmt::format("unsupported output format \"{}\"", ext),
                    "glint writes .png, .tif, .exr and .jpg files");
      return;
    }
    if (depth_v) {
      auto d = integer(*depth_v, "bit_depth", 1, 64);
      if (!d) return;
      if (std::find(depths.begin(), depths.end(), *d) == depths.end()) {
        std::string allowed;
        for (int x : depths) allowed += (allowed.empty() ? "" : " or ") + std::to_string(x);
        m_diags.error(depth_v->loc,
                      fmt::format("\"bit_depth\" {} is not available for {} files", *d, ext),
                      fmt::format("{} files take bit_depth {}", ext, allowed));
        return;
      }
      out.bit_depth = *d;
    }
  }

  const ast::Document& m_doc;
  const LoadOptions& m_options;
  SourceManager& m_sources;
  Diagnostics& m_diags;
  Scene m_scene;
  std::map<std::string, FileLoc> m_declared_params;
  std::map<std::string, ParamDef> m_overrides;
  std::map<std::string, ParamDef> m_params;
  std::map<std::string, FileLoc> m_light_names;
  std::map<std::string, FileLoc> m_object_names;
  std::map<std::string, MaterialDef> m_materials;
  std::vector<PendingMaterial> m_pending;
  std::map<std::string, std::shared_ptr<const geom::Mesh>> m_mesh_cache;
  uint64_t m_frame_triangles = 0;
  bool m_reported_frame_budget = false;
};

}  // namespace

std::optional<Scene> build(const ast::Document& doc, const LoadOptions& options,
                           SourceManager& sources, Diagnostics& diags) {
  std::optional<Scene> scene = Builder(doc, options, sources, diags).run();
  if (diags.has_errors()) return std::nullopt;
  return scene;
}

}  // namespace glint::scene
