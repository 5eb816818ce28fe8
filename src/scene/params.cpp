#include "scene/params.h"

#include <fmt/format.h>

#include <algorithm>

#include <cmath>

#include "glint/parse/parser.h"
#include "glint/scene/expression.h"
#include "scene/values.h"

namespace glint::scene {

namespace {

using ast::Entry;
using ast::Value;
using ast::ValueKind;

uint64_t value_nodes(const Value& v) {
  uint64_t n = 1;
  for (const Value& e : v.elements) n += value_nodes(e);
  return n;
}

// Counts the `$NAME` uses in `v`, except those of `self` (a definition naming itself is an
// error reported elsewhere, not a use).
void count_uses(const Value& v, const std::string& self, std::map<std::string, size_t>& uses) {
  if (v.kind == ValueKind::param_ref && v.text != self) ++uses[v.text];
  if (v.kind == ValueKind::expression) {
    // The `$NAME`s of an expression are in its text: `2*$base`.
    const std::string& t = v.text;
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i] != '$') continue;
      size_t end = i + 1;
      while (end < t.size() && (std::isalnum(static_cast<unsigned char>(t[end])) || t[end] == '_'))
        ++end;
      const std::string name = t.substr(i + 1, end - i - 1);
      if (!name.empty() && name != self) ++uses[name];
    }
  }
  for (const Value& e : v.elements) count_uses(e, self, uses);
}

void count_uses(const std::vector<Entry>& entries, std::map<std::string, size_t>& uses) {
  for (const Entry& e : entries) {
    const bool is_param = e.key == "param" && !e.values.empty();
    const std::string self = is_param ? e.values[0].text : std::string();
    for (size_t i = is_param ? 1 : 0; i < e.values.size(); ++i) count_uses(e.values[i], self, uses);
    if (e.block) count_uses(e.block->entries, uses);
  }
}

}  // namespace

Params::Params(const ast::Document& doc, const LoadOptions& options, SourceManager& sources,
               Diagnostics& diags)
    : m_sources(sources), m_diags(diags) {
  for (const Entry& e : doc.root.entries) {
    if (e.key == "param" && !e.values.empty())
      m_declared.emplace(e.values[0].text, e.values[0].loc);
  }
  count_uses(doc.root.entries, m_uses);
  parse_overrides(options);
}

std::vector<std::string> Params::declared_names() const {
  std::vector<std::string> names;
  for (const auto& [n, loc] : m_declared) names.push_back(n);
  return names;
}

void Params::parse_overrides(const LoadOptions& options) {
  for (const ParamOverride& o : options.overrides) {
    uint32_t file = m_sources.add("<--set>", o.name + "=" + o.value_text);
    FileLoc name_loc{file, 1, 1, uint32_t(std::max<size_t>(o.name.size(), 1))};
    if (!m_declared.count(o.name)) {
      std::string best = suggest(o.name, declared_names());
      std::string hint = !best.empty()        ? fmt::format("did you mean \"{}\"?", best)
                         : m_declared.empty() ? std::string("the scene defines no parameters")
                                              : fmt::format("the scene's parameters are: {}",
                                                            quoted_list(declared_names()));
      m_diags.error(name_loc, fmt::format("--set names no parameter \"{}\"", o.name), hint);
      continue;
    }
    if (m_overrides.count(o.name)) {
      m_diags.error(name_loc, fmt::format("parameter \"{}\" is set twice", o.name));
      m_diags.note(m_overrides[o.name].loc, "first set here");
      continue;
    }
    // The value is lexed once, here, as a value of its own little source file.
    std::optional<Value> v = parse::parse_value(file, o.name.size() + 1, m_sources, m_diags);
    if (!v) continue;
    m_overrides[o.name] = Def{std::move(*v), name_loc};
  }
}

void Params::define(const Entry& e) {
  if (e.malformed || e.values.size() != 2) return;
  const Value& name = e.values[0];
  if (auto it = m_defs.find(name.text); it != m_defs.end()) {
    m_diags.error(name.loc, fmt::format("duplicate parameter \"{}\"", name.text));
    m_diags.note(it->second.loc, "first defined here");
    return;
  }
  auto o = m_overrides.find(name.text);
  Value v = o != m_overrides.end() ? o->second.value : e.values[1];
  if (v.kind == ValueKind::vector && v.elements.empty()) {
    m_diags.error(v.loc, "a parameter cannot be an empty vector");
    return;
  }
  // Defined even after an error, so that its uses do not report "undefined" as well.
  if (!within_budget(v)) {
    m_defs.emplace(name.text, Def{Value{}, name.loc, 1, true});
    return;
  }
  substitute_in(v);
  const uint64_t nodes = value_nodes(v);
  m_defs.emplace(name.text, Def{std::move(v), name.loc, nodes});
}

void Params::bind(const std::string& name, Value value, FileLoc loc) {
  m_defs[name] = Def{std::move(value), loc};
}

void Params::unbind(const std::string& name) {
  m_defs.erase(name);
}

bool Params::substitute(Value& v) {
  return within_budget(v) && substitute_in(v);
}

bool Params::within_budget(const Value& v) {
  // What substituting `v` adds, counted before anything is copied.
  uint64_t added = 0;
  bool failed = false;  // a parameter over the budget is used: it was reported already
  auto count = [&](const Value& x, auto& self) -> void {
    if (x.kind == ValueKind::param_ref) {
      if (auto it = m_defs.find(x.text); it != m_defs.end()) {
        added += it->second.nodes;
        failed = failed || it->second.failed;
      }
      return;
    }
    for (const Value& e : x.elements) self(e, self);
  };
  count(v, count);
  if (failed) return false;
  if (m_expanded + added <= kMaxParamExpansion) {
    m_expanded += added;
    return true;
  }
  m_diags.error(v.loc,
                fmt::format("$parameters here expand to {} values, {} in the scene with the "
                            "uses before; the limit is {} (kMaxParamExpansion)",
                            added, m_expanded + added, kMaxParamExpansion),
                "a parameter made of parameters doubles with each level ([$a $a]); write the "
                "value out, or use it fewer times");
  return false;
}

bool Params::evaluate(Value& v) {
  // Bytes of the expression's text as a location (it is spelled on one line).
  auto at = [&](size_t offset, size_t length) {
    if (!v.text_loc.valid()) return v.loc;
    FileLoc loc = v.text_loc;
    loc.column += uint32_t(offset);
    loc.length = uint32_t(std::max<size_t>(length, 1));
    return loc;
  };
  ExpressionNames names;
  names.what = "expression";
  names.xz = false;
  names.param_names = declared_names();
  names.param = [&](std::string_view name, size_t offset,
                    size_t length) -> std::optional<ExpressionParam> {
    Value ref;
    ref.kind = ValueKind::param_ref;
    ref.text = std::string(name);
    ref.loc = at(offset, length);
    // A vector is refused before it is copied: `(1+$big+$big)` must not cost its size.
    if (auto it = m_defs.find(ref.text); it != m_defs.end() && it->second.nodes > 1) {
      m_diags.error(ref.loc,
                    fmt::format("${} is {} here; arithmetic takes plain numbers", name,
                                describe(it->second.value)),
                    "use a number parameter, or an element written out");
      return std::nullopt;
    }
    if (!substitute_in(ref)) return std::nullopt;
    if (ref.kind != ValueKind::number || ref.unit != ast::Unit::none) {
      m_diags.error(ref.loc,
                    fmt::format("${} is {} here; arithmetic takes plain numbers", name,
                                ref.kind == ValueKind::number ? "an angle" : describe(ref)),
                    ref.kind == ValueKind::number
                        ? "give the parameter without its unit and write the unit after the "
                          "expression: ($a*2)deg"
                        : "use a number parameter, or an element written out");
      return std::nullopt;
    }
    return ExpressionParam{ref.number, ref.is_integer};
  };
  std::vector<ExpressionError> errors;
  std::optional<Expression> expr = Expression::parse(v.text, errors, names);
  for (const ExpressionError& e : errors) m_diags.error(at(e.offset, e.length), e.message, e.hint);
  if (!expr) return false;
  const double x = expr->evaluate(0.0, 0.0);
  if (!std::isfinite(x)) {
    m_diags.error(
        v.loc,
        fmt::format("expression {} is {}", v.text, std::isnan(x) ? "not a number" : "infinite"),
        "watch division by zero and log, sqrt, asin, acos out of their domain");
    return false;
  }
  // A whole number computed from integers only is an integer (`subdiv 2^$k`).
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53: doubles stay exact below
  v.kind = ValueKind::number;
  v.number = x;
  v.is_integer = v.unit == ast::Unit::none && expr->integer_operands() && std::floor(x) == x &&
                 std::abs(x) < kExactIntegers;
  v.text = fmt_num(x);
  v.text_loc = kNoLoc;
  return true;
}

bool Params::substitute_in(Value& v) {
  if (v.kind == ValueKind::expression) return evaluate(v);
  if (v.kind == ValueKind::param_ref) {
    auto it = m_defs.find(v.text);
    if (it == m_defs.end()) {
      if (auto d = m_declared.find(v.text); d != m_declared.end()) {
        m_diags.error(v.loc, fmt::format("parameter \"{}\" is used before its definition", v.text),
                      "move the param line above its first use");
        m_diags.note(d->second, "defined here");
      } else {
        std::string best = suggest(v.text, declared_names());
        m_diags.error(v.loc, fmt::format("undefined parameter \"${}\"", v.text),
                      best.empty() ? "define it with `param " + v.text + " = VALUE`"
                                   : fmt::format("did you mean \"${}\"?", best));
      }
      return false;
    }
    if (it->second.failed) return false;
    const FileLoc use = v.loc;
    v = it->second.value;
    v.loc = use;          // errors about the value point at the use
    v.text_loc = kNoLoc;  // its text is spelled at the definition, not here
    return true;
  }
  bool ok = true;
  for (Value& el : v.elements) ok = substitute_in(el) && ok;
  return ok;
}

void Params::report_unused() {
  // In file order, as the definitions were read.
  std::vector<std::pair<FileLoc, std::string>> unused;
  for (const auto& [name, def] : m_defs) {
    if (!m_uses.count(name)) unused.emplace_back(def.loc, name);
  }
  std::sort(unused.begin(), unused.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first.file, a.first.line, a.first.column) <
           std::tie(b.first.file, b.first.line, b.first.column);
  });
  for (const auto& [loc, name] : unused) {
    m_diags.warning(loc, fmt::format("parameter \"{}\" is defined but never used", name),
                    fmt::format("use it as ${}, or remove it", name));
  }
}

std::map<std::string, std::string> Params::texts() const {
  std::map<std::string, std::string> out;
  for (const auto& [name, def] : m_defs) out[name] = value_text(def.value);
  return out;
}

}  // namespace glint::scene
