// The `light NAME TYPE { ... }` block.
#include <fmt/format.h>

#include <cmath>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

// An angle within this many degrees of 180 counts as "exactly 180" (so that 3.14159265rad
// means "no cone" too).
constexpr double kCutoff180Tolerance = 1e-6;

// False (with an error at `e`) when `e`'s key does not apply to lights of this type.
bool applies(const ast::Entry& e, const Light& l, Diagnostics& diags) {
  const bool positional = l.type != LightType::directional;
  const std::string_view type_name = word_of(kLightTypeWords, l.type);
  auto only_for = [&](bool allowed, const char* types, const char* why) {
    if (allowed) return true;
    diags.error(e.loc, fmt::format("\"{}\" is not allowed on {} lights", e.key, type_name),
                fmt::format("\"{}\" applies to {} lights{}", e.key, types, why));
    return false;
  };
  if (e.key == "position") {
    return only_for(positional, "point and spot", "; a directional light has only a direction");
  }
  if (e.key == "direction") {
    return only_for(l.type != LightType::point, "directional and spot",
                    "; a point light shines in all directions");
  }
  if (e.key == "attenuation") {
    return only_for(positional, "point and spot",
                    ": a directional light is infinitely far away, so it has no distance to "
                    "attenuate by");
  }
  if (e.key == "cutoff" || e.key == "exponent") {
    return only_for(l.type == LightType::spot, "spot", "");
  }
  return true;
}

// `attenuation [CONSTANT LINEAR QUADRATIC]` into `l`; false after an error.
bool attenuation(const ast::Value& v, Light& l, BuildContext& cx) {
  auto a = cx.values.vector3(v, "attenuation", false, "[CONSTANT LINEAR QUADRATIC]");
  if (!a) return false;
  for (int i = 0; i < 3; ++i) {
    if ((*a)[i] < 0.0f) {
      const ast::Value& at = v.elements[size_t(i)];
      cx.diags.error(at.loc, fmt::format("attenuation coefficients must not be negative, "
                                         "found {}",
                                         at.text));
      return false;
    }
  }
  if (*a == vec3(0.0f)) {
    cx.diags.error(v.loc, "attenuation [0 0 0] divides by zero",
                   "at least one coefficient must be positive; [1 0 0] means none");
    return false;
  }
  l.constant_attenuation = (*a)[0];
  l.linear_attenuation = (*a)[1];
  l.quadratic_attenuation = (*a)[2];
  return true;
}

// `cutoff ANGLE` into `l`.
void cutoff(const ast::Value& v, Light& l, BuildContext& cx) {
  auto a = cx.values.angle_deg(v, "cutoff");
  if (!a) return;
  if (std::abs(*a - 180.0) < kCutoff180Tolerance) {
    l.cutoff_deg = kNoSpotCutoffDeg;
  } else if (*a < 0.0 || *a > 90.0) {
    cx.diags.error(v.loc,
                   fmt::format("\"cutoff\" must be in [0deg, 90deg] or exactly "
                               "180deg, found {}",
                               v.text),
                   "the cutoff is the half-angle of the cone; 180deg means no cone");
  } else {
    l.cutoff_deg = float(*a);
  }
}

}  // namespace

void build_light(const ast::Entry& block, BuildContext& cx) {
  if (block.malformed || block.values.size() != 2) return;
  Values& val = cx.values;
  Light l;
  l.loc = block.loc;
  auto name_v = cx.header_value(block, 0);
  auto type_v = cx.header_value(block, 1);
  std::optional<std::string> name = name_v ? val.name_value(*name_v, "light") : std::nullopt;
  std::optional<LightType> type = type_v ? val.choice(*type_v, kLightTypeWords) : std::nullopt;
  if (name) {
    l.name = *name + cx.name_scope;
    cx.claim_name(cx.light_names, l.name, name_v->loc, "light");
  }
  if (!type) return;
  l.type = *type;
  const std::string_view type_name = word_of(kLightTypeWords, l.type);
  l.cutoff_deg = l.type == LightType::spot ? 45.0f : kNoSpotCutoffDeg;
  bool has_position = false, has_direction = false;
  const ast::Entry* exponent = nullptr;
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    has_position = has_position || e.key == "position";
    has_direction = has_direction || e.key == "direction";
    if (!applies(e, l, cx.diags)) {
      r.use(e);
      continue;
    }
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "position") {
      set(val.vector3(*v, "position", false), l.position);
    } else if (e.key == "direction") {
      auto d = val.nonzero_direction(*v, "direction");
      if (d) l.direction = glm::normalize(*d);
    } else if (e.key == "ambient") {
      set(val.rgb(*v, "ambient"), l.ambient);
    } else if (e.key == "diffuse") {
      set(val.rgb(*v, "diffuse"), l.diffuse);
    } else if (e.key == "specular") {
      set(val.rgb(*v, "specular"), l.specular);
    } else if (e.key == "attenuation") {
      attenuation(*v, l, cx);
    } else if (e.key == "cutoff") {
      cutoff(*v, l, cx);
    } else if (e.key == "range") {
      // A glint extension beyond GL (KHR_lights_punctual's range): see SPEC section 6.
      if (auto x = val.positive(*v, "range")) {
        if (l.type == LightType::directional) {
          r.no_effect(e,
                      "\"range\" has no effect on a directional light: it is infinitely far "
                      "away",
                      "range limits point and spot lights; remove it");
        } else {
          l.range = float(*x);
        }
      }
    } else if (e.key == "exponent") {
      // No upper bound, as for shininess: GL's 128 (GL_SPOT_EXPONENT) is a limit of its
      // implementations; every model here computes c^e exactly at any exponent (the
      // batched path through pow_poly beyond 128, as for shininess).
      auto x = val.number(*v, "exponent");
      if (x && *x < 0.0) {
        cx.diags.error(v->loc, fmt::format("\"exponent\" must not be negative, found {}", v->text));
      } else if (x) {
        l.exponent = float(*x), exponent = &e;
      }
    }
  }
  // GL ignores the spot exponent without a cone (cutoff 180deg): the light is a point light.
  if (exponent && l.type == LightType::spot && l.cutoff_deg == kNoSpotCutoffDeg) {
    r.no_effect(*exponent,
                "\"exponent\" has no effect: this spot light has no cone (cutoff 180deg)",
                "give a cutoff in [0deg, 90deg], or remove the exponent");
  }
  r.finish();
  if (l.type != LightType::directional && !has_position) {
    cx.diags.error(block.loc, fmt::format("{} light \"{}\" has no position", type_name, l.name),
                   "add position [X Y Z] (world space)");
  }
  if (l.type != LightType::point && !has_direction) {
    cx.diags.error(block.loc, fmt::format("{} light \"{}\" has no direction", type_name, l.name),
                   l.type == LightType::spot
                       ? "add direction [X Y Z]: the axis of the cone, world space"
                       : "add direction [X Y Z]: the direction the light travels, world space");
  }
  cx.scene.lights.push_back(std::move(l));
}

}  // namespace glint::scene
