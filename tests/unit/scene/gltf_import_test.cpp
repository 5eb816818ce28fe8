#include "glint/scene/gltf_import.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "glint/render/render.h"

namespace fs = std::filesystem;
using namespace glint;
using namespace glint::scene;

namespace {

const std::string kData = std::string(GLINT_SOURCE_DIR) + "/tests/data/gltf/";
// $GLINT_SHARED_DIR when set (a worktree outside the main checkout), else the build's.
const std::string kShared =
    std::string(std::getenv("GLINT_SHARED_DIR") ? std::getenv("GLINT_SHARED_DIR")
                                                : GLINT_SHARED_DIR) +
    "/assets/gltf/";
constexpr FileLoc kEntry{0, 7, 1, 4};

io::GltfModel load(const std::string& path) {
  Diagnostics d;
  auto m = io::load_gltf(path, {}, kEntry, d);
  EXPECT_TRUE(m) << path;
  return m ? *m : io::GltfModel{};
}

GltfImport import(const io::GltfModel& m, const GltfImportOptions& o = {}) {
  Diagnostics d;
  GltfImport out = import_gltf(m, o, kEntry, d);
  EXPECT_FALSE(d.has_errors());
  return out;
}

vec3 world_point(const Object& o, uint32_t v) {
  return vec3(o.model * vec4(o.mesh->positions[v], 1.0f));
}

// What the vertex stage does with a normal: inverse transpose of the model, normalised.
vec3 world_normal(const Object& o, const vec3& n) {
  return glm::normalize(glm::transpose(glm::inverse(mat3(o.model))) * n);
}

// Fraction of triangles whose world winding (cross(b - a, c - a)) agrees with the world face
// normal and with the vertex normals: 1 when front faces are where the normals say.
void expect_consistent_winding(const Object& o, bool vertex_normals = true) {
  const geom::Mesh& m = *o.mesh;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const vec3 a = world_point(o, m.indices[3 * t]), b = world_point(o, m.indices[3 * t + 1]),
               c = world_point(o, m.indices[3 * t + 2]);
    const vec3 g = glm::cross(b - a, c - a);
    if (glm::length(g) < 1e-12f) continue;
    EXPECT_GT(glm::dot(glm::normalize(g), world_normal(o, m.face_normals[t])), 0.999f) << t;
    // Smooth normals from a file may lean away from a sliver's face, never turn around.
    for (int k = 0; vertex_normals && k < 3; ++k)
      EXPECT_GT(glm::dot(glm::normalize(g), world_normal(o, m.normals[m.indices[3 * t + k]])),
                -1e-2f)
          << o.name << " " << t;
  }
}

TEST(GltfImport, TruckWorldBoundsMatchAHandComputation) {
  const GltfImport truck = import(load(kData + "CesiumMilkTruck/CesiumMilkTruck.glb"));
  ASSERT_EQ(truck.objects.size(), 5u);
  EXPECT_EQ(truck.mesh_count, 4u);
  EXPECT_EQ(truck.objects[3].mesh, truck.objects[4].mesh);  // both wheel nodes, one mesh
  // Yup2Zup's quaternion (0.5, -0.5, 0.5, 0.5) maps truck (x, y, z) to world (-y, -z, x).
  // The body (accessor 4's min/max) decides x, z and the top of y: its truck-space box is
  // [-2.43091011, 2.43799996] x [-1.39600003, 1.39600003] x [-2.58436990, -0.26679999].
  // The wheels (radius 0.4278, axle height 0.42772201, turned -10.15 deg about their axle,
  // which keeps them within their radius) reach lower than the body: world y min lies
  // between 0.42772201 - 0.42780000 and the body's 0.2668.
  const WorldBounds b = world_bounds(truck.objects);
  EXPECT_NEAR(b.min.x, -1.3960000276565552, 1e-6);
  EXPECT_NEAR(b.max.x, 1.3960000276565552, 1e-6);
  EXPECT_NEAR(b.max.y, 2.5843698978424072, 1e-6);
  EXPECT_NEAR(b.min.z, -2.430910110473633, 1e-6);
  EXPECT_NEAR(b.max.z, 2.437999963760376, 1e-6);
  EXPECT_GE(b.min.y, 0.4277220070362091 - 0.4277999997138977 - 1e-6);
  EXPECT_LT(b.min.y, 0.01);

  // The entry's placement applies after the hierarchy; names get the entry's prefix.
  GltfImportOptions o;
  o.placement = glm::translate(mat4(1.0f), vec3(10.0f, 0.0f, 0.0f));
  o.name_prefix = "truck";
  const GltfImport moved = import(load(kData + "CesiumMilkTruck/CesiumMilkTruck.glb"), o);
  EXPECT_EQ(moved.objects[4].name, "truck/Wheels.001/0");
  // Body (truck, glass, window_trim), then the two wheels.
  EXPECT_EQ(moved.object_material, (std::vector<int>{1, 2, 3, 0, 0}));
  const WorldBounds mb = world_bounds(moved.objects);
  EXPECT_NEAR(mb.min.x, 10.0 - 1.3960000276565552, 1e-5);
  EXPECT_NEAR(mb.max.x, 10.0 + 1.3960000276565552, 1e-5);
}

TEST(GltfImport, NonUniformScaleGivesUnitPerpendicularNormals) {
  const std::string p = kShared + "TransmissionTest/TransmissionTest.glb";
  if (!fs::exists(p)) GTEST_SKIP() << p << " is absent";
  const GltfImport scene = import(load(p));
  size_t labels = 0;
  for (const Object& o : scene.objects) {
    for (const vec3& n : o.mesh->normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-6);
    // The cloth's file normals turn against two folded slivers (triangles 617 and 34060):
    // only its face normals are checked.
    const bool label = o.name.find("Label") != std::string::npos;
    expect_consistent_winding(o, label);
    if (!label) continue;
    // The labels are flat, under scales like [0.083, 0.156, 0.156]: every world normal must
    // be perpendicular to every world edge of its triangles.
    ++labels;
    const geom::Mesh& m = *o.mesh;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
      const vec3 a = world_point(o, m.indices[3 * t]), b = world_point(o, m.indices[3 * t + 1]),
                 c = world_point(o, m.indices[3 * t + 2]);
      for (int k = 0; k < 3; ++k) {
        const vec3 n = world_normal(o, m.normals[m.indices[3 * t + k]]);
        if (glm::length(b - a) > 1e-6f)
          EXPECT_NEAR(glm::dot(n, glm::normalize(b - a)), 0.0f, 2e-3) << o.name << " " << t;
        if (glm::length(c - a) > 1e-6f)
          EXPECT_NEAR(glm::dot(n, glm::normalize(c - a)), 0.0f, 2e-3) << o.name << " " << t;
      }
    }
  }
  EXPECT_EQ(labels, 9u);
}

// A hand-made one-node model: a unit square at z = 0.5 facing +z, under `world`.
io::GltfModel square_model(const mat4& world, bool with_normals) {
  io::GltfModel m;
  m.path = "square.gltf";
  io::GltfGeometry g;
  g.positions = {{-1, -1, 0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}};
  if (with_normals) g.normals = std::vector<vec3>(4, vec3(0, 0, 2));  // not unit on purpose
  g.indices = {0, 1, 2, 0, 2, 3};
  m.geometries.push_back(g);
  io::GltfInstance i;
  i.name = "sq/0";
  i.world = world;
  m.instances.push_back(i);
  return m;
}

TEST(GltfImport, SyntheticNonUniformScaleKeepsNormalsPerpendicular) {
  // A square tilted 30 deg about x, then stretched 4x along y: the naive M*n is wrong.
  const mat4 w = glm::scale(mat4(1.0f), vec3(1, 4, 1)) *
                 glm::rotate(mat4(1.0f), float(std::numbers::pi / 6), vec3(1, 0, 0));
  const GltfImport s = import(square_model(w, true));
  const Object& o = s.objects[0];
  EXPECT_EQ(o.mesh->normals[0], vec3(0, 0, 1));  // normalised in object space
  const vec3 n = world_normal(o, o.mesh->normals[0]);
  EXPECT_NEAR(glm::dot(n, glm::normalize(world_point(o, 1) - world_point(o, 0))), 0.0f, 1e-6);
  EXPECT_NEAR(glm::dot(n, glm::normalize(world_point(o, 2) - world_point(o, 1))), 0.0f, 1e-6);
  expect_consistent_winding(o);
}

// Renders `objects` lit by a light at +z seen from +z; returns the centre pixel's red.
float centre_red(const std::vector<Object>& objects) {
  Scene scene;
  scene.image.width = 16;
  scene.image.height = 16;
  scene.camera.position = vec3(0, 0, 5);
  Light l;
  l.type = LightType::directional;
  l.direction = vec3(0, 0, -1);
  scene.lights.push_back(l);
  scene.objects = objects;
  const render::RenderResult r = render::render(scene, {});
  return r.image.pixels[(size_t(8) * 16 + 8) * size_t(r.image.channels())];
}

TEST(GltfImport, MirroredNodeRendersFrontFacesOutward) {
  // Box.glb's cube, its root matrix replaced by a mirror in x (det < 0).
  io::GltfModel box = load(kData + "Box/Box.glb");
  const io::GltfModel plain = box;
  box.instances[0].world = glm::scale(mat4(1.0f), vec3(-1, 1, 1));
  const GltfImport mirrored = import(box);
  const Object& o = mirrored.objects[0];
  EXPECT_EQ(mirrored.mesh_count, 2u);  // the cube and its mirrored copy
  EXPECT_EQ(o.cull, CullMode::back);   // "Red" is single-sided
  EXPECT_GT(glm::determinant(mat3(o.model)), 0.0f);
  expect_consistent_winding(o);
  // Every front face of the closed cube faces away from its centre.
  for (size_t t = 0; t < o.mesh->triangle_count(); ++t) {
    const vec3 a = world_point(o, o.mesh->indices[3 * t]);
    const vec3 b = world_point(o, o.mesh->indices[3 * t + 1]);
    const vec3 c = world_point(o, o.mesh->indices[3 * t + 2]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f), 0.0f) << t;
  }
  // Rendered with back faces culled, the face towards the camera is lit head-on:
  // 0.2 x 0.8 ambient + 0.8 diffuse + 0.04 specular ((n.h)^1 = 1) = 1; the inside of the far
  // face, which a wrong winding would show, gets the ambient 0.16 only.
  EXPECT_NEAR(centre_red(mirrored.objects), 1.0f, 1e-6);
  EXPECT_NEAR(centre_red(import(plain).objects), 1.0f, 1e-6);
}

TEST(GltfImport, FoxWithoutIndexBufferRenders) {
  // Fitted into the unit cube around the origin (its own units are centimetre-like).
  const io::GltfModel model = load(kData + "Fox/Fox.glb");
  const WorldBounds b = world_bounds(import(model).objects);
  const vec3 size = b.max - b.min;
  GltfImportOptions o;
  o.placement = glm::scale(mat4(1.0f), vec3(2.0f / std::max({size.x, size.y, size.z}))) *
                glm::translate(mat4(1.0f), -(b.min + b.max) * 0.5f);
  Scene scene;
  scene.image.width = 32;
  scene.image.height = 32;
  scene.camera.position = vec3(3, 0, 0);  // from the side: the fox is longest along z
  scene.lights.push_back(Light{});
  scene.objects = import(model, o).objects;
  const render::RenderResult r = render::render(scene, {});
  EXPECT_EQ(r.stats.triangles, 576u);
  EXPECT_GT(r.stats.covered_samples, 100u) << r.stats.covered_samples;  // of 1024
}

TEST(GltfImport, MissingNormalsAreFlatOrSmoothAsAsked) {
  const GltfImport fox = import(load(kData + "Fox/Fox.glb"));
  const geom::Mesh& m = *fox.objects[0].mesh;
  size_t checked = 0;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    if (glm::length(m.face_normals[t]) == 0.0f) continue;
    for (int k = 0; k < 3; ++k) {
      const vec3 n = m.normals[m.indices[3 * t + k]];
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-6);
      EXPECT_GT(glm::dot(n, m.face_normals[t]), 1.0f - 1e-6f) << t;
    }
    ++checked;
  }
  EXPECT_GT(checked, 500u);

  // A tent of two faces meeting at 90 deg: flat splits the ridge, smooth (180) shares it.
  io::GltfModel tent = square_model(mat4(1.0f), false);
  tent.geometries[0].positions = {{-1, 0, 0}, {0, 0, 1}, {0, 1, 1},
                                  {-1, 1, 0}, {1, 0, 0}, {1, 1, 0}};
  tent.geometries[0].indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
  const GltfImport flat = import(tent);
  EXPECT_EQ(flat.objects[0].mesh->vertex_count(), 8u);  // ridge vertices split
  GltfImportOptions smooth;
  smooth.smooth_crease_deg = 180.0f;
  const GltfImport round = import(tent, smooth);
  ASSERT_EQ(round.objects[0].mesh->vertex_count(), 6u);
  const vec3 ridge = round.objects[0].mesh->normals[1];
  EXPECT_NEAR(ridge.x, 0.0f, 1e-6);
  EXPECT_NEAR(ridge.z, 1.0f, 1e-6);
}

TEST(GltfImport, PbrFactorsMapToGlMaterials) {
  const GltfImport box = import(load(kData + "Box/Box.glb"));
  const Material& red = box.objects[0].front;
  EXPECT_EQ(red.name, "Red");
  EXPECT_EQ(red.diffuse, vec3(0.800000011920929f, 0, 0));  // metallic 0: all diffuse
  EXPECT_EQ(red.ambient, red.diffuse);
  EXPECT_EQ(red.specular, vec3(0.04f));
  EXPECT_EQ(red.shininess, vec3(1.0f));  // roughness 1: 2/1 - 2 = 0, raised to the floor 1
  EXPECT_EQ(red.emission, vec3(0.0f));
  EXPECT_EQ(red.loc.line, kEntry.line);
  EXPECT_FALSE(box.objects[0].back.has_value());

  io::GltfMaterial gold;
  gold.name = "gold";
  gold.base_color = vec4(1.0f, 0.75f, 0.25f, 1.0f);
  gold.metallic = 1.0f;
  gold.roughness = 0.5f;
  gold.emissive = vec3(0.5f, 0, 0);
  const Material g = gltf_material(gold, kEntry);
  EXPECT_EQ(g.diffuse, vec3(0.0f));
  EXPECT_EQ(g.specular, vec3(1.0f, 0.75f, 0.25f));
  EXPECT_EQ(g.shininess, vec3(30.0f));  // 2 / 0.5^4 - 2
  EXPECT_EQ(g.emission, vec3(0.5f, 0, 0));
  gold.emissive_textured = true;  // the factor only scales a texture glint does not read
  EXPECT_EQ(gltf_material(gold, kEntry).emission, vec3(0.0f));
  gold.emissive_textured = false;
  gold.metallic = 0.5f;
  gold.roughness = 0.0f;
  const Material half = gltf_material(gold, kEntry);
  EXPECT_EQ(half.diffuse, vec3(0.5f, 0.375f, 0.125f));
  EXPECT_EQ(half.specular, vec3(0.52f, 0.395f, 0.145f));
  EXPECT_EQ(half.shininess, vec3(128.0f));  // clamped at GL's limit

  // No material: glint's default; double-sided: no culling, the same material behind.
  io::GltfModel sq = square_model(mat4(1.0f), true);
  const GltfImport none = import(sq);
  EXPECT_EQ(none.objects[0].front.name, "default");
  EXPECT_EQ(none.objects[0].front.diffuse, vec3(0.8f));
  io::GltfMaterial two;
  two.name = "two";
  two.double_sided = true;
  sq.materials.push_back(two);
  sq.instances[0].material = 0;
  const GltfImport both = import(sq);
  EXPECT_EQ(both.objects[0].cull, CullMode::none);
  ASSERT_TRUE(both.objects[0].back.has_value());
  EXPECT_EQ(both.objects[0].back->name, "two");
}

TEST(GltfImport, LampLightsMapToGlLights) {
  const GltfImport lamp = import(load(kData + "LightsPunctualLamp/LightsPunctualLamp.gltf"));
  ASSERT_EQ(lamp.lights.size(), 5u);
  const Light& l = lamp.lights[0];
  EXPECT_EQ(l.name, "Point");
  EXPECT_EQ(l.type, LightType::point);
  EXPECT_EQ(l.position, vec3(0.04622355476021767f, 0.9077973365783693f, 0.006696629337966442f));
  EXPECT_EQ(l.diffuse, vec3(1.0f, 0.6318749785423279f, 0.23909975588321689f) * 15.0f);
  EXPECT_EQ(l.specular, l.diffuse);
  EXPECT_EQ(l.ambient, vec3(0.0f));
  EXPECT_EQ(l.constant_attenuation, 0.0f);
  EXPECT_EQ(l.linear_attenuation, 0.0f);
  EXPECT_EQ(l.quadratic_attenuation, 1.0f);
  EXPECT_EQ(l.cutoff_deg, kNoSpotCutoffDeg);
  EXPECT_EQ(lamp.lights[1].diffuse, vec3(1.5f));  // no colour: white
  for (const Light& each : lamp.lights) EXPECT_EQ(each.range, kNoLightRange) << each.name;  // none
  GltfImportOptions half;
  half.light_intensity_scale = 0.5f;
  EXPECT_EQ(
      import(load(kData + "LightsPunctualLamp/LightsPunctualLamp.gltf"), half).lights[4].diffuse,
      vec3(1.0f, 0.6278365254402161f, 0.5012403726577759f) * 90.0f);
}

TEST(GltfImport, SpotConesAndDirectionalLights) {
  // glTF's default cone (inner 0, outer pi/4): cutoff 45 deg; half power at
  // cos th = cos 45 + (1 - cos 45) / sqrt 2 = 0.9142136 (th = 23.9 deg),
  // e = ln 0.5 / ln 0.9142136 = -0.6931472 / -0.0896911 = 7.72816.
  EXPECT_NEAR(gltf_spot_exponent(0.0f, float(std::numbers::pi / 4)), 7.72816, 1e-4);
  const double co = std::cos(0.6), ci = std::cos(0.3);
  EXPECT_NEAR(gltf_spot_exponent(0.3f, 0.6f),
              std::log(0.5) / std::log(co + (ci - co) / std::numbers::sqrt2), 1e-4);
  EXPECT_EQ(gltf_spot_exponent(0.0f, 1e-4f), kGltfMaxSpotExponent);

  io::GltfModel m;
  m.path = "lights.gltf";
  io::GltfLight spot;
  spot.name = "s";
  spot.type = io::GltfLightType::spot;
  spot.outer_cone = float(std::numbers::pi / 4);
  spot.position = vec3(1, 2, 3);
  spot.direction = vec3(0, -1, 0);
  spot.range = 5.0f;
  io::GltfLight sun;
  sun.name = "sun";
  sun.type = io::GltfLightType::directional;
  sun.direction = vec3(0, 0, -1);
  sun.intensity = 3.0f;
  m.lights = {spot, sun};
  GltfImportOptions o;
  o.placement = glm::rotate(mat4(1.0f), float(std::numbers::pi / 2), vec3(0, 1, 0));
  Diagnostics d;
  const GltfImport s = import_gltf(m, o, kEntry, d);
  EXPECT_TRUE(d.items().empty());  // the range is honoured, not warned about
  EXPECT_EQ(s.lights[0].type, LightType::spot);
  EXPECT_EQ(s.lights[0].range, 5.0f);
  EXPECT_EQ(s.lights[1].range, kNoLightRange);
  EXPECT_NEAR(s.lights[0].cutoff_deg, 45.0f, 1e-5);
  EXPECT_NEAR(s.lights[0].exponent, 7.72816f, 1e-4);
  // Rotated 90 deg about y: (1, 2, 3) -> (3, 2, -1); -z -> -x.
  EXPECT_NEAR(s.lights[0].position.x, 3.0f, 1e-6);
  EXPECT_NEAR(s.lights[0].position.z, -1.0f, 1e-6);
  EXPECT_NEAR(s.lights[0].direction.y, -1.0f, 1e-6);
  EXPECT_EQ(s.lights[1].type, LightType::directional);
  EXPECT_NEAR(s.lights[1].direction.x, -1.0f, 1e-6);
  EXPECT_EQ(s.lights[1].diffuse, vec3(3.0f));
  EXPECT_EQ(s.lights[1].constant_attenuation, 1.0f);  // untouched: no distance
}

TEST(GltfImport, RangeIsKeptUnscaledAndOnlyForPositionalLights) {
  // KHR_lights_punctual: range is unaffected by scale, so a model placed at 10x keeps it.
  io::GltfModel m;
  m.path = "lights.gltf";
  io::GltfLight bulb;
  bulb.name = "bulb";
  bulb.type = io::GltfLightType::point;
  bulb.range = 2.5f;
  io::GltfLight sun = bulb;
  sun.name = "sun";
  sun.type = io::GltfLightType::directional;
  io::GltfLight open = bulb;
  open.name = "open";
  open.range = 0.0f;  // absent in the file
  m.lights = {bulb, sun, open};
  GltfImportOptions o;
  o.placement = glm::scale(mat4(1.0f), vec3(10.0f));
  Diagnostics d;
  const GltfImport s = import_gltf(m, o, kEntry, d);
  EXPECT_TRUE(d.items().empty());
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].range, 2.5f);
  EXPECT_EQ(s.lights[1].range, kNoLightRange);
  EXPECT_EQ(s.lights[2].range, kNoLightRange);
}

TEST(GltfImport, CamerasKeepTheirNodeTransform) {
  const std::string p = kShared + "TransmissionTest/TransmissionTest.glb";
  if (!fs::exists(p)) GTEST_SKIP() << p << " is absent";
  const GltfImport s = import(load(p));
  ASSERT_EQ(s.cameras.size(), 1u);
  const Camera& c = s.cameras[0].camera;
  EXPECT_EQ(s.cameras[0].name, "render_camera");
  EXPECT_EQ(c.projection, Projection::perspective);
  EXPECT_NEAR(c.position.x, -0.07675539702177048f, 1e-6);
  EXPECT_NEAR(c.position.y, 0.3394200801849365f, 1e-6);
  EXPECT_NEAR(c.position.z, 1.802846074104309f, 1e-6);
  EXPECT_NEAR(c.fov_y_deg, 0.6024156808853149 * 180.0 / std::numbers::pi, 1e-4);
  EXPECT_EQ(c.near_plane, 5.606882768915966e-05f);
  EXPECT_EQ(c.far_plane, 3.0837855339050293f);
  // Looking down the node's -z: mostly towards -z, tilted slightly down (x rotation -8 deg).
  const vec3 f = c.look_at - c.position;
  EXPECT_LT(f.z, -0.98f);
  EXPECT_LT(f.y, 0.0f);
}

TEST(GltfImport, InfiniteFarFramesTheImportedBounds) {
  io::GltfModel m = square_model(mat4(1.0f), true);
  io::GltfCamera cam;
  cam.name = "c";
  cam.yfov = 1.0f;
  cam.znear = 0.001f;
  cam.world = glm::translate(mat4(1.0f), vec3(0, 0, 10));
  m.cameras.push_back(cam);
  const GltfImport s = import(m);
  // Farthest corner of [-1,1]x[-1,1]x[0.5,0.5] from (0,0,10): sqrt(2 + 9.5^2), times 1.01.
  EXPECT_NEAR(s.cameras[0].camera.far_plane, std::sqrt(2.0 + 9.5 * 9.5) * 1.01, 1e-5);
  EXPECT_EQ(s.cameras[0].camera.near_plane, 0.001f);
}

}  // namespace
