// Light linking (`lights [key fill]`, SPEC.md 8): indices into Scene::lights, resolved after
// every light is known, scoped inside repetitions, with located errors.
#include <gtest/gtest.h>

#include "glint/scene/load.h"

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

TEST(LightLinks, IndicesOfTheNamedLights) {
  auto l = load(R"(glint 1
light key point { position [0 2 5] }
object a { cube 1  lights [fill "key"] }
object b { cube 1  lights [] }
object c { cube 1 }
light fill directional { direction [0 0 -1] }
)");
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_TRUE(l->diags.items().empty()) << l->errors();
  const auto& o = l->scene->objects;
  ASSERT_TRUE(o[0].lights);
  EXPECT_EQ(*o[0].lights, (std::vector<uint32_t>{0, 1}));  // ascending, whatever the order
  ASSERT_TRUE(o[1].lights);
  EXPECT_TRUE(o[1].lights->empty());  // lit by no light
  EXPECT_FALSE(o[2].lights);          // every light
}

TEST(LightLinks, OneLightPerObjectInARow) {
  auto l = load(R"(glint 1
repeat i 0..2 {
  light spot spot { position [$i*3 4 0]  direction [0 -1 0]  exponent 2^($i+3) }
  object disc { plane 1  translate [$i*3 0 0]  lights [spot] }
}
)");
  ASSERT_TRUE(l->scene) << l->errors();
  for (uint32_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(l->scene->objects[i].lights);
    EXPECT_EQ(*l->scene->objects[i].lights, std::vector<uint32_t>{i});
  }
}

TEST(LightLinks, Errors) {
  auto l = load(R"(glint 1
light key point { position [0 2 5] }
object a { cube 1  lights [kee key key 3] }
object b { cube 1  lights key }
)");
  ASSERT_EQ(l->diags.error_count(), 3u) << l->errors();
  ASSERT_EQ(l->diags.items().size(), 4u);
  const auto& d = l->diags.items();
  EXPECT_EQ(d[0].message, "light \"key\" is listed twice");
  EXPECT_EQ(d[0].loc.column, 36u);  // the second "key"
  EXPECT_EQ(d[1].message, "first listed here");
  EXPECT_EQ(d[2].message, "light name expected, found number 3");
  EXPECT_EQ(d[3].message,
            "\"lights\" expects a list of light names in brackets, found identifier key");
  // `kee` is reported once the lights are known (the object with errors is still resolved).
  auto u =
      load("glint 1\nlight key point { position [0 2 5] }\nobject a { cube 1  lights [kee] }\n");
  ASSERT_EQ(u->diags.error_count(), 1u) << u->errors();
  EXPECT_EQ(u->diags.items()[0].message, "unknown light \"kee\"");
  EXPECT_EQ(u->diags.items()[0].hint, "did you mean \"key\"?");
  EXPECT_EQ(u->diags.items()[0].loc.column, 28u);
}

}  // namespace
}  // namespace glint::scene
