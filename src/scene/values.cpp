#include "scene/values.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

using ast::Value;
using ast::ValueKind;

// The number as written when the value has its text, else printed.
std::string spelled(const Value& v, double n) {
  return v.text.empty() ? fmt_num(n) : v.text;
}

}  // namespace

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
    case ValueKind::expression:
      return "expression " + v.text;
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

std::string value_text(const Value& v) {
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
    case ValueKind::expression:
      return v.text;
    case ValueKind::vector: {
      std::vector<std::string> parts;
      for (const Value& e : v.elements) parts.push_back(value_text(e));
      return fmt::format("[{}]", fmt::join(parts, " "));
    }
  }
  return {};
}

FileLoc string_loc(const Value& v, size_t offset, size_t length) {
  if (!v.text_loc.valid()) return v.loc;
  // Byte k of the text is byte k + (escapes before k) after the opening quote.
  auto column_of = [&](size_t k) {
    k = std::min(k, v.text.size());
    const size_t before =
        size_t(std::lower_bound(v.escapes.begin(), v.escapes.end(), k) - v.escapes.begin());
    return k + before;
  };
  const size_t first = column_of(offset);
  const size_t last = column_of(offset + length);
  FileLoc loc = v.text_loc;
  loc.column += uint32_t(first);
  loc.length = uint32_t(std::max<size_t>(last > first ? last - first : 1, 1));
  return loc;
}

void Values::type_error(const Value& v, std::string_view key, std::string_view expected,
                        std::string hint) {
  if (v.kind == ValueKind::identifier &&
      std::find(m_param_names.begin(), m_param_names.end(), v.text) != m_param_names.end()) {
    hint = fmt::format("did you mean \"${}\"? a parameter is used as $NAME", v.text);
  }
  m_diags.error(v.loc, fmt::format("\"{}\" expects {}, found {}", key, expected, describe(v)),
                std::move(hint));
}

std::optional<double> Values::number(const Value& v, std::string_view key) {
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
bool Values::fits_float(const Value& v, std::string_view key) {
  if (std::abs(v.number) <= double(std::numeric_limits<float>::max())) return true;
  m_diags.error(v.loc, fmt::format("\"{}\" is too large for a float: {}", key, fmt_num(v.number)),
                "numbers must lie within ±3.4e38");
  return false;
}

std::optional<double> Values::number_in(const Value& v, std::string_view key, double lo,
                                        double hi) {
  auto n = number(v, key);
  if (!n) return std::nullopt;
  if (*n < lo || *n > hi) {
    m_diags.error(v.loc, fmt::format("\"{}\" must be in [{}, {}], found {}", key, fmt_num(lo),
                                     fmt_num(hi), spelled(v, *n)));
    return std::nullopt;
  }
  return n;
}

std::optional<double> Values::positive(const Value& v, std::string_view key) {
  auto n = number(v, key);
  if (!n) return std::nullopt;
  if (!(*n > 0.0)) {
    m_diags.error(v.loc,
                  fmt::format("\"{}\" must be greater than 0, found {}", key, spelled(v, *n)));
    return std::nullopt;
  }
  // The scene is float: a positive double below float's smallest normal number would become
  // 0 or a denormal there (`near 1e-50` would make the object vanish).
  if (*n < double(std::numeric_limits<float>::min())) {
    m_diags.error(v.loc, fmt::format("\"{}\" is too small for a float: {}", key, spelled(v, *n)),
                  "positive numbers must be at least 1.2e-38");
    return std::nullopt;
  }
  return n;
}

std::optional<int> Values::integer(const Value& v, std::string_view key, int lo, int hi) {
  if (v.kind != ValueKind::number || !v.is_integer) {
    type_error(v, key, "an integer");
    return std::nullopt;
  }
  if (v.number < lo || v.number > hi) {
    m_diags.error(v.loc, fmt::format("\"{}\" must be between {} and {}, found {}", key, lo, hi,
                                     spelled(v, v.number)));
    return std::nullopt;
  }
  return int(v.number);
}

std::optional<double> Values::angle_deg(const Value& v, std::string_view key) {
  if (v.kind != ValueKind::number) {
    type_error(v, key, "an angle");
    return std::nullopt;
  }
  if (v.unit == ast::Unit::none) {
    const std::string t = spelled(v, v.number);
    m_diags.error(v.loc, fmt::format("angle without a unit: \"{}\" needs deg or rad", key),
                  fmt::format("write {}deg for degrees (or {}rad for radians)", t, t));
    return std::nullopt;
  }
  if (!fits_float(v, key)) return std::nullopt;
  return v.unit == ast::Unit::deg ? v.number : v.number * (180.0 / kPi);
}

std::optional<vec3> Values::vector3(const Value& v, std::string_view key, bool scalar_ok,
                                    std::string_view what) {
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
    m_diags.error(v.loc, fmt::format("\"{}\" expects 3 numbers, found {}", key, v.elements.size()),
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

std::optional<vec3> Values::rgb(const Value& v, std::string_view key) {
  auto c = vector3(v, key, true, "[R G B]");
  if (!c) return std::nullopt;
  for (int i = 0; i < 3; ++i) {
    if ((*c)[i] < 0.0f) {
      const Value& at = v.kind == ValueKind::vector ? v.elements[size_t(i)] : v;
      m_diags.error(at.loc, fmt::format("\"{}\" must not be negative, found {}", key,
                                        spelled(at, double((*c)[i]))));
      return std::nullopt;
    }
  }
  return c;
}

std::optional<vec3> Values::nonzero_direction(const Value& v, std::string_view key) {
  auto d = vector3(v, key, false);
  if (!d) return std::nullopt;
  if (glm::length(*d) == 0.0f) {
    m_diags.error(v.loc, fmt::format("\"{}\" must not be the zero vector", key));
    return std::nullopt;
  }
  return d;
}

std::optional<std::string> Values::string_value(const Value& v, std::string_view key) {
  if (v.kind != ValueKind::string) {
    type_error(v, key, "a string in quotes");
    return std::nullopt;
  }
  return v.text;
}

std::optional<std::string> Values::name_value(const Value& v, std::string_view what) {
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

std::optional<bool> Values::boolean(const Value& v, std::string_view key) {
  if (v.kind == ValueKind::identifier) {
    if (v.text == "on" || v.text == "true") return true;
    if (v.text == "off" || v.text == "false") return false;
  }
  type_error(v, key, "on or off", "write on, off, true or false");
  return std::nullopt;
}

std::optional<std::vector<vec3>> Values::vec3_list(const Value& v, std::string_view key,
                                                   size_t max_entries) {
  if (v.kind != ValueKind::vector) {
    type_error(v, key, "a vector of [X Y Z] vectors");
    return std::nullopt;
  }
  if (v.elements.size() > max_entries) {
    m_diags.error(v.loc, fmt::format("\"{}\" has more than {} entries", key, max_entries),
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

void Values::unknown_word(const Value& v, std::string_view key, std::string_view what,
                          const std::vector<std::string>& words) {
  if (v.kind != ValueKind::identifier) {
    type_error(v, key, fmt::format("one of {}", quoted_list(words)));
    return;
  }
  const std::string best = suggest(v.text, words);
  m_diags.error(v.loc, fmt::format("unknown {} \"{}\"", what, v.text),
                best.empty() ? fmt::format("expected one of: {}", quoted_list(words))
                             : fmt::format("did you mean \"{}\"?", best));
}

}  // namespace glint::scene
