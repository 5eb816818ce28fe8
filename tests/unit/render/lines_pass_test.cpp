// Edge lines and the NPR models through the whole render path: scene text -> build -> render
// (and reshade), with exact pixel values.
#include <gtest/gtest.h>

#include <cmath>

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

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

vec3 rgb(const FloatImage& im, int x, int y) {
  const float* p = im.pixel(x, y);
  return {p[0], p[1], p[2]};
}

// 100 x 100 px over 4 x 4 units: 25 px per unit. The cube [-1, 1]^3 covers pixels 25..74.
const char* kCubeScene = R"(glint 1
image  { size 100 100  background [0 0 0] }
camera { projection orthographic  height 4  position [0 0 5]  look_at [0 0 0] }
ambient [0 0 0]
object box {
  cube 1  translate [0 0 Z]
  material { ambient [0 0 0]  diffuse [0 0 0]  emission [0 0 1] }
  lines { silhouette on  crease off  width 3  color [1 0 0] }
}
OCCLUDER
)";

std::string cube_scene(const std::string& z, const std::string& occluder) {
  return replace(replace(kCubeScene, "Z", z), "OCCLUDER", occluder);
}

TEST(LinesPass, SilhouetteOfAFacingCubeIsDrawnAtFullCoverage) {
  const Scene s = scene_from(cube_scene("0", ""));
  const FloatImage im = render(s, {}).image;
  // The silhouette lies on pixel boundaries x = 25 and x = 75 (and y likewise); 3 px wide, it
  // covers the two pixels either side of the boundary entirely and half of the next.
  for (int y : {30, 50, 70}) {
    for (int x : {24, 25, 74, 75}) {
      EXPECT_EQ(rgb(im, x, y), vec3(1, 0, 0)) << x << "," << y;
      EXPECT_EQ(rgb(im, y, x), vec3(1, 0, 0)) << y << "," << x;
    }
    EXPECT_NEAR(rgb(im, 23, y).r, 0.5f, 1e-6f);  // half covered, over the black background
    EXPECT_NEAR(rgb(im, 26, y).r, 0.5f, 1e-6f);  // half covered, over the blue face
    EXPECT_NEAR(rgb(im, 26, y).b, 0.5f, 1e-6f);
  }
  EXPECT_EQ(rgb(im, 50, 50), vec3(0, 0, 1));  // the face inside: no line
  EXPECT_EQ(rgb(im, 10, 50), vec3(0, 0, 0));  // outside: background
}

TEST(LinesPass, GltfObjectDrawsTheLinesOfItsOverride) {
  // Box.glb's unit cube scaled to [-1, 1]^3 stands where kCubeScene's cube does; the lines
  // come from an override, the emissive material from the entry.
  const std::string dir = std::string(GLINT_SOURCE_DIR) + "/tests/data/gltf/";
  const std::string scene = R"(glint 1
image  { size 100 100  background [0 0 0] }
camera { projection orthographic  height 4  position [0 0 5]  look_at [0 0 0] }
ambient [0 0 0]
gltf box "Box/Box.glb" {
  scale 2
  material { ambient [0 0 0]  diffuse [0 0 0]  specular [0 0 0]  emission [0 0 1] }
  LINES
}
)";
  auto load = [&](const std::string& lines) {
    SourceManager sources;
    Diagnostics diags;
    auto s =
        scene::load_scene_text(dir + "t.glint", replace(scene, "LINES", lines), {}, sources, diags);
    EXPECT_TRUE(s.has_value()) << format_diagnostics(diags, sources);
    return s ? *s : Scene{};
  };
  const FloatImage with = render(load("override \"box/*\" { lines { silhouette on  crease off  "
                                      "width 3  color [1 0 0] } }"),
                                 {})
                              .image;
  const FloatImage without = render(load(""), {}).image;
  for (int y : {30, 50, 70}) {
    for (int x : {24, 25, 74, 75}) {
      EXPECT_EQ(rgb(with, x, y), vec3(1, 0, 0)) << x << "," << y;  // full coverage
      EXPECT_EQ(rgb(with, y, x), vec3(1, 0, 0)) << y << "," << x;
      EXPECT_NE(rgb(without, x, y), vec3(1, 0, 0)) << x << "," << y;
    }
    EXPECT_NEAR(rgb(with, 26, y).r, 0.5f, 1e-6f);  // half covered, over the blue face
    EXPECT_NEAR(rgb(with, 26, y).b, 0.5f, 1e-6f);
  }
  // Away from the silhouette the two images agree exactly.
  for (int y = 30; y < 70; ++y) {
    for (int x = 30; x < 70; ++x) ASSERT_EQ(rgb(with, x, y), rgb(without, x, y)) << x << "," << y;
  }
  EXPECT_EQ(rgb(with, 50, 50), vec3(0, 0, 1));
  EXPECT_EQ(rgb(with, 10, 50), vec3(0, 0, 0));
  EXPECT_EQ(rgb(without, 25, 50), vec3(0, 0, 1));
}

TEST(LinesPass, LinesBehindAnotherObjectAreHidden) {
  // A plane facing the eye at z = 2 covers the whole view: the cube's lines behind it vanish.
  const std::string wall =
      "object wall { plane 1  rotate 90deg [1 0 0]  translate [0 2 0]  scale 3 "
      "material { ambient [0 0 0] diffuse [0 0 0] emission [0 1 0] } }";
  const std::string lines = "lines { silhouette on  crease off  width 3  color [1 0 0] }";
  const FloatImage hidden = render(scene_from(cube_scene("0", wall)), {}).image;
  const FloatImage plain = render(scene_from(replace(cube_scene("0", wall), lines, "")), {}).image;
  ASSERT_EQ(hidden.pixels.size(), plain.pixels.size());
  EXPECT_TRUE(std::equal(hidden.pixels.begin(), hidden.pixels.end(), plain.pixels.begin()));
  EXPECT_NEAR(rgb(hidden, 25, 50).g, 1.0f, 1e-6f);
  EXPECT_EQ(rgb(hidden, 25, 50).r, 0.0f);
  // The same wall behind the cube: the lines are drawn over the cube and the wall.
  const std::string back = replace(wall, "[0 2 0]", "[0 -3 0]");
  const FloatImage shown = render(scene_from(cube_scene("0", back)), {}).image;
  EXPECT_EQ(rgb(shown, 24, 50), vec3(1, 0, 0));
  EXPECT_EQ(rgb(shown, 25, 50), vec3(1, 0, 0));
  EXPECT_EQ(rgb(shown, 10, 50), vec3(0, 1, 0));
}

TEST(LinesPass, NoLinesBlockLeavesTheImageAsBefore) {
  const std::string with = cube_scene("0", "");
  const std::string without =
      replace(with, "lines { silhouette on  crease off  width 3  color [1 0 0] }", "");
  const FloatImage a = render(scene_from(without), {}).image;
  EXPECT_EQ(rgb(a, 24, 50), vec3(0, 0, 0));
  EXPECT_EQ(rgb(a, 25, 50), vec3(0, 0, 1));
}

const char* kBusyLines = R"(glint 1
image  { size 203 157  samples 4  background [0.1 0.2 0.3] }
camera { position [0 1.5 5]  look_at [0 0.3 0]  fov 50deg }
light key point { position [2 4 3] }
lines { silhouette on  crease 30deg  width 1.7  color [0 0 0] }
material a { diffuse [0.8 0.3 0.2]  specular [1 1 1]  shininess 30 }
object s1 { icosphere 3  translate [-1.2 0.8 0]  material a  shading gooch }
object s2 { cube 2  translate [0 0.8 -1]  rotate 30deg [1 1 0]  material a  shading cel
            lines { width 2.5  color [0.9 0.1 0.1] } }
object s3 { torus [24 12 0.6 0.25]  translate [1.3 0.8 0.5]  material a  shading phong
            lines { outline on  silhouette off  crease off  color [0 0 1] } }
object floor { plane 4  scale 3  material a  lines { boundary on  crease off  width 4 } }
)";

TEST(LinesPass, SameImageAtAnyThreadCount) {
  const Scene s = scene_from(kBusyLines);
  RenderOptions one, four;
  one.threads = 1;
  four.threads = 4;
  const FloatImage a = render(s, one).image;
  const FloatImage b = render(s, four).image;
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin()));
  // And the lines are there: the image differs from the one without them.
  const Scene plain = scene_from(replace(kBusyLines, "lines { silhouette on", "//"));
  const FloatImage c = render(plain, one).image;
  EXPECT_FALSE(std::equal(a.pixels.begin(), a.pixels.end(), c.pixels.begin()));
}

TEST(LinesPass, ReshadeDrawsTheLinesToo) {
  const Scene a = scene_from(kBusyLines);
  const Scene b =
      scene_from(replace(replace(kBusyLines, "diffuse [0.8 0.3 0.2]", "diffuse [0.2 0.6 0.9]"),
                         "color [0.9 0.1 0.1]", "color [0.1 0.9 0.1]"));
  const RenderResult first = render(a, {});
  const FloatImage re = reshade(*first.visible, b, {});
  const FloatImage direct = render(b, {}).image;
  ASSERT_EQ(re.pixels.size(), direct.pixels.size());
  EXPECT_TRUE(std::equal(re.pixels.begin(), re.pixels.end(), direct.pixels.begin()));
}

// A plane facing the eye (n = +z) over the whole view, lit by directional lights whose
// direction is set per test: every pixel shows the same hand-computable colour.
const char* kFacingPlane = R"(glint 1
image  { size 16 16 }
camera { projection orthographic  height 4  position [0 0 5]  look_at [0 0 0] }
ambient [0 0 0]
LIGHTS
object p { plane 1  rotate 90deg [1 0 0]  scale 3  shading SHADING  material { MATERIAL } }
)";

vec3 facing_plane_colour(const std::string& lights, const std::string& shading,
                         const std::string& material) {
  std::string t = replace(replace(replace(kFacingPlane, "LIGHTS", lights), "SHADING", shading),
                          "MATERIAL", material);
  const FloatImage im = render(scene_from(t), {}).image;
  const vec3 c = rgb(im, 8, 8);
  EXPECT_EQ(rgb(im, 0, 0), c);
  EXPECT_EQ(rgb(im, 15, 15), c);
  return c;
}

void expect_near(vec3 a, vec3 b) {
  EXPECT_NEAR(a.r, b.r, 1e-6f);
  EXPECT_NEAR(a.g, b.g, 1e-6f);
  EXPECT_NEAR(a.b, b.b, 1e-6f);
}

// l = (0, 0.6, 0.8): n.l = 0.8 for the first light; l = +z: n.l = 1 for the second.
const char* kTwoLights =
    "light a directional { direction [0 -0.6 -0.8]  diffuse [0.5 0.5 0.5] }\n"
    "light b directional { direction [0 0 -1]  diffuse [0.25 0.25 0.25] }";

TEST(NprRender, GoochLectureFormTwoLights) {
  const vec3 warm(0.9f, 0.6f, 0.2f), cool(0.1f, 0.2f, 0.6f);
  // Lights add: 0.5·(0.9 warm + 0.1 cool) + 0.25·(1 warm + 0 cool).
  const vec3 expected = 0.5f * (0.9f * warm + 0.1f * cool) + 0.25f * warm;
  expect_near(facing_plane_colour(kTwoLights, "gooch", "warm [0.9 0.6 0.2]  cool [0.1 0.2 0.6]"),
              expected);
  expect_near(expected, vec3(0.635f, 0.43f, 0.17f));
}

TEST(NprRender, GoochPaperForm) {
  // k_cool = (0, 0, 0.5) + 0.1·kd, k_warm = (0.3, 0.3, 0) + 0.7·kd, kd = (0.5, 0.25, 1).
  const vec3 kd(0.5f, 0.25f, 1.0f);
  const vec3 cool = vec3(0, 0, 0.5f) + 0.1f * kd, warm = vec3(0.3f, 0.3f, 0) + 0.7f * kd;
  const vec3 expected = 0.5f * (0.9f * warm + 0.1f * cool) + 0.25f * warm;
  expect_near(facing_plane_colour(kTwoLights, "gooch",
                                  "diffuse [0.5 0.25 1]  k_blue 0.5  k_yellow 0.3  alpha 0.1  "
                                  "beta 0.7"),
              expected);
}

TEST(NprRender, CelBands) {
  // Light a: x = 0.8, band floor(0.8·3) = 2, kd·2/3; light b: x = 1, band 3, kd·3/3.
  const vec3 kd(0.9f, 0.6f, 0.3f);
  const vec3 expected = 0.5f * kd * (2.0f / 3.0f) + 0.25f * kd;
  expect_near(
      facing_plane_colour(kTwoLights, "cel", "diffuse [0.9 0.6 0.3]  ambient [0 0 0]  bands 3"),
      expected);
}

TEST(NprRender, CelPalette) {
  // Light a: x = 0.8 is in band 1 of [0.5 0.9]; light b: x = 1 in band 2.
  const vec3 expected = 0.5f * vec3(0.2f, 0.3f, 0.4f) + 0.25f * vec3(1.0f);
  expect_near(facing_plane_colour(kTwoLights, "cel",
                                  "ambient [0 0 0]  thresholds [0.5 0.9]  "
                                  "palette [[0.1 0.1 0.1] [0.2 0.3 0.4] [1 1 1]]"),
              expected);
}

// A cel sphere (2 bands, k_d = 1, no ambient or highlight) lit from +x, seen orthographically:
// on the centre row n.l = n_x = X/R, so the band edge at n.l = 0.5 crosses the row at
// X = R/2, and the footprint w = |dx/dpx| + |dx/dpy| is about 1/R_px: the edge is a ramp about
// one pixel wide. Band 0 is 0, band 1 is 0.5; R_px = 29.
const char* kCelSphere = R"(glint 1
image  { size 64 64  background [0.9 0.9 0.9] }
camera { projection orthographic  height 2.2  position [0 0 5]  look_at [0 0 0] }
ambient [0 0 0]
light key directional { direction [-1 0 0]  specular [0 0 0] }
object s { icosphere 4  shading cel
           material { ambient [0 0 0]  diffuse [1 1 1]  specular [0 0 0]  bands 2 } }
)";

TEST(NprRender, CelBandEdgeSpansAboutOnePixel) {
  const FloatImage im = render(scene_from(kCelSphere), {}).image;
  for (int y : {30, 32, 34}) {
    int dark = 0, ramp = 0, lit = 0;
    for (int x = 0; x < 64; ++x) {
      const float v = rgb(im, x, y).r;
      if (v == 0.9f) continue;  // background
      EXPECT_GE(v, 0.0f);
      EXPECT_LE(v, 0.5f);
      if (v < 1e-4f)
        ++dark;
      else if (v > 0.5f - 1e-4f)
        ++lit;
      else
        ++ramp;
    }
    EXPECT_GE(ramp, 1) << "row " << y;
    EXPECT_LE(ramp, 3) << "row " << y;
    EXPECT_GT(dark, 20) << "row " << y;
    EXPECT_GT(lit, 5) << "row " << y;
  }
}

TEST(NprRender, CelSmoothEdgesSameAtAnyThreadCountAndOnReshade) {
  const Scene a = scene_from(kCelSphere);
  RenderOptions one, four;
  one.threads = 1;
  four.threads = 4;
  const RenderResult first = render(a, one);
  const FloatImage b = render(a, four).image;
  ASSERT_EQ(first.image.pixels.size(), b.pixels.size());
  EXPECT_TRUE(std::equal(first.image.pixels.begin(), first.image.pixels.end(), b.pixels.begin()));
  const Scene c = scene_from(replace(kCelSphere, "diffuse [1 1 1]", "diffuse [0.2 0.7 0.4]"));
  const FloatImage re = reshade(*first.visible, c, {});
  const FloatImage direct = render(c, {}).image;
  ASSERT_EQ(re.pixels.size(), direct.pixels.size());
  EXPECT_TRUE(std::equal(re.pixels.begin(), re.pixels.end(), direct.pixels.begin()));
}

}  // namespace
}  // namespace glint::render
