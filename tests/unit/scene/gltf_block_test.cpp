// The `gltf NAME "PATH" { ... }` entry through the whole scene path (text -> parse -> build),
// `camera { gltf ... }`, and a glTF file loaded on its own (load_scene on a .glb).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

#include "glint/render/render.h"
#include "glint/scene/gltf_import.h"
#include "glint/scene/load.h"

namespace glint::scene {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(GLINT_SOURCE_DIR) + "/tests/data/gltf/";

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  const Diagnostic& first_error() const {
    for (const Diagnostic& d : diags.items()) {
      if (d.severity == Severity::error) return d;
    }
    return diags.items().at(0);
  }
  std::string text() const { return format_diagnostics(diags, sm); }
  std::vector<std::string> errors() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.items()) {
      if (d.severity == Severity::error) out.push_back(d.message);
    }
    return out;
  }
};

// `text` as if it were the file tests/data/gltf/t.glint, so paths resolve beside the models.
std::unique_ptr<Loaded> load(const std::string& text, const std::string& dir = kData) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text(dir + "t.glint", "glint 1\n" + text, {}, l->sm, l->diags);
  return l;
}

std::vector<std::string> names(const Scene& s) {
  std::vector<std::string> out;
  for (const Object& o : s.objects) out.push_back(o.name);
  return out;
}

const Object& object(const Scene& s, const std::string& name) {
  for (const Object& o : s.objects) {
    if (o.name == name) return o;
  }
  ADD_FAILURE() << "no object " << name;
  return s.objects.at(0);
}

const std::string kTruck = "gltf truck \"CesiumMilkTruck/CesiumMilkTruck.glb\"";

TEST(GltfBlock, TruckExpandsIntoOneObjectPerPrimitive) {
  auto l = load(kTruck + " { }\n");
  ASSERT_TRUE(l->scene) << l->text();
  ASSERT_EQ(l->diags.items().size(), 1u) << l->text();
  EXPECT_EQ(l->diags.items()[0].message,
            kData +
                "CesiumMilkTruck/CesiumMilkTruck.glb: textures are ignored (2 textured "
                "materials): only the factors are used");
  EXPECT_EQ(l->diags.items()[0].loc.column, 12u);  // the path
  EXPECT_EQ(names(*l->scene),
            (std::vector<std::string>{"truck/Cesium_Milk_Truck/0", "truck/Cesium_Milk_Truck/1",
                                      "truck/Cesium_Milk_Truck/2", "truck/Wheels/0",
                                      "truck/Wheels.001/0"}));
  const Object& wheel = object(*l->scene, "truck/Wheels/0");
  EXPECT_EQ(wheel.front.name, "wheels");
  EXPECT_EQ(wheel.shading, ShadingModel::gouraud);
  EXPECT_EQ(wheel.cull, CullMode::back);
  EXPECT_EQ(wheel.loc.line, 2u);
  EXPECT_EQ(wheel.loc.column, 6u);  // the entry's name
  // The two wheel nodes draw one mesh.
  EXPECT_EQ(wheel.mesh, object(*l->scene, "truck/Wheels.001/0").mesh);
}

TEST(GltfBlock, EntryTransformPlacesTheWholeHierarchy) {
  auto plain = load(kTruck + " { }\n");
  auto moved = load(kTruck + " { translate [1 2 3]  scale 2 }\n");
  ASSERT_TRUE(plain->scene && moved->scene) << moved->text();
  const mat4 placement = glm::scale(glm::translate(mat4(1.0f), vec3(1, 2, 3)), vec3(2.0f));
  for (size_t i = 0; i < plain->scene->objects.size(); ++i) {
    const mat4 want = placement * plain->scene->objects[i].model;
    const mat4& got = moved->scene->objects[i].model;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-6) << i;
  }
}

TEST(GltfBlock, OverridesApplyInFileOrderLastWins) {
  auto l = load(
      "material rubber { diffuse [0.1 0.1 0.1] }\n"
      "material chrome { specular [1 1 1] shininess 80 }\n" +
      kTruck +
      " {\n"
      "  shading phong  cull none  material chrome\n"
      "  override_material \"wheel?\" { material rubber  shading blinn_phong }\n"
      "  override \"truck/Cesium*/1\" { material { diffuse [1 0 0] } }\n"
      "  override \"*/Wheels.001/*\" { shading flat  cull front }\n"
      "}\n");
  ASSERT_TRUE(l->scene) << l->text();
  const Scene& s = *l->scene;
  const Object& body = object(s, "truck/Cesium_Milk_Truck/0");
  EXPECT_EQ(body.front.name, "chrome");
  EXPECT_EQ(body.shading, ShadingModel::phong);
  EXPECT_EQ(body.cull, CullMode::none);
  const Object& glass = object(s, "truck/Cesium_Milk_Truck/1");
  EXPECT_EQ(glass.front.diffuse, vec3(1, 0, 0));
  EXPECT_EQ(glass.front.name, "truck");  // an inline material takes the entry's name
  const Object& wheel = object(s, "truck/Wheels/0");
  EXPECT_EQ(wheel.front.name, "rubber");
  EXPECT_EQ(wheel.front.diffuse, vec3(0.1f));
  EXPECT_EQ(wheel.shading, ShadingModel::blinn_phong);
  EXPECT_EQ(wheel.cull, CullMode::none);
  const Object& wheel2 = object(s, "truck/Wheels.001/0");
  EXPECT_EQ(wheel2.front.name, "rubber");
  EXPECT_EQ(wheel2.shading, ShadingModel::flat);  // the later override wins
  EXPECT_EQ(wheel2.cull, CullMode::front);
}

TEST(GltfBlock, LinesPerEntryAndOverrideKeyByKeyLastWins) {
  // The top-level default, then the entry's keys, then each matching override's, in file
  // order, each setting only the keys it names.
  auto l = load("lines { width 2 }\n" + kTruck +
                " {\n"
                "  lines { color [1 0 0]  crease 30deg }\n"
                "  override \"truck/Wheels.001/*\" { lines { width 4 } }\n"
                "  override_material \"wheel?\" { lines { color [0 1 0]  silhouette off } }\n"
                "  override \"*/Wheels/0\" { lines { color [0 0 1] } }\n"
                "}\n");
  ASSERT_TRUE(l->scene) << l->text();
  const Scene& s = *l->scene;
  const Object& body = object(s, "truck/Cesium_Milk_Truck/0");  // the entry's keys only
  ASSERT_TRUE(body.lines);
  EXPECT_EQ(body.lines->width, 2.0f);
  EXPECT_EQ(body.lines->color, vec3(1, 0, 0));
  EXPECT_EQ(body.lines->crease_deg, std::optional<float>(30.0f));
  EXPECT_TRUE(body.lines->silhouette);
  EXPECT_TRUE(body.lines->boundary);
  EXPECT_FALSE(body.lines->outline);
  EXPECT_TRUE(body.adjacency);
  const Object& wheel = object(s, "truck/Wheels/0");  // by material, then by object: blue
  ASSERT_TRUE(wheel.lines);
  EXPECT_EQ(wheel.lines->width, 2.0f);
  EXPECT_EQ(wheel.lines->color, vec3(0, 0, 1));
  EXPECT_FALSE(wheel.lines->silhouette);
  EXPECT_EQ(wheel.lines->crease_deg, std::optional<float>(30.0f));
  const Object& wheel2 = object(s, "truck/Wheels.001/0");  // by object, then by material
  ASSERT_TRUE(wheel2.lines);
  EXPECT_EQ(wheel2.lines->width, 4.0f);
  EXPECT_EQ(wheel2.lines->color, vec3(0, 1, 0));
  EXPECT_FALSE(wheel2.lines->silhouette);
  EXPECT_EQ(wheel2.lines->crease_deg, std::optional<float>(30.0f));
  // The wheels share one mesh, and so one adjacency.
  EXPECT_EQ(wheel.mesh, wheel2.mesh);
  EXPECT_EQ(wheel.adjacency, wheel2.adjacency);
}

TEST(GltfBlock, LinesOnlyWhereAskedAndCreaseOffOverrides) {
  // Without a default, only the objects an override gives lines draw them; `crease off` in
  // an override turns off the entry's crease.
  auto l = load(kTruck +
                " {\n"
                "  override \"truck/Wheels*\" { lines { crease 10deg  width 1.5 } }\n"
                "  override \"truck/Wheels.001/0\" { lines { crease off } }\n"
                "}\n");
  ASSERT_TRUE(l->scene) << l->text();
  const Scene& s = *l->scene;
  EXPECT_FALSE(object(s, "truck/Cesium_Milk_Truck/0").lines);
  EXPECT_FALSE(object(s, "truck/Cesium_Milk_Truck/0").adjacency);
  const Object& wheel = object(s, "truck/Wheels/0");
  ASSERT_TRUE(wheel.lines);
  EXPECT_EQ(wheel.lines->crease_deg, std::optional<float>(10.0f));
  EXPECT_EQ(wheel.lines->width, 1.5f);
  const Object& wheel2 = object(s, "truck/Wheels.001/0");
  ASSERT_TRUE(wheel2.lines);
  EXPECT_EQ(wheel2.lines->crease_deg, std::nullopt);
  EXPECT_EQ(wheel2.lines->width, 1.5f);
}

TEST(GltfBlock, GlobRule) {
  EXPECT_TRUE(gltf_name_matches("truck/*", "truck/Wheels/0"));
  EXPECT_TRUE(gltf_name_matches("*", ""));
  EXPECT_TRUE(gltf_name_matches("a*b*c", "aXbYbc"));
  EXPECT_TRUE(gltf_name_matches("wheel?", "wheels"));
  EXPECT_FALSE(gltf_name_matches("wheel?", "wheel"));
  EXPECT_FALSE(gltf_name_matches("Wheels", "wheels"));                // case-sensitive
  EXPECT_FALSE(gltf_name_matches("truck/Wheels", "truck/Wheels/0"));  // whole name
}

TEST(GltfBlock, NodeSelectionKeepsAncestorsTransform) {
  auto all = load(kTruck + " { }\n");
  auto one = load(kTruck + " { scene \"Scene\"  node \"Wheels.001\" }\n");
  ASSERT_TRUE(one->scene) << one->text();
  EXPECT_EQ(names(*one->scene), std::vector<std::string>{"truck/Wheels.001/0"});
  EXPECT_EQ(one->scene->objects[0].model, object(*all->scene, "truck/Wheels.001/0").model);
}

TEST(GltfBlock, Errors) {
  auto missing = load("gltf a \"nope.glb\" { }\n");
  EXPECT_FALSE(missing->scene);
  ASSERT_EQ(missing->errors().size(), 1u) << missing->text();
  EXPECT_EQ(missing->first_error().loc.column, 8u);  // the path
  EXPECT_NE(missing->errors()[0].find(kData + "nope.glb"), std::string::npos)
      << missing->errors()[0];

  const std::string node_text = kTruck + " { node \"Wheels.01\" }\n";
  auto node = load(node_text);
  ASSERT_EQ(node->errors().size(), 1u) << node->text();
  EXPECT_EQ(node->first_error().loc.column, node_text.find("\"Wheels.01\"") + 1);  // the name
  EXPECT_EQ(node->errors()[0], kData +
                                   "CesiumMilkTruck/CesiumMilkTruck.glb: nodes: no node is named "
                                   "\"Wheels.01\" (did you mean \"Wheels.001\"?)");

  auto dup = load(kTruck + " { }\n" + kTruck + " { }\nobject \"truck/Wheels/0\" { cube 1 }\n");
  EXPECT_EQ(dup->errors(), (std::vector<std::string>{"duplicate gltf name \"truck\"",
                                                     "duplicate object name \"truck/Wheels/0\""}));

  auto ov = load(kTruck + " { override \"Wheels*\" { cull none } }\n");
  ASSERT_EQ(ov->errors().size(), 1u);
  EXPECT_EQ(ov->errors()[0], "override \"Wheels*\" matches no object of gltf \"truck\"");
  EXPECT_EQ(ov->first_error().hint,
            "patterns match whole object names, such as \"truck/Cesium_Milk_Truck/0\"; * "
            "matches any run of characters, ? one");

  auto cam = load(kTruck + " { }\ncamera { gltf \"truck/Cam\"  fov 30deg }\n");
  EXPECT_EQ(cam->errors(),
            (std::vector<std::string>{
                "\"fov\" cannot be combined with \"gltf\": the glTF camera gives the whole view",
                "no glTF camera is named \"truck/Cam\""}));
}

TEST(GltfBlock, CorruptFileIsOneErrorAtTheEntry) {
  const fs::path dir = fs::temp_directory_path() / "glint_gltf_block_corrupt";
  fs::create_directories(dir);
  {
    std::ifstream in(kData + "Box/Box.glb", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir / "cut.glb", std::ios::binary) << bytes.substr(0, 1000);
  }
  auto l = load("gltf box \"cut.glb\" { }\n", dir.string() + "/");
  EXPECT_FALSE(l->scene);
  ASSERT_EQ(l->errors().size(), 1u) << l->text();
  EXPECT_EQ(l->errors()[0], (dir / "cut.glb").string() +
                                ": truncated GLB: the header says 1664 bytes, the file "
                                "has 1000");
  EXPECT_EQ(l->diags.items()[0].loc.line, 2u);
  EXPECT_EQ(l->diags.items()[0].loc.column, 10u);
}

TEST(GltfBlock, LampLightsArriveNamedAndScaled) {
  auto l = load("gltf lamp \"LightsPunctualLamp/LightsPunctualLamp.gltf\" { light_scale 0.5 }\n");
  ASSERT_TRUE(l->scene) << l->text();
  const Scene& s = *l->scene;
  ASSERT_EQ(s.lights.size(), 5u);
  EXPECT_EQ(s.lights[0].name, "lamp/Point");
  EXPECT_EQ(s.lights[0].type, LightType::point);
  EXPECT_EQ(s.lights[0].position,
            vec3(0.04622355476021767f, 0.9077973365783693f, 0.006696629337966442f));
  EXPECT_EQ(s.lights[0].diffuse, vec3(1.0f, 0.6318749785423279f, 0.23909975588321689f) * 7.5f);
  EXPECT_EQ(s.lights[0].quadratic_attenuation, 1.0f);
  EXPECT_EQ(s.lights[1].name, "lamp/Point.002");
  EXPECT_EQ(s.lights[1].diffuse, vec3(0.75f));
  EXPECT_EQ(s.lights[4].diffuse, vec3(1.0f, 0.6278365254402161f, 0.5012403726577759f) * 90.0f);

  auto moved =
      load("gltf lamp \"LightsPunctualLamp/LightsPunctualLamp.gltf\" { translate [1 0 0] }\n");
  ASSERT_TRUE(moved->scene) << moved->text();
  const vec3 p = moved->scene->lights[0].position;
  EXPECT_NEAR(p.x, 1.04622355476021767, 1e-6);
  EXPECT_NEAR(p.y, 0.9077973365783693, 1e-6);
  EXPECT_NEAR(p.z, 0.006696629337966442, 1e-6);
  EXPECT_EQ(moved->scene->lights[0].diffuse,
            vec3(1.0f, 0.6318749785423279f, 0.23909975588321689f) * 15.0f);

  auto off = load("gltf lamp \"LightsPunctualLamp/LightsPunctualLamp.gltf\" { lights off }\n");
  ASSERT_TRUE(off->scene) << off->text();
  EXPECT_TRUE(off->scene->lights.empty());
  EXPECT_FALSE(off->scene->objects.empty());
}

TEST(GltfBlock, OneLightOnTwoNodesGetsTwoNames) {
  const fs::path dir = fs::temp_directory_path() / "glint_gltf_block_lights";
  fs::create_directories(dir);
  std::ofstream(dir / "two.gltf")
      << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],)"
         R"("extensions":{"KHR_lights_punctual":{"lights":[{"name":"bulb","type":"point",)"
         R"("color":[1,0.5,0.25],"intensity":2}]}},"scenes":[{"nodes":[0,1]}],)"
         R"("nodes":[{"translation":[1,2,3],"extensions":{"KHR_lights_punctual":{"light":0}}},)"
         R"({"translation":[-1,0,0],"extensions":{"KHR_lights_punctual":{"light":0}}}]})";
  auto l = load("gltf m \"two.gltf\" { }\n", dir.string() + "/");
  ASSERT_TRUE(l->scene) << l->text();
  ASSERT_EQ(l->scene->lights.size(), 2u);
  EXPECT_EQ(l->scene->lights[0].name, "m/bulb");
  EXPECT_EQ(l->scene->lights[0].position, vec3(1, 2, 3));
  EXPECT_EQ(l->scene->lights[0].diffuse, vec3(2, 1, 0.5f));
  EXPECT_EQ(l->scene->lights[1].name, "m/bulb[1]");
  EXPECT_EQ(l->scene->lights[1].position, vec3(-1, 0, 0));
}

TEST(GltfBlock, CameraFromTheFile) {
  const fs::path dir = fs::temp_directory_path() / "glint_gltf_block_camera";
  fs::create_directories(dir);
  std::ofstream(dir / "cam.gltf") << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],)"
                                     R"("nodes":[{"name":"n","camera":0,"translation":[0,1,5]}],)"
                                     R"("cameras":[{"name":"Camera","type":"perspective",)"
                                     R"("perspective":{"yfov":0.5,"znear":0.25,"zfar":50}}]})";
  auto l = load("camera { gltf \"shot/Camera\" }\ngltf shot \"cam.gltf\" { translate [1 0 0] }\n",
                dir.string() + "/");
  ASSERT_TRUE(l->scene) << l->text();
  const Camera& c = l->scene->camera;
  EXPECT_EQ(c.position, vec3(1, 1, 5));
  EXPECT_EQ(c.look_at, vec3(1, 1, 4));
  EXPECT_EQ(c.up, vec3(0, 1, 0));
  EXPECT_NEAR(c.fov_y_deg, 0.5 * 180.0 / M_PI, 1e-4);
  EXPECT_EQ(c.near_plane, 0.25f);
  EXPECT_EQ(c.far_plane, 50.0f);

  // One camera on two nodes: the second use is told apart by its node.
  std::ofstream(dir / "two.gltf")
      << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0,1]}],)"
         R"("nodes":[{"camera":0,"translation":[0,0,5]},{"camera":0,"translation":[0,0,9]}],)"
         R"("cameras":[{"name":"C","type":"perspective","perspective":{"yfov":0.5,"znear":1}}]})";
  auto two = load("camera { gltf \"m/C[1]\" }\ngltf m \"two.gltf\" { }\n", dir.string() + "/");
  ASSERT_TRUE(two->scene) << two->text();
  EXPECT_EQ(two->scene->camera.position, vec3(0, 0, 9));

  auto typo =
      load("camera { gltf \"shot/Camra\" }\ngltf shot \"cam.gltf\" { }\n", dir.string() + "/");
  ASSERT_EQ(typo->errors().size(), 1u);
  EXPECT_EQ(typo->first_error().hint, "did you mean \"shot/Camera\"?");
}

// Renders `s` at 16x16 from +z with one light along -z; the centre pixel's red.
float centre_red(Scene s) {
  s.image.width = 16;
  s.image.height = 16;
  s.camera = Camera{};
  s.lights.clear();
  Light l;
  l.type = LightType::directional;
  l.direction = vec3(0, 0, -1);
  s.lights.push_back(l);
  const render::RenderResult r = render::render(s, {});
  return r.image.pixels[(size_t(8) * 16 + 8) * size_t(r.image.channels())];
}

TEST(GltfBlock, MirroredEntryRendersFrontFacesOutward) {
  // Box.glb's single-sided cube mirrored by the entry: the face towards the camera is lit
  // head-on (0.2 x 0.8 ambient + 0.8 diffuse + 0.04 specular = 1); drawn inside out, the
  // culled front would show the far face's inside, which gets ambient only.
  auto mirrored = load("gltf box \"Box/Box.glb\" { scale [-1 1 1] }\n");
  ASSERT_TRUE(mirrored->scene) << mirrored->text();
  const Object& o = mirrored->scene->objects.at(0);
  EXPECT_EQ(o.cull, CullMode::back);
  EXPECT_GT(glm::determinant(mat3(o.model)), 0.0f);  // drawn through the mirrored copy
  EXPECT_NEAR(centre_red(*mirrored->scene), 1.0f, 1e-6);
}

TEST(GltfBlock, FoxWithoutIndexBufferRenders) {
  // Fox.glb is about 150 units long along z: scaled and turned to 1.55 x 0.79 in x and y,
  // seen from 2 units away (the view is 1.66 high), it covers about a quarter of the image.
  auto l = load("gltf fox \"Fox/Fox.glb\" { scale 0.01  rotate 90deg [0 1 0] }\n");
  ASSERT_TRUE(l->scene) << l->text();
  ASSERT_EQ(l->scene->objects.size(), 1u);
  EXPECT_EQ(l->scene->objects[0].name, "fox/fox/0");
  Scene s = *l->scene;
  const WorldBounds b = world_bounds(s.objects);
  s.image.width = 32;
  s.image.height = 32;
  s.camera.look_at = (b.min + b.max) * 0.5f;
  s.camera.position = s.camera.look_at + vec3(0, 0, 2);
  const render::RenderResult r = render::render(s, {});
  EXPECT_EQ(r.stats.triangles, 576u);
  EXPECT_GT(r.stats.covered_samples, 150u) << r.stats.covered_samples;  // of 1024
  EXPECT_LT(r.stats.covered_samples, 400u) << r.stats.covered_samples;
}

TEST(GltfScene, BoxOnItsOwnIsFramedAndLit) {
  SourceManager sm;
  Diagnostics d;
  auto s = load_scene(kData + "Box/Box.glb", {}, sm, d);
  ASSERT_TRUE(s) << format_diagnostics(d, sm);
  EXPECT_TRUE(d.items().empty());
  ASSERT_EQ(s->objects.size(), 1u);
  EXPECT_EQ(s->objects[0].shading, ShadingModel::phong);
  EXPECT_EQ(s->triangle_count, 12u);  // the box's 6 faces
  // Bounds [-0.5, 0.5]^3: radius sqrt(3)/2, distance r / sin 22.5deg, 30deg above +z.
  const float r = std::sqrt(3.0f) / 2.0f;
  const float dist = r / std::sin(glm::radians(22.5f));
  const Camera& c = s->camera;
  EXPECT_NEAR(c.position.x, 0.0f, 1e-6);
  EXPECT_NEAR(c.position.y, dist * 0.5f, 1e-5);
  EXPECT_NEAR(c.position.z, dist * std::cos(glm::radians(30.0f)), 1e-5);
  EXPECT_NEAR(glm::length(c.look_at), 0.0f, 1e-6);
  EXPECT_EQ(c.fov_y_deg, 45.0f);
  EXPECT_NEAR(c.near_plane, (dist - r) * 0.5f, 1e-5);
  EXPECT_NEAR(c.far_plane, (dist + r) * 2.0f, 1e-5);
  ASSERT_EQ(s->lights.size(), 3u);
  EXPECT_EQ(s->lights[0].name, "key");
  EXPECT_EQ(s->lights[1].name, "fill");
  EXPECT_EQ(s->lights[2].name, "back");
  EXPECT_EQ(s->lights[0].type, LightType::directional);
  EXPECT_NEAR(s->lights[0].direction.x, -1.0f / std::sqrt(3.0f), 1e-6);
  EXPECT_EQ(s->lights[0].diffuse, vec3(0.6f));
}

TEST(GltfScene, OwnLightsScaledToTheBounds) {
  SourceManager sm;
  Diagnostics d;
  auto s = load_scene(kData + "LightsPunctualLamp/LightsPunctualLamp.gltf", {}, sm, d);
  ASSERT_TRUE(s) << format_diagnostics(d, sm);
  ASSERT_EQ(s->lights.size(), 5u);
  const WorldBounds b = world_bounds(s->objects);
  const float r = glm::length(b.max - b.min) * 0.5f;
  // The brightest, Point.004 (180 cd, red 1), gives 1 at distance r.
  EXPECT_NEAR(s->lights[4].diffuse.x, r * r, 1e-5 * r * r);
  EXPECT_NEAR(s->lights[0].diffuse.x, 15.0f * r * r / 180.0f, 1e-5 * r * r);

  Diagnostics d2;
  LoadOptions o;
  o.overrides.push_back({"x", "1"});
  EXPECT_FALSE(load_scene(kData + "Box/Box.glb", o, sm, d2));
  EXPECT_EQ(d2.items().at(0).message,
            "--set x: \"" + kData + "Box/Box.glb\" is a glTF file, which has no parameters");
}

TEST(GltfScene, Color0BecomesVertexColoursThatReplaceTheMaterial) {
  // tests/data/gltf/VertexColors: one triangle, COLOR_0 red, green, blue, a white material.
  SourceManager sm;
  Diagnostics d;
  auto s = load_scene(kData + "VertexColors/triangle_colors.gltf", {}, sm, d);
  ASSERT_TRUE(s) << format_diagnostics(d, sm);
  EXPECT_TRUE(d.items().empty()) << format_diagnostics(d, sm);  // no "not rendered" warning
  ASSERT_EQ(s->objects.size(), 1u);
  const Object& o = s->objects[0];
  EXPECT_EQ(o.mesh->colors, (std::vector<vec3>{vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)}));
  // The white material alone would give r = g = b everywhere; with the colours, a point lit
  // by any lights has colour × (the same light factor) in every channel, so near each vertex
  // its own channel dominates and the other two stay small.
  const render::RenderResult r = render::render(*s, {});
  int red = 0, green = 0, blue = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const float* p = r.image.pixel(x, y);
      const float sum = p[0] + p[1] + p[2];
      if (sum <= 0.05f) continue;
      red += p[0] > 0.8f * sum ? 1 : 0;
      green += p[1] > 0.8f * sum ? 1 : 0;
      blue += p[2] > 0.8f * sum ? 1 : 0;
    }
  EXPECT_GT(red, 0);
  EXPECT_GT(green, 0);
  EXPECT_GT(blue, 0);
}

}  // namespace
}  // namespace glint::scene
