// Light linking through the whole render path: an object with `lights [...]` is lit by those
// lights only (the global ambient and its emission stay), in every shading path, and its
// debug layers report the debug light only when it is linked.
#include <gtest/gtest.h>

#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/render/render.h"
#include "glint/scene/load.h"

namespace glint::render {
namespace {

Scene scene_from(const std::string& text) {
  SourceManager sources;
  Diagnostics diags;
  auto s = scene::load_scene_text("test.glint", text, {}, sources, diags);
  EXPECT_TRUE(s.has_value()) << format_diagnostics(diags, sources);
  return s ? *s : Scene{};
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// Two facing quads, a red light and a green one; LINKS_L and LINKS_R are each object's key.
const char* kScene = R"(glint 1
image  { size 40 20  background [0 0 0] }
camera { projection orthographic  height 2  position [0 0 5]  look_at [0 0 0] }
ambient [0.1 0.1 0.1]
light red   directional { direction [0 0 -1]  diffuse [1 0 0]  specular [0 0 0] }
light green directional { direction [0 0 -1]  diffuse [0 1 0]  specular [0 0 0] }
object left  { plane 1  rotate 90deg [1 0 0]  translate [-1 0 0]  shading MODEL  LINKS_L
               material { ambient [1 1 1]  diffuse [0.5 0.5 0.5] } }
object right { plane 1  rotate 90deg [1 0 0]  translate [1 0 0]  shading MODEL  LINKS_R
               material { ambient [1 1 1]  diffuse [0.5 0.5 0.5] } }
)";

std::string scene_text(const std::string& model, const std::string& left,
                       const std::string& right) {
  return replace_all(replace_all(replace_all(kScene, "MODEL", model), "LINKS_L", left), "LINKS_R",
                     right);
}

class LightLinks : public ::testing::TestWithParam<const char*> {};

TEST_P(LightLinks, EachObjectSeesOnlyItsLights) {
  const FloatImage im =
      render(scene_from(scene_text(GetParam(), "lights [red]", "lights [green]")), {}).image;
  // n.L = 1: colour = ambient 0.1 + 0.5 * the linked light's diffuse.
  const float* l = im.pixel(10, 10);
  const float* r = im.pixel(30, 10);
  EXPECT_FLOAT_EQ(l[0], 0.6f);
  EXPECT_FLOAT_EQ(l[1], 0.1f);
  EXPECT_FLOAT_EQ(l[2], 0.1f);
  EXPECT_FLOAT_EQ(r[0], 0.1f);
  EXPECT_FLOAT_EQ(r[1], 0.6f);
  EXPECT_FLOAT_EQ(r[2], 0.1f);
}

TEST_P(LightLinks, AnEmptyListLeavesAmbientAndEveryLightIsTheDefault) {
  const FloatImage im = render(scene_from(scene_text(GetParam(), "lights []", "")), {}).image;
  const float* l = im.pixel(10, 10);
  const float* r = im.pixel(30, 10);
  EXPECT_FLOAT_EQ(l[0], 0.1f);
  EXPECT_FLOAT_EQ(l[1], 0.1f);
  EXPECT_FLOAT_EQ(r[0], 0.6f);
  EXPECT_FLOAT_EQ(r[1], 0.6f);
}

TEST_P(LightLinks, ReshadeEqualsRender) {
  const Scene a = scene_from(scene_text(GetParam(), "", ""));
  const Scene b = scene_from(scene_text(GetParam(), "lights [green]", "lights [red]"));
  const RenderResult first = render(a, {});
  ASSERT_TRUE(can_reshade(*first.visible, b));
  EXPECT_EQ(reshade(*first.visible, b, {}).pixels, render(b, {}).image.pixels);
}

INSTANTIATE_TEST_SUITE_P(Models, LightLinks,
                         ::testing::Values("flat", "gouraud", "phong", "blinn_phong"));

TEST(LightLinksDebug, TheDebugLightIsReportedWhereItIsLinked) {
  const Scene s = scene_from(scene_text("phong", "lights [red]", "lights [green]"));
  RenderOptions o;
  o.debug_layers = true;
  o.debug_light = 1;  // green
  const FloatImage im = render(s, o).image;
  const int n_dot_l = int(im.channels()) - 3;
  EXPECT_FLOAT_EQ(im.pixel(10, 10)[n_dot_l], 0.0f);  // left: green is not linked
  EXPECT_FLOAT_EQ(im.pixel(30, 10)[n_dot_l], 1.0f);
}

}  // namespace
}  // namespace glint::render
