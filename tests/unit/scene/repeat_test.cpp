// `repeat NAME FROM..TO { ... }` (SPEC.md 9, "Repetition"): one body per value, stable
// names, scoped material names, notes naming the repetition, and the repetition budget.
#include <gtest/gtest.h>

#include "glint/scene/load.h"
#include "scene/build_context.h"

namespace glint::scene {
namespace {

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  std::string errors() const { return format_diagnostics(diags, sm); }
};

std::unique_ptr<Loaded> load(const std::string& text) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text("t.glint", text, {}, l->sm, l->diags);
  return l;
}

TEST(Repeat, AShininessRowIsOneBlock) {
  auto l = load(R"(glint 1
repeat i 0..4 {
  object ball {
    icosphere 3
    translate [$i*2.5 0 0]
    material { diffuse [0.8 0.2 0.2]  specular [1 1 1]  shininess 2^($i+2) }
  }
}
)");
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_TRUE(l->diags.items().empty()) << l->errors();
  const auto& objects = l->scene->objects;
  ASSERT_EQ(objects.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const Object& o = objects[size_t(i)];
    EXPECT_EQ(o.name, "ball[" + std::to_string(i) + "]");
    EXPECT_EQ(o.model[3], vec4(2.5f * float(i), 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(o.front.shininess, vec3(float(4 << i)));
  }
  // The five spheres share one mesh.
  EXPECT_EQ(objects[0].mesh, objects[4].mesh);
}

TEST(Repeat, NestedGridsAndScopedMaterials) {
  auto l = load(R"(glint 1
material m { diffuse 0.1 }
repeat row 0..1 {
  material m { diffuse $row }
  repeat col 1..3 {
    object cell { cube 1  translate [$col $row 0]  material m }
  }
}
object plain { cube 1  material m }
)");
  ASSERT_TRUE(l->scene) << l->errors();
  const auto& objects = l->scene->objects;
  ASSERT_EQ(objects.size(), 7u);
  EXPECT_EQ(objects[0].name, "cell[0][1]");
  EXPECT_EQ(objects[5].name, "cell[1][3]");
  EXPECT_EQ(objects[3].model[3], vec4(1.0f, 1.0f, 0.0f, 1.0f));
  // `material m` inside row r means m[r]; outside, the top-level m.
  EXPECT_EQ(objects[0].front.diffuse, vec3(0.0f));
  EXPECT_EQ(objects[5].front.diffuse, vec3(1.0f));
  EXPECT_EQ(objects[6].front.diffuse, vec3(0.1f));
  EXPECT_EQ(scoped_candidates("m", "[1][3]"), (std::vector<std::string>{"m[1][3]", "m[1]", "m"}));
}

TEST(Repeat, ASpotExponentRowBeyondGlsLimit) {
  // Exponents 64 .. 32768: GL stops at 128, glint's models compute c^e at any exponent.
  auto l = load(R"(glint 1
repeat i 0..3 {
  light spot spot { position [$i*3 4 0]  direction [0 -1 0]  cutoff 30deg  exponent 2^($i*3+6) }
}
)");
  ASSERT_TRUE(l->scene) << l->errors();
  ASSERT_EQ(l->scene->lights.size(), 4u);
  EXPECT_EQ(l->scene->lights[3].name, "spot[3]");
  EXPECT_EQ(l->scene->lights[1].exponent, 512.0f);
  EXPECT_EQ(l->scene->lights[3].exponent, 32768.0f);
  EXPECT_EQ(l->scene->lights[3].position, vec3(9.0f, 4.0f, 0.0f));
}

TEST(Repeat, AnErrorNamesItsRepetition) {
  auto l =
      load("glint 1\nrepeat i 0..3 {\n  object o { cube 1  material { shininess 2-$i } }\n}\n");
  ASSERT_EQ(l->diags.error_count(), 1u) << l->errors();
  const auto& d = l->diags.items();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].message, "\"shininess\" must not be negative, found -1");
  EXPECT_EQ(d[1].severity, Severity::note);
  EXPECT_EQ(d[1].message, "in repetition i = 3");
  EXPECT_EQ(d[1].loc.line, 2u);
}

TEST(Repeat, RepetitionsHaveABudget) {
  auto l = load("glint 1\nrepeat a 1..100 { repeat b 1..100 { } }\nrepeat c 0..0 { }\n");
  ASSERT_EQ(l->diags.error_count(), 1u) << l->errors();
  EXPECT_EQ(l->diags.items()[0].message,
            "this repeat makes 100 repetitions, 10100 in the scene; the limit is 10000 "
            "(kMaxRepetitions)");
  EXPECT_EQ(l->diags.items()[0].loc.column, 19u);
}

}  // namespace
}  // namespace glint::scene
