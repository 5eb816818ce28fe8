// Heightfields built from a scene: the expression at the grid points, an image's pixels, and
// the errors that point inside the strings.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "glint/io/image_writer.h"
#include "glint/scene/expression.h"
#include "glint/scene/load.h"

namespace glint::scene {
namespace {

namespace fs = std::filesystem;

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  std::string errors() const { return format_diagnostics(diags, sm); }
};

std::unique_ptr<Loaded> load(const std::string& text, const std::string& name = "t.glint") {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text(name, text, {}, l->sm, l->diags);
  return l;
}

class TempDir {
 public:
  TempDir() {
    m_dir =
        fs::temp_directory_path() /
        ("glint_heightfield_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir / "maps");
  }
  ~TempDir() { fs::remove_all(m_dir); }
  const fs::path& path() const { return m_dir; }

 private:
  fs::path m_dir;
};

// A w x h RGB image whose R channel is `r(col, row)`, G and B something else.
FloatImage make_image(int w, int h, float (*r)(int, int)) {
  FloatImage img;
  img.width = w;
  img.height = h;
  img.channel_names = {"R", "G", "B"};
  img.pixels.resize(size_t(w) * size_t(h) * 3);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      float* p = img.pixel(col, row);
      p[0] = r(col, row);
      p[1] = 1.0f;
      p[2] = 0.5f;
    }
  return img;
}

TEST(Heightfield, VertexHeightsAreTheExpressionAtTheGridPoints) {
  const std::string text = "0.3*sin(3*x)*cos(2*z) + 0.05*x*x";
  auto l = load("glint 1\nobject hills { heightfield { subdiv 16  height \"" + text + "\" } }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  const geom::Mesh& m = *l->scene->objects[0].mesh;
  ASSERT_EQ(m.positions.size(), 17u * 17u);
  EXPECT_EQ(m.triangle_count(), 2u * 16u * 16u);
  std::vector<ExpressionError> errors;
  std::optional<Expression> e = Expression::parse(text, errors);
  ASSERT_TRUE(e);
  float lo = 1, hi = -1;
  for (const vec3& p : m.positions) {
    EXPECT_FLOAT_EQ(p.y, float(e->evaluate(p.x, p.z)));
    EXPECT_FLOAT_EQ(
        p.y, float(0.3 * std::sin(3.0 * p.x) * std::cos(2.0 * p.z) + 0.05 * double(p.x) * p.x));
    lo = std::min({lo, p.x, p.z});
    hi = std::max({hi, p.x, p.z});
  }
  EXPECT_FLOAT_EQ(lo, -1.0f);  // x and z span [-1, 1]
  EXPECT_FLOAT_EQ(hi, 1.0f);
}

TEST(Heightfield, NormalsComeFromTheGrid) {
  auto l = load("glint 1\nobject s { heightfield { subdiv 4  height \"0.5*x + 0.25*z\" } }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  const vec3 expected = glm::normalize(vec3(-0.5f, 1.0f, -0.25f));
  for (const vec3& n : l->scene->objects[0].mesh->normals) {
    EXPECT_NEAR(n.x, expected.x, 1e-5f);
    EXPECT_NEAR(n.y, expected.y, 1e-5f);
    EXPECT_NEAR(n.z, expected.z, 1e-5f);
  }
}

TEST(Heightfield, SameExpressionSharesATessellation) {
  auto l = load(
      "glint 1\nobject a { heightfield { subdiv 4  height \"x*z\" } }\n"
      "object b { heightfield { height \"x*z\"  subdiv 4 } }\n"
      "object c { heightfield { height \"x*z\"  subdiv 5 } }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  EXPECT_EQ(l->scene->objects[0].mesh, l->scene->objects[1].mesh);
  EXPECT_NE(l->scene->objects[0].mesh, l->scene->objects[2].mesh);
}

TEST(Heightfield, ExpressionFromAParameter) {
  auto l = load("glint 1\nparam h = \"x + z\"\nobject a { heightfield { subdiv 2  height $h } }\n");
  ASSERT_TRUE(l->scene) << l->errors();
  for (const vec3& p : l->scene->objects[0].mesh->positions) EXPECT_FLOAT_EQ(p.y, p.x + p.z);
}

TEST(Heightfield, ImageHeightsAreRedTimesScale) {
  TempDir dir;
  // 8-bit PNG: values on the 1/255 grid survive quantisation exactly.
  auto red = [](int col, int row) { return float(col * 40 + row * 7) / 255.0f; };
  io::write_image((dir.path() / "maps" / "terrain.png").string(), make_image(5, 3, red),
                  {io::PixelType::uint8, {}});
  const std::string scene = (dir.path() / "scene.glint").string();
  std::ofstream(scene) << "glint 1\nobject t { heightfield { image \"maps/terrain.png\"  "
                          "scale 0.5 } }\n";
  SourceManager sm;
  Diagnostics diags;
  auto s = load_scene(scene, {}, sm, diags);
  ASSERT_TRUE(s) << format_diagnostics(diags, sm);
  const geom::Mesh& m = *s->objects[0].mesh;
  ASSERT_EQ(m.positions.size(), 15u);
  EXPECT_EQ(m.triangle_count(), 2u * 4u * 2u);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 5; ++col) {
      const vec3& p = m.positions[size_t(row) * 5 + size_t(col)];
      EXPECT_FLOAT_EQ(p.x, -1.0f + 0.5f * float(col));
      EXPECT_FLOAT_EQ(p.z, -1.0f + float(row));  // top row is z = -1
      EXPECT_FLOAT_EQ(p.y, red(col, row) * 0.5f) << col << " " << row;
    }
}

TEST(Heightfield, ImageScaleDefaultsToOne) {
  TempDir dir;
  io::write_image((dir.path() / "white.exr").string(),
                  make_image(2, 2, [](int, int) { return 1.0f; }), {io::PixelType::float32, {}});
  auto l = load("glint 1\nobject t { heightfield { image \"white.exr\" } }\n",
                (dir.path() / "inline.glint").string());
  ASSERT_TRUE(l->scene) << l->errors();
  for (const vec3& p : l->scene->objects[0].mesh->positions) EXPECT_FLOAT_EQ(p.y, 1.0f);
}

TEST(Heightfield, ImageErrors) {
  TempDir dir;
  io::write_image((dir.path() / "tiny.png").string(),
                  make_image(1, 4, [](int, int) { return 0.0f; }), {io::PixelType::uint8, {}});
  std::ofstream(dir.path() / "junk.png") << "not a png";
  auto l = load(
      "glint 1\nobject a { heightfield { image \"tiny.png\" } }\n"
      "object b { heightfield { image \"junk.png\" } }\n"
      "object c { heightfield { image \"maps\" } }\n",
      (dir.path() / "s.glint").string());
  ASSERT_FALSE(l->scene);
  const std::string p = dir.path().generic_string();
  const auto& items = l->diags.items();
  ASSERT_EQ(items.size(), 3u) << l->errors();
  EXPECT_EQ(items[0].message, "heightfield image \"" + p +
                                  "/tiny.png\" is 1x4 pixels; it must be between 2x2 and "
                                  "4096x4096");
  EXPECT_EQ(items[1].message.rfind("cannot read heightfield image \"" + p + "/junk.png\": ", 0), 0u)
      << items[1].message;
  EXPECT_GT(items[1].message.size(), (p + "/junk.png").size() + 35);  // OIIO says why
  EXPECT_EQ(items[2].message,
            "cannot read heightfield image \"" + p + "/maps\": it is a directory");
  EXPECT_EQ(items[2].loc.line, 4u);
  EXPECT_EQ(items[2].loc.column, 32u);  // the path string
}

TEST(Heightfield, ErrorsInsideTheStringMapThroughEscapes) {
  // `\t` is two bytes in the file and one in the string: the caret must still land on "sinn".
  auto l = load("glint 1\nobject a { heightfield { subdiv 2  height \"x +\\t0.5*sinn(z)\" } }\n");
  ASSERT_FALSE(l->scene);
  ASSERT_EQ(l->diags.items().size(), 1u);
  const Diagnostic& d = l->diags.items()[0];
  EXPECT_EQ(d.message, "unknown function \"sinn\" in height expression");
  EXPECT_EQ(d.loc.line, 2u);
  EXPECT_EQ(d.loc.column, 53u);
  EXPECT_EQ(d.loc.length, 4u);
}

TEST(Heightfield, ErrorsInAParameterPointAtItsUse) {
  auto l =
      load("glint 1\nparam h = \"sinn(x)\"\nobject a { heightfield { subdiv 2  height $h } }\n");
  ASSERT_FALSE(l->scene);
  ASSERT_EQ(l->diags.items().size(), 1u);
  const Diagnostic& d = l->diags.items()[0];
  EXPECT_EQ(d.loc.line, 3u);
  EXPECT_EQ(d.loc.column, 43u);  // the $h
}

TEST(Heightfield, NonFiniteHeightNamesTheFirstVertex) {
  auto l = load(
      "glint 1\nobject a { heightfield { subdiv 4  height \"log(x)\" } }\n"
      "object b { heightfield { subdiv 2  height \"1/(z - 1)\" } }\n");
  ASSERT_FALSE(l->scene);
  ASSERT_EQ(l->diags.items().size(), 2u) << l->errors();
  EXPECT_EQ(l->diags.items()[0].message, "height expression is not a number at x = -1, z = -1");
  EXPECT_EQ(l->diags.items()[1].message, "height expression is infinite (+inf) at x = -1, z = 1");
}

}  // namespace
}  // namespace glint::scene
