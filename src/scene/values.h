// Typed reading of one AST value for the builder: numbers, ranges, angles, vectors, colours,
// names, on/off and enumerated words, each reporting its own located error. Knows no keys
// and no blocks (the block builders do); values arrive with their $parameters substituted.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/math.h"
#include "glint/parse/ast.h"
#include "glint/scene/enum_words.h"

namespace glint::scene {

// `number 4`, `string "a"`, `identifier foo`, `a vector of 3`, `$name`: for messages.
std::string describe(const ast::Value& v);
// `a, b, c`
std::string quoted_list(const std::vector<std::string>& words);
// The shortest text that reads back to the same double.
std::string fmt_num(double d);
// A value as the user would write it (for image metadata): 32, [0.1 0.2 0.3], "a.png", phong.
// Numbers print in the shortest form that reads back to the same double.
std::string value_text(const ast::Value& v);
// The location of bytes [offset, offset + length) of string value `v`'s text: exact when the
// string is spelled where it is used (escapes included), else all of `v`.
FileLoc string_loc(const ast::Value& v, size_t offset, size_t length);

// Stores a value that was read without error.
template <typename T>
void set(std::optional<T> v, T& out) {
  if (v) out = *v;
}

class Values {
 public:
  explicit Values(Diagnostics& diags) : m_diags(diags) {}

  void type_error(const ast::Value& v, std::string_view key, std::string_view expected,
                  std::string hint = {});

  std::optional<double> number(const ast::Value& v, std::string_view key);
  std::optional<double> number_in(const ast::Value& v, std::string_view key, double lo, double hi);
  std::optional<double> positive(const ast::Value& v, std::string_view key);
  std::optional<int> integer(const ast::Value& v, std::string_view key, int lo, int hi);
  // An angle in degrees; a number without deg/rad is an error (45 could be either).
  std::optional<double> angle_deg(const ast::Value& v, std::string_view key);
  std::optional<vec3> vector3(const ast::Value& v, std::string_view key, bool scalar_ok,
                              std::string_view what = "[X Y Z]");
  // A colour or coefficient triple: a number means [x x x]; every component >= 0.
  std::optional<vec3> rgb(const ast::Value& v, std::string_view key);
  std::optional<vec3> nonzero_direction(const ast::Value& v, std::string_view key);
  std::optional<std::string> string_value(const ast::Value& v, std::string_view key);
  // A name: identifier or string; `what` is "light", "object", "material".
  std::optional<std::string> name_value(const ast::Value& v, std::string_view what);
  std::optional<bool> boolean(const ast::Value& v, std::string_view key);
  std::optional<std::vector<vec3>> vec3_list(const ast::Value& v, std::string_view key,
                                             size_t max_entries);

  // One word of `table`, matched by the word itself (never by position).
  template <typename E, size_t N>
  std::optional<E> choice(const ast::Value& v, const EnumTable<E, N>& table) {
    std::vector<std::string> words;
    for (const EnumWord<E>& w : table.words) words.emplace_back(w.word);
    if (v.kind == ast::ValueKind::identifier) {
      for (const EnumWord<E>& w : table.words) {
        if (w.word == v.text) return w.value;
      }
    }
    unknown_word(v, table.key, table.what, words);
    return std::nullopt;
  }

  Diagnostics& diags() { return m_diags; }
  // Parameter names, for the hint at an identifier that names one (`shininess s` -> `$s`).
  void set_param_names(std::vector<std::string> names) { m_param_names = std::move(names); }

 private:
  bool fits_float(const ast::Value& v, std::string_view key);
  void unknown_word(const ast::Value& v, std::string_view key, std::string_view what,
                    const std::vector<std::string>& words);

  Diagnostics& m_diags;
  std::vector<std::string> m_param_names;
};

}  // namespace glint::scene
