// Identifier parameters as menus: which params are used as an enumerated key's value, and
// how the parameter list reports them.
#include "glint/serve/param_choices.h"

#include <gtest/gtest.h>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/parser.h"
#include "glint/serve/server.h"

namespace glint::serve {
namespace {

std::map<std::string, std::vector<std::string>> choices_of(const std::string& text) {
  SourceManager sources;
  Diagnostics diags;
  const uint32_t file = sources.add("test.glint", text);
  const ast::Document doc = parse::parse_document(file, sources, diags);
  EXPECT_FALSE(diags.has_errors()) << format_diagnostics(diags, sources);
  return param_choices(doc);
}

TEST(ParamChoices, AParamUsedAsAnEnumeratedKeysValueTakesItsWords) {
  const auto choices = choices_of(
      "glint 1\n"
      "param model = phong\n"
      "param faces = back\n"
      "param k = 0.5\n"
      "param tint = [1 0 0]\n"
      "param name = red\n"
      "camera { projection perspective }\n"
      "material red { diffuse $tint  shininess $k }\n"
      "object a { icosphere 1  material $name  shading $model  cull $faces }\n"
      "object b { icosphere 1  shading $model  cull none }\n");
  using W = std::vector<std::string>;
  const std::map<std::string, W> want = {
      {"faces", W{"none", "back", "front"}},
      {"model", W{"flat", "flat_provoking", "gouraud", "phong", "blinn_phong", "gooch", "cel"}}};
  EXPECT_EQ(choices, want);
}

TEST(ParamChoices, InsideNestedBlocks) {
  const auto choices = choices_of(
      "glint 1\n"
      "param p = orthographic\n"
      "param w = angle\n"
      "camera { projection $p }\n"
      "repeat i 0..1 { object o { mesh { positions [[0 0 0] [1 0 0] [0 1 0]]  indices [0 1 2]  "
      "weighting $w } } }\n");
  ASSERT_EQ(choices.size(), 2u) << testing::PrintToString(choices);
  EXPECT_EQ(choices.at("p"), (std::vector<std::string>{"perspective", "orthographic"}));
  EXPECT_EQ(choices.at("w"), (std::vector<std::string>{"uniform", "area", "angle"}));
}

TEST(ParamChoices, TheListShowsAMenuOnlyForAValueOfTheSet) {
  const std::map<std::string, std::vector<std::string>> choices = {{"model", {"flat", "phong"}},
                                                                   {"other", {"flat", "phong"}}};
  EXPECT_EQ(params_json({{"model", "phong"}, {"other", "cel"}}, choices),
            R"([{"name":"model","value":"phong","kind":"choice","choices":["flat","phong"]},)"
            R"({"name":"other","value":"cel","kind":"text"}])");
}

}  // namespace
}  // namespace glint::serve
