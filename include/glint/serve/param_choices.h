// Which scene parameters are identifiers from a known set, for the preview's menus: a `param`
// used as the value of an enumerated key (`shading $model`, also cull, normals, projection,
// weighting, sphere_normals), anywhere in the scene or its includes, can take that key's
// words (format/SPEC.md, "Live preview"). Reads the parsed document only; builds nothing.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "glint/parse/ast.h"

namespace glint::serve {

// Parameter name -> the words of the first enumerated key it is the value of, in the key's
// table order (glint/scene/enum_words.h: for shading, flat flat_provoking gouraud phong blinn_phong
// gooch cel).
std::map<std::string, std::vector<std::string>> param_choices(const ast::Document& doc);

// The same for the scene file at `path` (parsed with its includes; a file that does not
// parse gives what its parsed part says).
std::map<std::string, std::vector<std::string>> param_choices(const std::string& path);

}  // namespace glint::serve
