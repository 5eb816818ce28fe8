// scene::expand over every scene of examples/ and tests/spec/: the expanded text builds to the
// same objects (names, meshes, transforms, materials, light links), lights, camera and image.
#include "glint/scene/expand.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "glint/parse/format.h"
#include "glint/parse/parser.h"
#include "glint/scene/load.h"

namespace glint::scene {
namespace {

namespace fs = std::filesystem;

void expect_same_material(const Material& a, const Material& b) {
  EXPECT_EQ(a.ambient, b.ambient);
  EXPECT_EQ(a.diffuse, b.diffuse);
  EXPECT_EQ(a.specular, b.specular);
  EXPECT_EQ(a.emission, b.emission);
  EXPECT_EQ(a.shininess, b.shininess);
}

void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.image.width, b.image.width);
  EXPECT_EQ(a.image.height, b.image.height);
  EXPECT_EQ(a.image.samples, b.image.samples);
  EXPECT_EQ(a.camera.position, b.camera.position);
  EXPECT_EQ(a.camera.look_at, b.camera.look_at);
  EXPECT_EQ(a.camera.fov_y_deg, b.camera.fov_y_deg);
  EXPECT_EQ(a.light_model.ambient, b.light_model.ambient);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (size_t i = 0; i < a.lights.size(); ++i) {
    SCOPED_TRACE(a.lights[i].name);
    EXPECT_EQ(a.lights[i].name, b.lights[i].name);
    EXPECT_EQ(a.lights[i].position, b.lights[i].position);
    EXPECT_EQ(a.lights[i].direction, b.lights[i].direction);
    EXPECT_EQ(a.lights[i].diffuse, b.lights[i].diffuse);
    EXPECT_EQ(a.lights[i].cutoff_deg, b.lights[i].cutoff_deg);
    EXPECT_EQ(a.lights[i].exponent, b.lights[i].exponent);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const Object& x = a.objects[i];
    const Object& y = b.objects[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.model, y.model);
    ASSERT_EQ(bool(x.mesh), bool(y.mesh));
    if (x.mesh) {
      EXPECT_EQ(x.mesh->positions, y.mesh->positions);
      EXPECT_EQ(x.mesh->indices, y.mesh->indices);
    }
    expect_same_material(x.front, y.front);
    ASSERT_EQ(x.back.has_value(), y.back.has_value());
    if (x.back) expect_same_material(*x.back, *y.back);
    EXPECT_EQ(x.shading, y.shading);
    EXPECT_EQ(x.cull, y.cull);
    EXPECT_EQ(x.lights, y.lights);
  }
}

TEST(Expand, EveryExampleAndSpecSceneBuildsTheSameScene) {
  size_t scenes = 0;
  for (const char* dir : {"examples", "tests/spec"}) {
    for (const auto& e : fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / dir)) {
      if (e.path().extension() != ".glint") continue;
      const std::string path = e.path().string();
      SCOPED_TRACE(path);
      SourceManager sm;
      Diagnostics diags;
      const std::optional<Scene> original = load_scene(path, {}, sm, diags);
      ASSERT_TRUE(original) << format_diagnostics(diags, sm);
      const std::optional<std::string> text = expand_scene(path, {}, sm, diags);
      ASSERT_TRUE(text) << format_diagnostics(diags, sm);
      EXPECT_EQ(text->find("param "), std::string::npos);
      EXPECT_EQ(text->find("repeat "), std::string::npos);
      EXPECT_EQ(text->find("include "), std::string::npos);
      EXPECT_EQ(text->find('$'), std::string::npos);
      // Where the original stands, so that relative paths read the same files.
      const std::optional<Scene> expanded = load_scene_text(path, *text, {}, sm, diags);
      ASSERT_TRUE(expanded) << format_diagnostics(diags, sm) << *text;
      expect_same_scene(*original, *expanded);
      EXPECT_TRUE(expanded->params.empty());
      ++scenes;
    }
  }
  EXPECT_GE(scenes, 40u);
}

TEST(Expand, OverridesApplyAndAScopedReferenceNamesItsRepetition) {
  SourceManager sm;
  Diagnostics diags;
  const uint32_t f = sm.add("t.glint",
                            "glint 1\n"
                            "param n = 1\n"
                            "material tile { diffuse 0.5 }\n"
                            "repeat r 0..$n {\n"
                            "  material tile { diffuse [0 0 $r] }\n"
                            "  object a { cube 1  material tile }\n"
                            "}\n"
                            "object b { cube 1  material tile }\n");
  LoadOptions options;
  options.overrides = {{"n", "0"}};
  const ast::Document doc = parse::parse_document(f, sm, diags);
  ASSERT_FALSE(diags.has_errors());
  EXPECT_EQ(parse::write_document(expand(doc, options, sm)),
            "glint 1\n"
            "material tile {\n"
            "  diffuse 0.5\n"
            "}\n"
            "material \"tile[0]\" {\n"
            "  diffuse [0 0 0]\n"
            "}\n"
            "object \"a[0]\" {\n"
            "  cube 1\n"
            "  material \"tile[0]\"\n"
            "}\n"
            "object b {\n"
            "  cube 1\n"
            "  material tile\n"
            "}\n");
}

}  // namespace
}  // namespace glint::scene
