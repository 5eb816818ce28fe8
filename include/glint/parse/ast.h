// The syntax tree of a .glint file: a uniform tree of entries (`key value... [{ ... }]`) in
// which every node keeps its FileLoc. Produced by parse/, read by scene/build. Holds no
// meaning: which keys exist and what their values mean is the builder's business, apart from
// the arity table the parser needs to split entries (parse/schema.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "glint/core/file_loc.h"

namespace glint::ast {

// `expression`: arithmetic (`2*$base`), evaluated by the builder into a number; `text` holds
// it as written, `text_loc` where it is spelled, `unit` an angle suffix after `)`.
enum class ValueKind { number, string, identifier, vector, param_ref, expression };
enum class Unit { none, deg, rad };

struct Value {
  ValueKind kind = ValueKind::number;
  FileLoc loc = kNoLoc;
  double number = 0.0;          // number
  Unit unit = Unit::none;       // number with an angle suffix: 45deg, 0.5rad
  bool is_integer = false;      // number written without '.', exponent or unit
  std::string text;             // string contents, identifier, or param name (without '$')
  std::vector<Value> elements;  // vector: `[a b c]`
  // string: where `text` is spelled (the byte after the opening quote), and the offsets in
  // `text` of the bytes written as two-byte escapes (`\n`), so that a location inside the
  // string needs no second look at the source. kNoLoc when the text is not spelled at `loc`
  // (a $parameter's value at its use).
  FileLoc text_loc = kNoLoc;
  std::vector<uint32_t> escapes;
};

struct Block;

// `key value value ... { block }`; at top level also `param name = value`, and `include
// "PATH"` (values[0] the path) when the parser was asked not to expand includes.
struct Entry {
  std::string key;
  FileLoc loc = kNoLoc;       // of the key
  FileLoc last_loc = kNoLoc;  // of its last token before the block (for `glint format`)
  std::vector<Value> values;
  std::unique_ptr<Block> block;  // null when the entry has no `{ ... }`
  // The parser reported an error in this entry (wrong arity, missing block). The builder
  // counts it as present but does not report on its values again.
  bool malformed = false;
};

struct Block {
  FileLoc open_loc = kNoLoc;   // the `{` (or the file start for the root)
  FileLoc close_loc = kNoLoc;  // the `}` (or end of file)
  std::vector<Entry> entries;
};

// A whole parsed scene, includes expanded in place.
struct Document {
  uint32_t file = 0;  // the main file in the SourceManager
  int version = 0;
  Block root;
};

}  // namespace glint::ast
