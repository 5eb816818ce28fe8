#include "glint/scene/build.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

#include "glint/scene/load.h"

namespace glint::scene {
namespace {

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  std::string errors() const { return format_diagnostics(diags, sm); }
  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.items()) {
      if (d.severity == Severity::error) out.push_back(d.message);
    }
    return out;
  }
};

std::unique_ptr<Loaded> load(const std::string& text, LoadOptions options = {}) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text("t.glint", text, options, l->sm, l->diags);
  return l;
}

void expect_vec(vec3 a, vec3 b) {
  EXPECT_FLOAT_EQ(a.x, b.x);
  EXPECT_FLOAT_EQ(a.y, b.y);
  EXPECT_FLOAT_EQ(a.z, b.z);
}

void expect_mat(const mat4& a, const mat4& b, float eps = 1e-6f) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
  }
}

TEST(Build, Defaults) {
  auto l = load("glint 1\n");
  ASSERT_TRUE(l->scene) << l->errors();
  const Scene& s = *l->scene;
  EXPECT_EQ(s.source_path, "t.glint");
  EXPECT_EQ(s.image.width, 640);
  EXPECT_EQ(s.image.height, 480);
  EXPECT_EQ(s.image.samples, 1);
  expect_vec(s.image.background, vec3(0.0f));
  EXPECT_EQ(s.camera.projection, Projection::perspective);
  expect_vec(s.camera.position, vec3(0, 0, 5));
  expect_vec(s.camera.look_at, vec3(0));
  expect_vec(s.camera.up, vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(s.camera.fov_y_deg, 45.0f);
  EXPECT_FLOAT_EQ(s.camera.ortho_height, 2.0f);
  EXPECT_FLOAT_EQ(s.camera.near_plane, 0.1f);
  EXPECT_FLOAT_EQ(s.camera.far_plane, 100.0f);
  expect_vec(s.light_model.ambient, vec3(0.2f));
  EXPECT_FALSE(s.light_model.two_sided);
  EXPECT_FALSE(s.light_model.local_viewer);
  EXPECT_TRUE(s.light_model.clamp);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.objects.empty());
  EXPECT_EQ(s.output.path, "");
  EXPECT_EQ(s.output.bit_depth, 0);
  EXPECT_TRUE(s.params.empty());
}

TEST(Build, LightDefaultsPerType) {
  auto l = load(
      "glint 1\n"
      "light p point { position [1 2 3] }\n"
      "light d directional { direction [0 -2 0] }\n"
      "light s spot { position [0 4 0] direction [0 -1 0] }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  const auto& lights = l->scene->lights;
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_EQ(lights[0].name, "p");
  EXPECT_EQ(lights[0].type, LightType::point);
  expect_vec(lights[0].position, vec3(1, 2, 3));
  expect_vec(lights[0].ambient, vec3(0));
  expect_vec(lights[0].diffuse, vec3(1));
  expect_vec(lights[0].specular, vec3(1));
  EXPECT_FLOAT_EQ(lights[0].constant_attenuation, 1);
  EXPECT_FLOAT_EQ(lights[0].linear_attenuation, 0);
  EXPECT_FLOAT_EQ(lights[0].quadratic_attenuation, 0);
  EXPECT_FLOAT_EQ(lights[0].cutoff_deg, 180);
  EXPECT_EQ(lights[1].type, LightType::directional);
  expect_vec(lights[1].direction, vec3(0, -1, 0));  // normalised
  EXPECT_FLOAT_EQ(lights[1].cutoff_deg, 180);
  EXPECT_EQ(lights[2].type, LightType::spot);
  EXPECT_FLOAT_EQ(lights[2].cutoff_deg, 45);
  EXPECT_FLOAT_EQ(lights[2].exponent, 0);
  EXPECT_EQ(lights[2].loc.line, 4u);
}

TEST(Build, EveryFieldLands) {
  auto l = load(R"(glint 1
image  { size 800 600  samples 4  background [0.05 0.05 0.08] }
camera { position [0 1.5 5]  look_at [0 0.5 0]  up [0 1 0.1] fov 0.5rad near 0.5 far 50 }
ambient [0.1 0.2 0.3]
lighting { two_sided on  local_viewer true  clamp off }
light key spot { position [2 4 3]  direction [-0.5 -1 -0.6]  ambient 0.1 diffuse [1 0.9 0.8]
                 specular [0.5 0.5 0.5] cutoff 30deg  exponent 20  attenuation [1 0.5 0.02] }
light nocone spot { position [0 1 0] direction [0 -1 0] cutoff 180deg }
material plastic { ambient [0.1 0.5 0.8]  diffuse [0.1 0.5 0.8]  specular [1 1 1]
                   shininess 32  emission [0.01 0.02 0.03] }
object ball  { icosphere 2  material plastic  shading phong  translate [0 1 0] }
object floor { plane 4  material { diffuse [0.5 0.5 0.5] }  shading gouraud  cull back
               normals rescale }
object f2 { cube 1 shading flat cull front normals none }
object f3 { cube 1 shading flat_provoking }
object f4 { cube 1 shading blinn_phong }
output { file "ball.exr"  display "sRGB"  view "Standard"  bit_depth 32 }
)");
  ASSERT_TRUE(l->scene) << l->errors();
  const Scene& s = *l->scene;
  EXPECT_EQ(s.image.width, 800);
  EXPECT_EQ(s.image.height, 600);
  EXPECT_EQ(s.image.samples, 4);
  expect_vec(s.image.background, vec3(0.05f, 0.05f, 0.08f));
  expect_vec(s.camera.position, vec3(0, 1.5f, 5));
  expect_vec(s.camera.look_at, vec3(0, 0.5f, 0));
  expect_vec(s.camera.up, vec3(0, 1, 0.1f));
  EXPECT_NEAR(s.camera.fov_y_deg, 0.5 * 180.0 / 3.14159265358979, 1e-4);
  EXPECT_FLOAT_EQ(s.camera.near_plane, 0.5f);
  EXPECT_FLOAT_EQ(s.camera.far_plane, 50.0f);
  expect_vec(s.light_model.ambient, vec3(0.1f, 0.2f, 0.3f));
  EXPECT_TRUE(s.light_model.two_sided);
  EXPECT_TRUE(s.light_model.local_viewer);
  EXPECT_FALSE(s.light_model.clamp);
  ASSERT_EQ(s.lights.size(), 2u);
  const Light& k = s.lights[0];
  EXPECT_EQ(k.name, "key");
  expect_vec(k.position, vec3(2, 4, 3));
  expect_vec(k.direction, glm::normalize(vec3(-0.5f, -1, -0.6f)));
  expect_vec(k.ambient, vec3(0.1f));
  expect_vec(k.diffuse, vec3(1, 0.9f, 0.8f));
  expect_vec(k.specular, vec3(0.5f));
  EXPECT_FLOAT_EQ(k.cutoff_deg, 30);
  EXPECT_FLOAT_EQ(k.exponent, 20);
  EXPECT_FLOAT_EQ(k.constant_attenuation, 1);
  EXPECT_FLOAT_EQ(k.linear_attenuation, 0.5f);
  EXPECT_FLOAT_EQ(k.quadratic_attenuation, 0.02f);
  EXPECT_FLOAT_EQ(s.lights[1].cutoff_deg, kNoSpotCutoffDeg);
  ASSERT_EQ(s.objects.size(), 5u);
  const Object& ball = s.objects[0];
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.front.name, "plastic");
  expect_vec(ball.front.ambient, vec3(0.1f, 0.5f, 0.8f));
  expect_vec(ball.front.specular, vec3(1));
  expect_vec(ball.front.shininess, vec3(32));
  expect_vec(ball.front.emission, vec3(0.01f, 0.02f, 0.03f));
  EXPECT_FALSE(ball.back);
  EXPECT_EQ(ball.shading, ShadingModel::phong);
  EXPECT_EQ(ball.cull, CullMode::none);
  EXPECT_EQ(ball.normals, NormalsPolicy::normalize);
  expect_mat(ball.model, glm::translate(mat4(1.0f), vec3(0, 1, 0)));
  ASSERT_TRUE(ball.mesh);
  EXPECT_EQ(ball.mesh->triangle_count(), 320u);  // 20 * 4^2
  const Object& floor = s.objects[1];
  expect_vec(floor.front.diffuse, vec3(0.5f));
  expect_vec(floor.front.ambient, vec3(0.2f));  // GL default for keys not given
  EXPECT_EQ(floor.shading, ShadingModel::gouraud);
  EXPECT_EQ(floor.cull, CullMode::back);
  EXPECT_EQ(floor.normals, NormalsPolicy::rescale);
  ASSERT_TRUE(floor.mesh);
  EXPECT_EQ(floor.mesh->triangle_count(), 32u);  // 2 * 4^2
  EXPECT_EQ(s.objects[2].shading, ShadingModel::flat);
  EXPECT_EQ(s.objects[2].cull, CullMode::front);
  EXPECT_EQ(s.objects[2].normals, NormalsPolicy::none);
  EXPECT_EQ(s.objects[3].shading, ShadingModel::flat_provoking);
  EXPECT_EQ(s.objects[4].shading, ShadingModel::blinn_phong);
  // Identical primitives share one tessellation.
  EXPECT_EQ(s.objects[2].mesh, s.objects[3].mesh);
  EXPECT_EQ(s.output.path, "ball.exr");
  EXPECT_EQ(s.output.display, "sRGB");
  EXPECT_EQ(s.output.view, "Standard");
  EXPECT_EQ(s.output.colorspace, "");
  EXPECT_EQ(s.output.bit_depth, 32);
  EXPECT_EQ(s.output.loc.line, 17u);
}

TEST(Build, OrthographicCamera) {
  auto l = load("glint 1\ncamera { projection orthographic height 4 }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_EQ(l->scene->camera.projection, Projection::orthographic);
  EXPECT_FLOAT_EQ(l->scene->camera.ortho_height, 4.0f);
}

TEST(Build, TransformOrderIsTRS) {
  auto l = load(
      "glint 1\n"
      "object o { cube 1  translate [1 2 3]  rotate 90deg [0 0 1]  scale [2 3 4] }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  mat4 expected = glm::translate(mat4(1.0f), vec3(1, 2, 3)) *
                  glm::rotate(mat4(1.0f), glm::radians(90.0f), vec3(0, 0, 1)) *
                  glm::scale(mat4(1.0f), vec3(2, 3, 4));
  const mat4& m = l->scene->objects[0].model;
  expect_mat(m, expected);
  // Scale first, then rotate, then translate: x = (1,0,0) -> (2,0,0) -> (0,2,0) -> (1,4,3).
  vec4 p = m * vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1, 1e-6);
  EXPECT_NEAR(p.y, 4, 1e-6);
  EXPECT_NEAR(p.z, 3, 1e-6);
}

TEST(Build, RepeatedTransformsAndColumnMajorMatrix) {
  auto l = load(
      "glint 1\n"
      "object o { cube 1  scale 2  translate [1 0 0]  rotate 1.5707963rad [0 2 0]\n"
      "           matrix [1 0 0 0  0 1 0 0  0 0 1 0  5 6 7 1] }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  mat4 expected = glm::scale(mat4(1.0f), vec3(2)) * glm::translate(mat4(1.0f), vec3(1, 0, 0)) *
                  glm::rotate(mat4(1.0f), 1.5707963f, vec3(0, 1, 0)) *
                  glm::translate(mat4(1.0f), vec3(5, 6, 7));
  expect_mat(l->scene->objects[0].model, expected, 1e-5f);
}

TEST(Build, BackMaterialCopiesFrontThenOverrides) {
  auto l = load(
      "glint 1\n"
      "material m { back { diffuse [1 0 0] } ambient [0.3 0.3 0.3] diffuse 0.5 specular 1\n"
      "             shininess [10 20 30] }\n"
      "object o { cube 1 material m }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  const Object& o = l->scene->objects[0];
  ASSERT_TRUE(o.back);
  expect_vec(o.front.diffuse, vec3(0.5f));
  expect_vec(o.back->diffuse, vec3(1, 0, 0));
  // Everything else comes from the front, even though `back` was written first.
  expect_vec(o.back->ambient, vec3(0.3f));
  expect_vec(o.back->specular, vec3(1));
  expect_vec(o.back->shininess, vec3(10, 20, 30));
  expect_vec(o.front.shininess, vec3(10, 20, 30));
}

TEST(Build, ShininessScalarOrRgb) {
  auto l = load(
      "glint 1\n"
      "material a { shininess 200 }\n"  // above GL's 128: allowed
      "material b { shininess [1 2 3] }\n"
      "object x { cube 1 material a }\nobject y { cube 1 material b }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  expect_vec(l->scene->objects[0].front.shininess, vec3(200));
  expect_vec(l->scene->objects[1].front.shininess, vec3(1, 2, 3));
}

TEST(Build, MaterialsMayBeDefinedAfterUse) {
  auto l = load("glint 1\nobject x { cube 1 material \"later\" }\nmaterial later { diffuse 1 }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  expect_vec(l->scene->objects[0].front.diffuse, vec3(1));
}

TEST(Build, ParamsAndOverrides) {
  const std::string text =
      "glint 1\n"
      "param shininess = 32\n"
      "param colour = [0.1 0.2 0.3]\n"
      "param both = [$shininess 1 2]\n"
      "param out = \"a.png\"\n"
      "material m { shininess $shininess diffuse $colour specular $both }\n"
      "object o { cube 1 material m }\n"
      "output { file $out }\n";
  auto a = load(text);
  ASSERT_TRUE(a->scene) << a->errors();
  expect_vec(a->scene->objects[0].front.shininess, vec3(32));
  expect_vec(a->scene->objects[0].front.diffuse, vec3(0.1f, 0.2f, 0.3f));
  expect_vec(a->scene->objects[0].front.specular, vec3(32, 1, 2));
  EXPECT_EQ(a->scene->output.path, "a.png");
  EXPECT_EQ(a->scene->params, (std::map<std::string, std::string>{{"both", "[32 1 2]"},
                                                                  {"colour", "[0.1 0.2 0.3]"},
                                                                  {"out", "\"a.png\""},
                                                                  {"shininess", "32"}}));

  LoadOptions o;
  o.overrides = {{"shininess", "64"}, {"colour", "[1 1 0]"}, {"out", "\"b.tif\""}};
  auto b = load(text, o);
  ASSERT_TRUE(b->scene) << b->errors();
  expect_vec(b->scene->objects[0].front.shininess, vec3(64));
  expect_vec(b->scene->objects[0].front.diffuse, vec3(1, 1, 0));
  expect_vec(b->scene->objects[0].front.specular, vec3(64, 1, 2));  // later params see it
  EXPECT_EQ(b->scene->output.path, "b.tif");
  EXPECT_EQ(b->scene->params.at("shininess"), "64");
  EXPECT_EQ(b->scene->params.at("colour"), "[1 1 0]");
  EXPECT_EQ(b->scene->params.at("both"), "[64 1 2]");
}

TEST(Build, OverrideErrors) {
  LoadOptions o;
  o.overrides = {{"shinines", "64"}, {"s", "[1 2"}};
  auto l = load("glint 1\nparam shininess = 1\nparam s = 2\n", o);
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->messages(), (std::vector<std::string>{"--set names no parameter \"shinines\"",
                                                     "unterminated vector: missing ']'"}));
  EXPECT_EQ(l->diags.items()[0].hint, "did you mean \"shininess\"?");
  EXPECT_EQ(l->sm.name(l->diags.items()[0].loc.file), "<--set>");
}

TEST(Build, IncludeIsRelativeToTheIncludingFile) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "glint_include_test";
  fs::create_directories(dir / "lib");
  std::ofstream(dir / "main.glint") << "glint 1\ninclude \"lib/materials.glint\"\n"
                                       "object o { cube 1 material chrome }\n";
  std::ofstream(dir / "lib" / "materials.glint")
      << "glint 1\ninclude \"more.glint\"\nmaterial chrome { specular 1 shininess $s }\n";
  std::ofstream(dir / "lib" / "more.glint") << "glint 1\nparam s = 90\n";
  SourceManager sm;
  Diagnostics diags;
  auto scene = load_scene((dir / "main.glint").string(), {}, sm, diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags, sm);
  EXPECT_EQ(scene->source_path, (dir / "main.glint").string());
  expect_vec(scene->objects[0].front.specular, vec3(1));
  expect_vec(scene->objects[0].front.shininess, vec3(90));
  EXPECT_EQ(sm.file_count(), 3u);
  EXPECT_EQ(sm.name(2), (dir / "lib" / "more.glint").lexically_normal().generic_string());
  fs::remove_all(dir);
}

TEST(Build, Geometries) {
  auto l = load(R"glint(glint 1
object a { icosphere 1 sphere_normals exact }
object b { uv_sphere [8 4] }
object c { cylinder 8 }
object d { cone 8 }
object e { torus [8 6 1 0.25] }
object f { heightfield { subdiv 4  height "0.5*sin(2*x)*cos(2*z)" } }
object g { mesh { positions [[0 0 0] [1 0 0] [0 1 0] [0 0 1]] indices [0 1 2  0 2 3]
                  weighting area crease 30deg } }
object h { mesh { positions [[0 0 0] [1 0 0] [0 1 0]] indices [0 1 2] normals [[0 0 2] [0 0 1] [0 0 1]] } }
)glint");
  ASSERT_TRUE(l->scene) << l->errors();
  const auto& o = l->scene->objects;
  ASSERT_EQ(o.size(), 8u);
  for (const Object& x : o) {
    ASSERT_TRUE(x.mesh) << x.name;
    EXPECT_GT(x.mesh->triangle_count(), 0u) << x.name;
  }
  EXPECT_EQ(o[0].mesh->triangle_count(), 80u);
  EXPECT_EQ(o[5].mesh->triangle_count(), 32u);
  EXPECT_EQ(o[6].mesh->triangle_count(), 2u);
  ASSERT_EQ(o[7].mesh->normals.size(), 3u);
  expect_vec(o[7].mesh->normals[0], vec3(0, 0, 1));  // normalised on input
}

TEST(Build, KeepsGoingAfterErrors) {
  auto l = load(
      "glint 1\n"
      "image { samples 8 }\n"
      "light a point { position [0 0 0] attenuation [1 -1 0] }\n"
      "object o { cube 1 material nope shading phongg }\n");
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->messages(), (std::vector<std::string>{
                               "\"samples\" must be 1, 4 or 16, found 8",
                               "attenuation coefficients must not be negative, found -1",
                               "unknown shading model \"phongg\"",
                               "unknown material \"nope\"",
                           }));
}

}  // namespace
}  // namespace glint::scene
