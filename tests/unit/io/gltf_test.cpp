#include "glint/io/gltf.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>

namespace fs = std::filesystem;
using namespace glint;
using namespace glint::io;

namespace {

const std::string kData = std::string(GLINT_SOURCE_DIR) + "/tests/data/gltf/";
// The team's shared folder: $GLINT_SHARED_DIR when set (a worktree outside the main
// checkout), else the build's ../shared.
const std::string kShared =
    std::string(std::getenv("GLINT_SHARED_DIR") ? std::getenv("GLINT_SHARED_DIR")
                                                : GLINT_SHARED_DIR) +
    "/assets/gltf/";
constexpr FileLoc kEntry{0, 3, 5, 4};  // the scene entry that names the file

std::vector<unsigned char> read_bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::string& p, const std::vector<unsigned char>& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

std::vector<std::string> messages(const Diagnostics& d, Severity s) {
  std::vector<std::string> out;
  for (const Diagnostic& x : d.items())
    if (x.severity == s) out.push_back(x.message);
  return out;
}

size_t drawn_triangles(const GltfModel& m) {
  size_t n = 0;
  for (const GltfInstance& i : m.instances) n += m.geometries[i.geometry].triangle_count();
  return n;
}

size_t distinct_triangles(const GltfModel& m) {
  size_t n = 0;
  for (const GltfGeometry& g : m.geometries) n += g.triangle_count();
  return n;
}

// Binary data for synthetic files, each piece 4-byte aligned.
struct Bin {
  std::vector<unsigned char> bytes;
  template <class T>
  size_t add(const std::vector<T>& v) {
    const size_t at = bytes.size();
    bytes.resize(at + v.size() * sizeof(T));
    std::memcpy(bytes.data() + at, v.data(), v.size() * sizeof(T));
    while (bytes.size() % 4) bytes.push_back(0);
    return at;
  }
};

class GltfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = fs::temp_directory_path() /
            ("glint_gltf_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }

  // m.gltf with `body` (JSON members without "buffers") and m.bin holding `bin`.
  std::string synthetic(const std::string& body, const Bin& bin) {
    write_bytes(path("m.bin"), bin.bytes);
    std::ofstream(path("m.gltf")) << fmt::format(
        R"({{"asset":{{"version":"2.0"}},{},"buffers":[{{"uri":"m.bin","byteLength":{}}}]}})", body,
        bin.bytes.size());
    return path("m.gltf");
  }

  // A copy of Box.glb whose JSON has `from` replaced by `to` (chunk lengths fixed up), and
  // whose BIN chunk has `patch` applied at its offsets.
  std::string edited_box(const std::string& from, const std::string& to,
                         std::vector<std::pair<size_t, uint16_t>> patch = {}) {
    return edited_box({{from, to}}, std::move(patch));
  }
  std::string edited_box(const std::vector<std::pair<std::string, std::string>>& edits,
                         std::vector<std::pair<size_t, uint16_t>> patch = {}) {
    std::vector<unsigned char> b = read_bytes(kData + "Box/Box.glb");
    uint32_t json_len;
    std::memcpy(&json_len, &b[12], 4);
    std::string json(b.begin() + 20, b.begin() + 20 + json_len);
    for (const auto& [from, to] : edits) {
      if (from.empty()) continue;
      const size_t at = json.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) json.replace(at, from.size(), to);
    }
    while (json.size() % 4) json += ' ';
    std::vector<unsigned char> bin(b.begin() + 20 + json_len, b.end());
    for (auto [offset, value] : patch) std::memcpy(&bin[8 + offset], &value, 2);
    std::vector<unsigned char> out(b.begin(), b.begin() + 12);
    const uint32_t n = uint32_t(json.size());
    const uint32_t total = uint32_t(20 + json.size() + bin.size());
    std::memcpy(&out[8], &total, 4);
    out.resize(20);
    std::memcpy(&out[12], &n, 4);
    std::memcpy(&out[16], "JSON", 4);
    out.insert(out.end(), json.begin(), json.end());
    out.insert(out.end(), bin.begin(), bin.end());
    write_bytes(path("box.glb"), out);
    return path("box.glb");
  }

  // The one error of loading `p`, which must fail.
  std::string only_error(const std::string& p, const GltfLoadOptions& o = {}) {
    Diagnostics d;
    auto m = load_gltf(p, o, kEntry, d);
    EXPECT_FALSE(m.has_value());
    const auto errors = messages(d, Severity::error);
    EXPECT_EQ(errors.size(), 1u);
    for (const Diagnostic& x : d.items()) {
      EXPECT_EQ(x.loc.line, kEntry.line);
      EXPECT_EQ(x.loc.column, kEntry.column);
    }
    return errors.empty() ? "" : errors[0];
  }

  fs::path m_dir;
};

TEST_F(GltfTest, BoxLoadsItsOnePrimitiveAndMaterial) {
  Diagnostics d;
  auto m = load_gltf(kData + "Box/Box.glb", {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_TRUE(d.items().empty());
  ASSERT_EQ(m->geometries.size(), 1u);
  ASSERT_EQ(m->instances.size(), 1u);
  const GltfGeometry& g = m->geometries[0];
  EXPECT_EQ(g.positions.size(), 24u);
  EXPECT_EQ(g.normals.size(), 24u);
  EXPECT_TRUE(g.colors.empty());
  EXPECT_EQ(g.triangle_count(), 12u);
  EXPECT_EQ(g.positions[0], vec3(-0.5f, -0.5f, 0.5f));
  EXPECT_EQ(g.normals[0], vec3(0.0f, 0.0f, 1.0f));
  // The root's matrix turns Z-up into Y-up: columns (1,0,0), (0,0,-1), (0,1,0).
  const GltfInstance& i = m->instances[0];
  EXPECT_EQ(i.name, "nodes[1]/0");
  EXPECT_EQ(i.node_path, (std::vector<std::string>{"nodes[0]", "nodes[1]"}));
  EXPECT_EQ(i.world[1], vec4(0.0f, 0.0f, -1.0f, 0.0f));
  EXPECT_EQ(i.world[2], vec4(0.0f, 1.0f, 0.0f, 0.0f));
  ASSERT_EQ(m->materials.size(), 1u);
  EXPECT_EQ(m->materials[0].name, "Red");
  EXPECT_EQ(m->materials[0].base_color, vec4(0.800000011920929f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(m->materials[0].metallic, 0.0f);
  EXPECT_EQ(m->materials[0].roughness, 1.0f);
  EXPECT_FALSE(m->materials[0].double_sided);
  EXPECT_FALSE(m->materials[0].textured);
}

// The counts in ../shared/assets/gltf/README.md: all primitives, and per distinct accessor set.
TEST_F(GltfTest, TriangleCountsEqualTheFilesOwn) {
  struct Case {
    std::string file;
    size_t drawn, distinct, geometries, instances;
  };
  const std::vector<Case> cases = {
      {"Box/Box.glb", 12, 12, 1, 1},
      {"CesiumMilkTruck/CesiumMilkTruck.glb", 3624, 2856, 4, 5},
      {"Fox/Fox.glb", 576, 576, 1, 1},
      {"LightsPunctualLamp/LightsPunctualLamp.gltf", 6000, 6000, 3, 3},
      {"MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb", 1040409, 12209, 26, 123},
  };
  for (const Case& c : cases) {
    Diagnostics d;
    auto m = load_gltf(kData + c.file, {}, kEntry, d);
    ASSERT_TRUE(m) << c.file;
    EXPECT_FALSE(d.has_errors());
    EXPECT_EQ(drawn_triangles(*m), c.drawn) << c.file;
    EXPECT_EQ(distinct_triangles(*m), c.distinct) << c.file;
    EXPECT_EQ(m->geometries.size(), c.geometries) << c.file;
    EXPECT_EQ(m->instances.size(), c.instances) << c.file;
  }
}

TEST_F(GltfTest, TruckHierarchyNamesAndSharedWheels) {
  Diagnostics d;
  const std::string p = kData + "CesiumMilkTruck/CesiumMilkTruck.glb";
  auto m = load_gltf(p, {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_EQ(messages(d, Severity::warning),
            std::vector<std::string>{
                p + ": textures are ignored (2 textured materials): only the factors are used"});
  std::vector<std::string> names;
  for (const GltfInstance& i : m->instances) names.push_back(i.name);
  EXPECT_EQ(names, (std::vector<std::string>{"Cesium_Milk_Truck/0", "Cesium_Milk_Truck/1",
                                             "Cesium_Milk_Truck/2", "Wheels/0", "Wheels.001/0"}));
  const GltfInstance& w1 = m->instances[4];
  EXPECT_EQ(w1.node_path,
            (std::vector<std::string>{"Yup2Zup", "Cesium_Milk_Truck", "Node.001", "Wheels.001"}));
  EXPECT_EQ(m->instances[3].geometry, w1.geometry);  // one wheel mesh, two instances
  EXPECT_EQ(m->instances[3].mesh, 0);
  EXPECT_EQ(w1.node, 2);
  // Yup2Zup maps truck (x, y, z) to (-y, -z, x); Node.001 then moves the axle.
  const vec3 origin = vec3(w1.world * vec4(0.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_NEAR(origin.x, 0.0f, 1e-6);
  EXPECT_NEAR(origin.y, 0.4277220070362091f, 1e-6);
  EXPECT_NEAR(origin.z, -1.352329969406128f, 1e-6);
  EXPECT_EQ(m->materials[2].name, "glass");
  EXPECT_EQ(m->materials[2].base_color,
            vec4(0.0f, 0.04050629958510399f, 0.021240700036287308f, 1.0f));
}

TEST_F(GltfTest, FoxWithoutIndicesLoadsInBindPose) {
  Diagnostics d;
  const std::string p = kData + "Fox/Fox.glb";
  auto m = load_gltf(p, {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_EQ(messages(d, Severity::warning),
            (std::vector<std::string>{
                p + ": skins are ignored: skinned meshes are drawn in their bind pose",
                p + ": textures are ignored (1 textured material): only the factors are used"}));
  const GltfGeometry& g = m->geometries[0];
  ASSERT_EQ(g.positions.size(), 1728u);
  EXPECT_TRUE(g.normals.empty());
  std::vector<uint32_t> expect(1728);
  std::iota(expect.begin(), expect.end(), 0u);
  EXPECT_EQ(g.indices, expect);
  EXPECT_EQ(m->instances[0].name, "fox/0");
  EXPECT_EQ(m->instances[0].world, mat4(1.0f));
}

TEST_F(GltfTest, LampLightsArriveWithPositionsDirectionsColours) {
  Diagnostics d;
  auto m = load_gltf(kData + "LightsPunctualLamp/LightsPunctualLamp.gltf", {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_FALSE(d.has_errors());
  ASSERT_EQ(m->lights.size(), 5u);
  struct Expect {
    const char* name;
    vec3 position, color;
    float intensity;
  };
  // The light nodes' matrix translations and the lights' own colours (white when absent).
  const Expect e[5] = {
      {"Point",
       {0.04622355476021767f, 0.9077973365783693f, 0.006696629337966442f},
       {1.0f, 0.6318749785423279f, 0.23909975588321689f},
       15.0f},
      {"Point.002",
       {0.1754562258720398f, -0.7642198801040649f, -0.005704082548618317f},
       {1.0f, 1.0f, 1.0f},
       1.5f},
      {"Point.003",
       {0.13761821389198303f, 2.066983699798584f, -1.178986430168152f},
       {0.21223080158233645f, 0.5906190276145935f, 0.5583405494689941f},
       80.0f},
      {"Point.001",
       {0.0442890003323555f, 0.25436437129974365f, -1.209032416343689f},
       {0.21223080158233645f, 0.5906190276145935f, 0.5583405494689941f},
       80.0f},
      {"Point.004",
       {0.2920210361480713f, 1.0323998928070068f, 1.5589159727096558f},
       {1.0f, 0.6278365254402161f, 0.5012403726577759f},
       180.0f},
  };
  for (int k = 0; k < 5; ++k) {
    const GltfLight& l = m->lights[size_t(k)];
    EXPECT_EQ(l.name, e[k].name);
    EXPECT_EQ(l.type, GltfLightType::point);
    EXPECT_EQ(l.position, e[k].position) << k;
    EXPECT_EQ(l.color, e[k].color) << k;
    EXPECT_EQ(l.intensity, e[k].intensity);
    EXPECT_EQ(l.range, 0.0f);
    // The node's -Z: minus the matrix's third column (0, 0.99999997, 3.4e-8).
    EXPECT_NEAR(l.direction.x, 0.0f, 1e-7);
    EXPECT_NEAR(l.direction.y, -1.0f, 1e-7);
    EXPECT_NEAR(l.direction.z, -3.422854177870249e-08f, 1e-9);
  }
}

TEST_F(GltfTest, TransmissionTestCameraAndCounts) {
  const std::string p = kShared + "TransmissionTest/TransmissionTest.glb";
  if (!fs::exists(p)) GTEST_SKIP() << p << " is absent";
  Diagnostics d;
  auto m = load_gltf(p, {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_FALSE(d.has_errors());
  EXPECT_EQ(drawn_triangles(*m), 128775u);
  EXPECT_EQ(distinct_triangles(*m), 50879u);  // 7 distinct (indices, POSITION, NORMAL) sets
  ASSERT_EQ(m->cameras.size(), 1u);
  const GltfCamera& c = m->cameras[0];
  EXPECT_EQ(c.name, "render_camera");
  EXPECT_TRUE(c.perspective);
  EXPECT_EQ(c.yfov, 0.6024156808853149f);
  EXPECT_EQ(c.aspect_ratio, 1.3333333730697632f);
  EXPECT_EQ(c.znear, 5.606882768915966e-05f);
  EXPECT_EQ(c.zfar, 3.0837855339050293f);
  EXPECT_NEAR(c.world[3].z, 1.802846074104309f, 1e-6);
  // Duplicate node names get their index: three "BlueTransWithMask" nodes.
  std::vector<std::string> blue;
  for (const GltfInstance& i : m->instances)
    if (i.name.rfind("BlueTransWithMask", 0) == 0) blue.push_back(i.name);
  EXPECT_EQ(blue, (std::vector<std::string>{"BlueTransWithMask[4]/0", "BlueTransWithMask[8]/0",
                                            "BlueTransWithMask[13]/0"}));
}

TEST_F(GltfTest, SheenClothLoadsWithItsRequiredTextureTransform) {
  const std::string p = kShared + "SheenCloth/SheenCloth.gltf";
  if (!fs::exists(p)) GTEST_SKIP() << p << " is absent";
  Diagnostics d;
  auto m = load_gltf(p, {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_FALSE(d.has_errors());
  EXPECT_EQ(drawn_triangles(*m), 115200u);
  EXPECT_EQ(m->geometries[0].positions.size(), 58081u);
}

TEST_F(GltfTest, SceneAndNodeSelectionByName) {
  const std::string p = kData + "CesiumMilkTruck/CesiumMilkTruck.glb";
  {
    Diagnostics d;
    auto m = load_gltf(p, {"Scene", "Node.001"}, kEntry, d);
    ASSERT_TRUE(m);
    ASSERT_EQ(m->instances.size(), 1u);
    EXPECT_EQ(m->instances[0].name, "Wheels.001/0");
    EXPECT_EQ(m->instances[0].node_path.front(), "Yup2Zup");
    // Still placed by its ancestors.
    EXPECT_NEAR(m->instances[0].world[3].z, -1.352329969406128f, 1e-6);
  }
  EXPECT_EQ(only_error(p, {"Scene", "Wheels.01"}),
            p + ": nodes: no node is named \"Wheels.01\" (did you mean \"Wheels.001\"?)");
  EXPECT_EQ(only_error(p, {"Sceen", ""}),
            p + ": scenes: no scene is named \"Sceen\" (did you mean \"Scene\"?)");
}

TEST_F(GltfTest, StripsFansAndByteIndices) {
  Bin bin;
  const size_t pos = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 2, 0});
  const size_t idx = bin.add(std::vector<uint8_t>{0, 1, 2, 3});
  const size_t idx32 = bin.add(std::vector<uint32_t>{4, 3, 2});
  const std::string body = fmt::format(
      R"("scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],)"
      R"("meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1,"mode":5}},)"
      R"({{"attributes":{{"POSITION":0}},"mode":6}},)"
      R"({{"attributes":{{"POSITION":0}},"indices":2}}]}}],)"
      R"("accessors":[{{"bufferView":0,"componentType":5126,"count":5,"type":"VEC3"}},)"
      R"({{"bufferView":1,"componentType":5121,"count":4,"type":"SCALAR"}},)"
      R"({{"bufferView":2,"componentType":5125,"count":3,"type":"SCALAR"}}],)"
      R"("bufferViews":[{{"buffer":0,"byteOffset":{},"byteLength":60}},)"
      R"({{"buffer":0,"byteOffset":{},"byteLength":4}},{{"buffer":0,"byteOffset":{},"byteLength":12}}])",
      pos, idx, idx32);
  Diagnostics d;
  auto m = load_gltf(synthetic(body, bin), {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_TRUE(d.items().empty());
  ASSERT_EQ(m->geometries.size(), 3u);
  // Strip: {v0 v1 v2}, {v1 v3 v2}; fan: {v1 v2 v0}, {v2 v3 v0}, {v3 v4 v0}.
  EXPECT_EQ(m->geometries[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(m->geometries[1].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  EXPECT_EQ(m->geometries[2].indices, (std::vector<uint32_t>{4, 3, 2}));
}

TEST_F(GltfTest, StridedSparseColoursAndSkippedLines) {
  Bin bin;
  // Interleaved position + normal, stride 24.
  const size_t inter =
      bin.add(std::vector<float>{0, 0, 0, 0, 0, 2, 1, 0, 0, 0, 0, 2, 0, 1, 0, 0, 0, 2});
  const size_t col = bin.add(std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0});
  const size_t sp_idx = bin.add(std::vector<uint16_t>{2});
  const size_t sp_val = bin.add(std::vector<float>{5, 6, 7});
  const std::string body = fmt::format(
      R"("scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0,"name":"n"}}],)"
      R"("meshes":[{{"primitives":[)"
      R"({{"attributes":{{"POSITION":0,"NORMAL":1,"COLOR_0":2}}}},)"
      R"({{"attributes":{{"POSITION":3}},"mode":1}},)"
      R"({{"attributes":{{"POSITION":3}},"mode":0}}]}}],)"
      R"("accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}},)"
      R"({{"bufferView":0,"byteOffset":12,"componentType":5126,"count":3,"type":"VEC3"}},)"
      R"({{"bufferView":1,"componentType":5121,"normalized":true,"count":3,"type":"VEC4"}},)"
      R"({{"componentType":5126,"count":3,"type":"VEC3","sparse":{{"count":1,)"
      R"("indices":{{"bufferView":2,"componentType":5123}},"values":{{"bufferView":3}}}}}}],)"
      R"("bufferViews":[{{"buffer":0,"byteOffset":{},"byteLength":72,"byteStride":24}},)"
      R"({{"buffer":0,"byteOffset":{},"byteLength":12}},{{"buffer":0,"byteOffset":{},"byteLength":2}},)"
      R"({{"buffer":0,"byteOffset":{},"byteLength":12}}])",
      inter, col, sp_idx, sp_val);
  const std::string p = synthetic(body, bin);
  Diagnostics d;
  auto m = load_gltf(p, {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_EQ(
      messages(d, Severity::warning),
      (std::vector<std::string>{
          p + ": meshes[0].primitives[1]: LINES primitive skipped (glint draws triangles only)",
          p + ": meshes[0].primitives[2]: POINTS primitive skipped (glint draws triangles "
              "only)"}));
  ASSERT_EQ(m->geometries.size(), 1u);
  const GltfGeometry& g = m->geometries[0];
  EXPECT_EQ(g.positions, (std::vector<vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(g.normals, (std::vector<vec3>(3, vec3(0, 0, 2))));
  EXPECT_EQ(g.colors, (std::vector<vec4>{{1, 0, 0, 1}, {0, 1, 0, 128.0f / 255.0f}, {0, 0, 1, 0}}));
  EXPECT_EQ(m->instances.size(), 1u);

  // The sparse accessor alone (all zeros, element 2 replaced) as the positions.
  std::string sparse_body = body;
  sparse_body.replace(sparse_body.find(R"({"attributes":{"POSITION":0,"NORMAL":1,"COLOR_0":2}})"),
                      std::string(R"({"attributes":{"POSITION":0,"NORMAL":1,"COLOR_0":2}})").size(),
                      R"({"attributes":{"POSITION":3}})");
  Diagnostics d2;
  auto m2 = load_gltf(synthetic(sparse_body, bin), {}, kEntry, d2);
  ASSERT_TRUE(m2);
  EXPECT_EQ(m2->geometries[0].positions, (std::vector<vec3>{{0, 0, 0}, {0, 0, 0}, {5, 6, 7}}));
}

// Corrupt and truncated files: one exact, located error each, and no crash.
TEST_F(GltfTest, TruncatedGlbIsALocatedError) {
  const std::vector<unsigned char> box = read_bytes(kData + "Box/Box.glb");
  write_bytes(path("cut.glb"), {box.begin(), box.begin() + 1000});
  EXPECT_EQ(only_error(path("cut.glb")),
            path("cut.glb") + ": truncated GLB: the header says 1664 bytes, the file has 1000");
  write_bytes(path("cut.glb"), {box.begin(), box.begin() + 8});
  EXPECT_EQ(only_error(path("cut.glb")),
            path("cut.glb") + ": truncated GLB: 8 of the 12 header bytes");
  EXPECT_EQ(only_error(path("none.glb")),
            "cannot read glTF file \"" + path("none.glb") + "\": No such file or directory");
}

TEST_F(GltfTest, EveryTruncationAndByteFlipOfBoxFailsCleanly) {
  const std::vector<unsigned char> box = read_bytes(kData + "Box/Box.glb");
  // A fresh file each time: truncating an existing file is slow on some filesystems.
  for (size_t n = 0; n < box.size(); ++n) {
    const std::string cut = path(fmt::format("cut{}.glb", n));
    write_bytes(cut, {box.begin(), box.begin() + long(n)});
    Diagnostics d;
    EXPECT_FALSE(load_gltf(cut, {}, kEntry, d)) << n;
    EXPECT_TRUE(d.has_errors()) << n;
  }
  for (size_t k = 0; k < box.size(); ++k) {
    std::vector<unsigned char> b = box;
    b[k] ^= 0xa5;
    const std::string flip = path(fmt::format("flip{}.glb", k));
    write_bytes(flip, b);
    Diagnostics d;
    auto m = load_gltf(flip, {}, kEntry, d);
    EXPECT_EQ(m.has_value(), !d.has_errors()) << k;
    if (m) {
      for (const GltfGeometry& g : m->geometries)
        for (uint32_t i : g.indices) ASSERT_LT(i, g.positions.size()) << k;
    }
  }
}

TEST_F(GltfTest, CorruptRangesNameTheGltfElement) {
  // The issue's own example: an index past the vertices (BIN offset 576 is the first index).
  std::string p = edited_box("", "", {{576, 9001}});
  EXPECT_EQ(only_error(p),
            p + ": meshes[0].primitives[0]: index 9001 out of range for 24 vertices");
  p = edited_box(R"("count":36)", R"("count":42)");
  EXPECT_EQ(
      only_error(p),
      p + ": accessors[0]: 42 elements at offset 0 need 84 bytes, bufferViews[0] has 72 bytes");
  p = edited_box(R"("byteOffset":576,"byteLength":72)", R"("byteOffset":600,"byteLength":72)");
  EXPECT_EQ(only_error(p),
            p + ": bufferViews[0]: bytes 600 to 672 lie outside buffers[0] (648 bytes)");
  p = edited_box(R"("byteStride":12)", R"("byteStride":4)");
  EXPECT_EQ(
      only_error(p),
      p + ": bufferViews[1]: byteStride 4 is smaller than the 12-byte elements of accessors[2]");
  p = edited_box(R"({"mesh":0})", R"({"mesh":3})");
  EXPECT_EQ(only_error(p), p + ": nodes[1].mesh: mesh 3 does not exist (the file has 1 mesh)");
  p = edited_box(R"("children":[1])", R"("children":[0])");
  EXPECT_EQ(only_error(p), p + ": nodes[0].children[0]: a node cannot be its own child");
  p = edited_box(R"("componentType":5123)", R"("componentType":5126)");
  EXPECT_EQ(only_error(p),
            p + ": accessors[0]: componentType 5126 is not valid for indices (5121, 5123 or 5125)");
  p = edited_box(R"("indices":0)", R"("indices":7)");
  EXPECT_EQ(only_error(p), p + ": primitive indices accessor out of bounds");  // tinygltf's check
  p = edited_box(R"({"asset")", R"({"extensionsRequired":["KHR_draco_mesh_compression"],"asset")");
  EXPECT_EQ(only_error(p), p + ": extensionsRequired: extension \"KHR_draco_mesh_compression\" is "
                               "required and glint does not support it (compressed geometry)");
  p = edited_box(R"("count":24,"max":[1.0,1.0,1.0],"min":[-1.0,-1.0,-1.0],"type":"VEC3")",
                 R"("count":24,"max":[1.0,1.0,1.0],"min":[-1.0,-1.0,-1.0],"type":"VEC2")");
  EXPECT_EQ(only_error(p), p + ": accessors[1]: NORMAL must be VEC3, found VEC2");
  // Draco in use but not required, and no fallback data behind POSITION.
  p = edited_box({{R"("mode":4,)", R"("mode":4,"extensions":{"KHR_draco_mesh_compression":{}},)"},
                  {R"({"bufferView":1,"byteOffset":288,)", R"({)"}});
  EXPECT_EQ(only_error(p), p + ": meshes[0].primitives[0]: Draco-compressed, without uncompressed "
                               "data (glint does not decode KHR_draco_mesh_compression)");
  // A corrupt count fails at the range check, before anything is allocated for it.
  p = edited_box(R"("count":24)", R"("count":60000000)");
  EXPECT_EQ(only_error(p), p + ": accessors[1]: 60000000 elements at offset 0 need 720000000 "
                               "bytes, bufferViews[1] has 576 bytes");
  p = edited_box(R"("count":36)", R"("count":99999999999)");
  EXPECT_EQ(only_error(p), p + ": accessors[0]: 99999999999 elements are more than glint reads "
                               "from one file (67108864)");
  p = edited_box(R"({"asset")", R"({"asset)");
  EXPECT_EQ(only_error(p), p + ": [json.exception.parse_error.101] parse error at line 1, "
                               "column 11: syntax error while parsing object separator - invalid "
                               "literal; last read: '\"asset:{\"g'; expected ':'");
}

TEST_F(GltfTest, CamerasLightsAndEmissiveStrengthFromExtensions) {
  Bin bin;
  bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  // Node 1 is turned 90 deg about x (quaternion x = sin 45, w = cos 45): its -Z points to +Y.
  const std::string p = synthetic(
      R"("extensionsRequired":["KHR_lights_punctual","KHR_materials_emissive_strength"],)"
      R"("scenes":[{"nodes":[0,1,2]}],)"
      R"("nodes":[{"mesh":0,"name":"tri"},)"
      R"({"name":"spot","translation":[1,2,3],"rotation":[0.7071067811865476,0,0,0.7071067811865476],)"
      R"("extensions":{"KHR_lights_punctual":{"light":0}}},)"
      R"({"camera":0,"translation":[0,0,4]}],)"
      R"("cameras":[{"type":"orthographic","name":"top","orthographic":{"xmag":2,"ymag":1.5,)"
      R"("znear":0.5,"zfar":20}}],)"
      R"("extensions":{"KHR_lights_punctual":{"lights":[{"type":"spot","color":[1,0.5,0.25],)"
      R"("intensity":7,"range":9,"spot":{"innerConeAngle":0.25,"outerConeAngle":0.5}}]}},)"
      R"("materials":[{"name":"glow","emissiveFactor":[1,0.5,0],)"
      R"("extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":4}}}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}])",
      bin);
  Diagnostics d;
  auto m = load_gltf(p, {}, kEntry, d);
  ASSERT_TRUE(m);
  EXPECT_TRUE(d.items().empty());
  ASSERT_EQ(m->lights.size(), 1u);
  const GltfLight& l = m->lights[0];
  EXPECT_EQ(l.name, "spot");  // the light has no name: the node's
  EXPECT_EQ(l.type, GltfLightType::spot);
  EXPECT_EQ(l.position, vec3(1, 2, 3));
  EXPECT_NEAR(l.direction.x, 0.0f, 1e-6);
  EXPECT_NEAR(l.direction.y, 1.0f, 1e-6);
  EXPECT_NEAR(l.direction.z, 0.0f, 1e-6);
  EXPECT_EQ(l.color, vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(l.intensity, 7.0f);
  EXPECT_EQ(l.range, 9.0f);
  EXPECT_EQ(l.inner_cone, 0.25f);
  EXPECT_EQ(l.outer_cone, 0.5f);
  ASSERT_EQ(m->cameras.size(), 1u);
  EXPECT_EQ(m->cameras[0].name, "top");
  EXPECT_FALSE(m->cameras[0].perspective);
  EXPECT_EQ(m->cameras[0].ymag, 1.5f);
  EXPECT_EQ(m->cameras[0].znear, 0.5f);
  EXPECT_EQ(m->cameras[0].zfar, 20.0f);
  EXPECT_EQ(m->cameras[0].world[3], vec4(0, 0, 4, 1));
  EXPECT_EQ(m->materials[0].emissive, vec3(4, 2, 0));
  EXPECT_EQ(m->instances[0].material, 0);
}

TEST_F(GltfTest, MagicNotExtensionDecidesTheFormat) {
  // A GLB named .gltf loads as binary; JSON named .glb loads as JSON.
  fs::copy_file(kData + "Box/Box.glb", path("box.gltf"));
  EXPECT_TRUE(is_glb_file(path("box.gltf")));
  Diagnostics d;
  EXPECT_TRUE(load_gltf(path("box.gltf"), {}, kEntry, d));
  Bin bin;
  bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  const std::string json = synthetic(
      R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}])",
      bin);
  fs::copy_file(json, path("json.glb"));
  EXPECT_FALSE(is_glb_file(path("json.glb")));
  Diagnostics d2;
  auto m = load_gltf(path("json.glb"), {}, kEntry, d2);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->geometries[0].triangle_count(), 1u);
}

}  // namespace
