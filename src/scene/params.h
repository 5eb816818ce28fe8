// The scene's parameters: `param NAME = VALUE` definitions in file order, `--set NAME=VALUE`
// overrides (lexed as scene values), `$NAME` substitution, and the warning for a parameter
// that nothing uses. Private to scene/.
#pragma once

#include <map>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/build.h"

namespace glint::scene {

class Params {
 public:
  // Collects the declared names and the `$` uses of `doc`, and parses the overrides (errors
  // for one that names no parameter or is given twice).
  Params(const ast::Document& doc, const LoadOptions& options, SourceManager& sources,
         Diagnostics& diags);

  // `param NAME = VALUE` (values[0] the name, values[1] the value).
  void define(const ast::Entry& e);
  // Replaces every $ref in `v` by its parameter's value (located at the use). False after an
  // error (undefined, or used before its definition).
  bool substitute(ast::Value& v);
  // A warning at the name of each parameter that no `$NAME` in the scene refers to.
  void report_unused();
  // Resolved values (after --set) as text, e.g. "32" or "[1 0 0]", for metadata.
  std::map<std::string, std::string> texts() const;

 private:
  struct Def {
    ast::Value value;  // resolved (no $refs left)
    FileLoc loc;       // of the name in the definition (or in the --set text)
  };

  std::vector<std::string> declared_names() const;
  void parse_overrides(const LoadOptions& options);

  SourceManager& m_sources;
  Diagnostics& m_diags;
  std::map<std::string, FileLoc> m_declared;
  std::map<std::string, size_t> m_uses;  // `$NAME` written anywhere, outside its own definition
  std::map<std::string, Def> m_overrides;
  std::map<std::string, Def> m_defs;
};

}  // namespace glint::scene
