// Which keys each block of a .glint file accepts, how many values follow each key and whether
// a `{ ... }` block may follow: the arity table the parser needs to split several entries on
// one line (`size 800 600  samples 4`). Holds no meaning and no defaults (scene/build does).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint::parse {

enum class BlockRule {
  none,      // `key v1 .. vN`
  required,  // `key v1 .. vN { ... }`
  instead,   // either `key v1 .. vN` or `key { ... }` (object `material NAME` or inline)
};

struct BlockSchema;

struct KeySpec {
  std::string_view key;
  int arity = 0;  // values after the key
  BlockRule block = BlockRule::none;
  const BlockSchema* child = nullptr;  // the block's schema when `block` is not none
  std::string_view usage;              // shown in hints: `size WIDTH HEIGHT`
  bool repeatable = false;             // transforms may appear several times
  bool name_list = false;              // its vector holds names: `lights [key "fill"]`
};

struct BlockSchema {
  std::string_view name;  // for messages: "camera block", "top level"
  std::span<const KeySpec> keys;

  const KeySpec* find(std::string_view key) const;
  std::vector<std::string> key_names() const;
};

// The top level of a file. `glint`, `param`, `include` and `repeat` are listed too; the
// parser handles their special syntax (`glint 1`, `param NAME = VALUE`, `include "path"`,
// `repeat NAME FROM..TO { ... }`, whose body takes light, material, object and repeat).
const BlockSchema& root_schema();

}  // namespace glint::parse
