// Arithmetic in values and parameters (SPEC.md 2.4): evaluated by the one expression
// language of scene/expression.h, located errors inside the expression, integers, and the
// budget on parameter expansion.
#include <gtest/gtest.h>

#include "glint/scene/load.h"
#include "scene/params.h"

namespace glint::scene {
namespace {

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  std::string errors() const { return format_diagnostics(diags, sm); }
};

std::unique_ptr<Loaded> load(const std::string& text, LoadOptions options = {}) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text("t.glint", text, options, l->sm, l->diags);
  return l;
}

TEST(Arithmetic, ValuesAndParams) {
  auto l = load(R"(glint 1
param base = 4
param s = 2*$base
param k = 3
param offset = [$k*2.5 (1 + 2) -$k]
light key point { position $offset }
object ball {
  icosphere $k-1
  translate [$k*2.5 0 0]
  material { shininess 2^$k  diffuse [0.8 0.2 $s/10] specular (1 - 0.75) }
}
)");
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_TRUE(l->diags.items().empty()) << l->errors();
  const Scene& s = *l->scene;
  EXPECT_EQ(s.params.at("s"), "8");
  EXPECT_EQ(s.params.at("offset"), "[7.5 3 -3]");
  EXPECT_EQ(s.lights[0].position, vec3(7.5f, 3.0f, -3.0f));
  const Object& o = s.objects[0];
  EXPECT_EQ(o.model[3], vec4(7.5f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(o.front.shininess, vec3(8.0f));
  EXPECT_EQ(o.front.diffuse, vec3(0.8f, 0.2f, 0.8f));
  EXPECT_EQ(o.front.specular, vec3(0.25f));
  EXPECT_EQ(o.mesh->triangle_count(), 320u);  // icosphere 2: 20 * 4^2
}

TEST(Arithmetic, AngleUnitAfterTheGroupAndOverrides) {
  LoadOptions options;
  options.overrides.push_back({"k", "2*5"});
  auto l = load(R"(glint 1
param k = 1
object o { cube 1 rotate ($k*9)deg [0 0 1] }
)",
                options);
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_EQ(l->scene->params.at("k"), "10");
  const mat4& m = l->scene->objects[0].model;
  EXPECT_NEAR(m[0][0], std::cos(glm::radians(90.0f)), 1e-6);
  EXPECT_NEAR(m[0][1], 1.0f, 1e-6);
}

TEST(Arithmetic, IntegersStayIntegers) {
  // Whole results of integer operands are integers; 8/2 is, 2.0*2 and 5/2 are not.
  auto ok = load("glint 1\nparam k = 2\nobject o { icosphere 8/2-$k }\n");
  ASSERT_TRUE(ok->scene) << ok->errors();
  EXPECT_EQ(ok->scene->objects[0].mesh->triangle_count(), 320u);
  for (const char* v : {"2.0*1", "5/2"}) {
    auto l = load(std::string("glint 1\nobject o { icosphere ") + v + " }\n");
    ASSERT_EQ(l->diags.error_count(), 1u) << v;
    EXPECT_EQ(l->diags.items()[0].message,
              std::string("\"icosphere\" expects an integer, found number ") +
                  (v[0] == '2' ? "2" : "2.5"));
  }
}

TEST(Arithmetic, ErrorsAreLocatedInsideTheExpression) {
  auto l = load("glint 1\nparam s = 3\nparam v = [1 2]\nambient [(1 +* 2) 2*s $v*2]\n");
  ASSERT_EQ(l->diags.error_count(), 3u) << l->errors();
  const auto& d = l->diags.items();
  EXPECT_EQ(d[0].message, "unexpected \"*\" in expression");
  EXPECT_EQ(d[0].loc.line, 4u);
  EXPECT_EQ(d[0].loc.column, 14u);
  EXPECT_EQ(d[1].message, "unknown name \"s\" in expression");
  EXPECT_EQ(d[1].hint, "did you mean \"$s\"?");
  EXPECT_EQ(d[1].loc.column, 21u);
  EXPECT_EQ(d[2].message, "$v is a vector of 2 here; arithmetic takes plain numbers");
  EXPECT_EQ(d[2].loc.column, 23u);
  EXPECT_EQ(d[2].loc.length, 2u);
}

TEST(Arithmetic, UsesInsideExpressionsCount) {
  // $a is used only inside an expression: no "never used" warning.
  auto l = load("glint 1\nparam a = 1\nambient ($a/10)\n");
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_TRUE(l->diags.items().empty()) << l->errors();
}

TEST(Arithmetic, ParameterExpansionHasABudget) {
  // Each level doubles: p19 would hold 2^20 - 1 values.
  std::string text = "glint 1\nparam p0 = 1\n";
  for (int i = 1; i <= 24; ++i) {
    text += "param p" + std::to_string(i) + " = [$p" + std::to_string(i - 1) + " $p" +
            std::to_string(i - 1) + "]\n";
  }
  text += "ambient $p24\n";
  auto l = load(text);
  // One error: the later parameters and uses fail quietly.
  ASSERT_EQ(l->diags.error_count(), 1u) << l->errors();
  const Diagnostic& d = l->diags.items()[0];
  // p1..p18 added 2 * (2^19 - 2) - 36 values; p19 adds 2 * (2^19 - 1).
  EXPECT_EQ(d.loc.line, 21u);
  EXPECT_EQ(d.loc.column, 13u);
  EXPECT_EQ(d.message,
            "$parameters here expand to 1048574 values, 2097110 in the scene with the uses "
            "before; the limit is 1048576 (kMaxParamExpansion)");
}

}  // namespace
}  // namespace glint::scene
