// `repeat NAME FROM..TO { ... }`: rows and grids of lights, materials and objects that differ
// by a value. The body is built once per integer from FROM to TO (both included) with $NAME
// bound to it; what it defines is named with the value appended (`ball[2]`, `cell[1][3]`),
// and an error inside a repetition is followed by a note naming it.
#include <fmt/format.h>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

std::vector<std::string> scoped_candidates(const std::string& name, const std::string& scope) {
  std::vector<std::string> out;
  std::string s = scope;
  while (true) {
    out.push_back(name + s);
    if (s.empty()) return out;
    s.erase(s.rfind('['));
  }
}

namespace {

// Bounds of a range: integers well inside int, so that TO - FROM + 1 cannot overflow.
constexpr int kMaxRangeBound = 1000000;

void body(const ast::Entry& block, BuildContext& cx) {
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    r.use(e);
    if (e.key == "light") {
      build_light(e, cx);
    } else if (e.key == "material") {
      build_named_material(e, cx);
    } else if (e.key == "object") {
      build_object(e, cx);
    } else if (e.key == "repeat") {
      build_repeat(e, cx);
    } else {
      cx.diags.error(e.loc, fmt::format("internal: key \"{}\" in repeat has no builder", e.key));
    }
  }
  r.finish();
}

}  // namespace

void build_repeat(const ast::Entry& block, BuildContext& cx) {
  // After the budget error nothing more is repeated (and reported).
  if (block.malformed || block.values.size() != 3 || cx.repetitions > kMaxRepetitions) return;
  const ast::Value& name = block.values[0];
  if (cx.params.defined(name.text)) {
    cx.diags.error(name.loc,
                   fmt::format("repeat variable \"{}\" hides a parameter of that name", name.text),
                   "give the repetition a name of its own");
    return;
  }
  auto from_v = cx.header_value(block, 1);
  auto to_v = cx.header_value(block, 2);
  std::optional<int> from =
      from_v ? cx.values.integer(*from_v, "repeat", -kMaxRangeBound, kMaxRangeBound) : std::nullopt;
  std::optional<int> to =
      to_v ? cx.values.integer(*to_v, "repeat", -kMaxRangeBound, kMaxRangeBound) : std::nullopt;
  if (!from || !to) return;
  if (*to < *from) {
    cx.diags.error(to_v->loc, fmt::format("repeat range {}..{} is empty", *from, *to),
                   "a range counts up and includes both ends: 0..4 is 5 repetitions");
    return;
  }
  const uint64_t count = uint64_t(*to - *from) + 1;
  if (cx.repetitions + count > kMaxRepetitions) {
    cx.diags.error(block.loc,
                   fmt::format("this repeat makes {} repetitions, {} in the scene; the limit is {} "
                               "(kMaxRepetitions)",
                               count, cx.repetitions + count, kMaxRepetitions),
                   "use fewer or coarser rows; nested repeats multiply");
    cx.repetitions = kMaxRepetitions + 1;
    return;
  }
  cx.repetitions += count;
  const std::string outer_scope = cx.name_scope;
  for (int i = *from; i <= *to; ++i) {
    ast::Value value;
    value.kind = ast::ValueKind::number;
    value.number = double(i);
    value.is_integer = true;
    value.text = fmt::format("{}", i);
    value.loc = name.loc;
    cx.params.bind(name.text, value, name.loc);
    cx.name_scope = fmt::format("{}[{}]", outer_scope, i);
    const size_t errors_before = cx.diags.error_count();
    body(block, cx);
    if (cx.diags.error_count() != errors_before) {
      cx.diags.note(block.loc, fmt::format("in repetition {} = {}", name.text, i));
    }
    cx.params.unbind(name.text);
  }
  cx.name_scope = outer_scope;
}

}  // namespace glint::scene
