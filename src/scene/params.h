// The scene's parameters: `param NAME = VALUE` definitions in file order, `--set NAME=VALUE`
// overrides (lexed as scene values), `$NAME` substitution with its size budget, the
// evaluation of expressions (`2*$base`, through scene/expression.h), and the warning for a
// parameter that nothing uses. Private to scene/.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"

namespace glint::scene {

// Values that `$NAME` substitution may create in one document, all uses together (a vector
// and each element count one). A parameter made of parameters doubles with each level
// (`param b = [$a $a]`), so 30 lines would ask for a billion. 1M values (~140 MB of syntax
// tree, well under a second) is far beyond any hand-written use; a mesh that large belongs
// in a glTF file.
inline constexpr uint64_t kMaxParamExpansion = uint64_t(1) << 20;

class Params {
 public:
  // Collects the declared names and the `$` uses of `doc`, and parses the overrides (errors
  // for one that names no parameter or is given twice).
  Params(const ast::Document& doc, const LoadOptions& options, SourceManager& sources,
         Diagnostics& diags);

  // `param NAME = VALUE` (values[0] the name, values[1] the value).
  void define(const ast::Entry& e);
  // Replaces every $ref in `v` by its parameter's value (located at the use) and every
  // expression by its number. False after an error (undefined, used before its definition,
  // over kMaxParamExpansion, an expression that does not evaluate).
  bool substitute(ast::Value& v);
  // Binds `name` to `value` until unbind(name): the variable of a `repeat`. Shadows nothing
  // (the builder checks that no parameter has the name).
  void bind(const std::string& name, ast::Value value, FileLoc loc);
  void unbind(const std::string& name);
  bool defined(const std::string& name) const { return m_defs.count(name) != 0; }
  // A warning at the name of each parameter that no `$NAME` in the scene refers to.
  void report_unused();
  // Resolved values (after --set) as text, e.g. "32" or "[1 0 0]", for metadata.
  std::map<std::string, std::string> texts() const;
  // The names of the `param` lines, sorted.
  std::vector<std::string> declared_names() const;

 private:
  struct Def {
    ast::Value value;     // resolved (no $refs left)
    FileLoc loc;          // of the name in the definition (or in the --set text)
    uint64_t nodes = 1;   // values in `value`, vectors and their elements each counting one
    bool failed = false;  // over the budget: uses fail without another error
  };

  void parse_overrides(const LoadOptions& options);
  // False (with an error at `v`) when substituting `v` would go over kMaxParamExpansion.
  bool within_budget(const ast::Value& v);
  bool substitute_in(ast::Value& v);
  bool evaluate(ast::Value& v);

  SourceManager& m_sources;
  Diagnostics& m_diags;
  std::map<std::string, FileLoc> m_declared;
  std::map<std::string, size_t> m_uses;  // `$NAME` written anywhere, outside its own definition
  std::map<std::string, Def> m_overrides;
  std::map<std::string, Def> m_defs;
  uint64_t m_expanded = 0;  // values created by substitution so far
};

}  // namespace glint::scene
