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
  std::string_view usage;              // shown in hints: `size WIDTH HEIGHT`; `KEY NAME ...`
                                       // when its first value is a name (parser's hints)
  bool repeatable = false;             // transforms may appear several times
  bool name_list = false;              // its vector holds names: `lights [key "fill"]`
};

struct BlockSchema {
  std::string_view name;  // for messages: "camera block", "top level"
  std::span<const KeySpec> keys;

  const KeySpec* find(std::string_view key) const;
  std::vector<std::string> key_names() const;
};

// An OpenGL name that users of GL's lighting write where glint has a key of its own
// (`spot_direction`, `GL_SHININESS`), for the unknown-key hint.
struct GlKeyName {
  std::string_view gl;         // as GL spells it: "GL_SPOT_DIRECTION"
  std::string_view key;        // glint's key: "direction"
  std::string_view home;       // where that key is written: "light blocks"
  std::string_view note = {};  // how glint's key differs, when it does
};

// The GL name `word` means, or null: GL_ names (GL_SHININESS, gl_diffuse) case-insensitively
// with or without the prefix where the bare name is not a glint key itself (spot_direction,
// constant_attenuation, light_model_two_side).
const GlKeyName* gl_key_name(std::string_view word);

// The top level of a file. `glint`, `param`, `include` and `repeat` are listed too; the
// parser handles their special syntax (`glint 1`, `param NAME = VALUE`, `include "path"`,
// `repeat NAME FROM..TO { ... }`, whose body takes light, material, object and repeat).
const BlockSchema& root_schema();

}  // namespace glint::parse
