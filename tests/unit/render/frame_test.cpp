// The frame's seams: a shading model registered in one place (a row of the model table)
// renders and re-shades, post passes run after the tile pass with the visible frame, and
// the caller's arena is used.
#include <gtest/gtest.h>

#include <cstring>

#include "glint/core/diagnostic.h"
#include "glint/core/parallel.h"
#include "glint/core/source_manager.h"
#include "glint/raster/visibility.h"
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

// An orthographic view of a cube facing the camera, a sphere beside it.
const char* kScene = R"(glint 1
image  { size 64 48  background [0.25 0.5 0.75] }
camera { projection orthographic  height 4  position [0 0 5] }
light sun directional { direction [0 0 -1] }
object box  { cube 1  translate [-1 0 0]  scale 0.5  material { diffuse [0.5 0.25 0.125] }  shading blinn_phong }
object ball { icosphere 2  translate [1.2 0 0]  scale 0.8  material { diffuse [0.75 0.5 0.25] }  shading gouraud }
)";

bool same_bits(const FloatImage& a, const FloatImage& b) {
  return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

// --- A test-only model: unlit albedo (the material's diffuse colour), per sample.
void shade_albedo(const shade::ShadeContext&, const shade::SurfaceBatch& b, shade::ColourOut out) {
  for (size_t i = 0; i < b.points.count; ++i) {
    out.r[i] = b.material->diffuse.r;
    out.g[i] = b.material->diffuse.g;
    out.b[i] = b.material->diffuse.b;
  }
}

// --- And a face-lit one: the face normal as a colour, n/2 + 1/2, once per triangle.
void shade_normal(const shade::ShadeContext&, const shade::SurfaceBatch& b, shade::ColourOut out) {
  for (size_t i = 0; i < b.points.count; ++i) {
    out.r[i] = 0.5f * b.points.nx[i] + 0.5f;
    out.g[i] = 0.5f * b.points.ny[i] + 0.5f;
    out.b[i] = 0.5f * b.points.nz[i] + 0.5f;
  }
}

TEST(ModelTable, ATestModelRegisteredInOneRowRenders) {
  // The one registration: a copy of the table with the blinn_phong and gouraud rows replaced.
  auto table = shade::kModels;
  table[size_t(ShadingModel::blinn_phong)] = {ShadingModel::blinn_phong,   "albedo",
                                              shade::LitAt::sample,        shade::Fetch::computed,
                                              shade::SpecularModel::blinn, &shade_albedo};
  table[size_t(ShadingModel::gouraud)] = {ShadingModel::gouraud,       "face_normal",
                                          shade::LitAt::face,          shade::Fetch::face,
                                          shade::SpecularModel::blinn, &shade_normal};
  const Scene s = scene_from(kScene);
  RenderOptions opt;
  opt.models = table;
  const RenderResult r = render(s, opt);
  const FloatImage& img = r.image;
  // The view is 5.33 x 4 world units over 64 x 48 pixels: pixel (20, 24) sees (-1, 0), the
  // middle of the box's front face; (46, 24) the sphere's centre at x = 1.2.
  const float* box = img.pixel(20, 24);
  EXPECT_EQ(box[0], 0.5f);
  EXPECT_EQ(box[1], 0.25f);
  EXPECT_EQ(box[2], 0.125f);
  // The sphere's centre, seen head on: a triangle around +z, so a face normal near it.
  const float* ball = img.pixel(46, 24);
  EXPECT_NEAR(ball[2], 1.0f, 0.02f);
  EXPECT_NEAR(ball[0], 0.5f, 0.1f);
  // Each of the ball's pixels holds one of its faces' colours (the mesh's face normal through
  // the normal matrix and renormalised: to float rounding).
  std::vector<vec3> faces;
  for (const vec3& n : s.objects[1].mesh->face_normals) faces.push_back(0.5f * n + 0.5f);
  int ball_pixels = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 34; x < img.width; ++x) {  // right of the box
      const float* p = img.pixel(x, y);
      if (p[0] == 0.25f && p[1] == 0.5f && p[2] == 0.75f) continue;  // background
      ++ball_pixels;
      bool found = false;
      for (const vec3& f : faces)
        found |= glm::all(glm::lessThanEqual(glm::abs(vec3(p[0], p[1], p[2]) - f), vec3(1e-6f)));
      EXPECT_TRUE(found) << x << "," << y;
    }
  EXPECT_GT(ball_pixels, 250);  // a disc of radius 9.6 pixels
  // The built-in table gives the GL image, and re-shading with the test table gives the
  // test image: the row is the only switch.
  const FloatImage gl = render(s, {}).image;
  EXPECT_NE(gl.pixel(20, 24)[0], 0.5f);
  EXPECT_TRUE(same_bits(reshade(*r.visible, s, opt), img));
  EXPECT_TRUE(same_bits(reshade(*r.visible, s, {}), gl));
}

TEST(DebugLayers, LeaveTheColourBitForBitAsWithout) {
  // One shading path: the debug layers add channels and change nothing in R, G, B (before,
  // the per-sample models went through the scalar light_point when the layers were on).
  const Scene s = scene_from(R"(glint 1
image { size 80 60  samples 4 }
camera { position [0 0.5 4] }
lighting { two_sided on }
light key spot { position [1 2 3]  direction [-0.3 -0.5 -1]  cutoff 30deg  exponent 5 }
light bulb point { position [-1 1 2]  attenuation [1 0.2 0.1]  diffuse [0.5 0.4 0.3] }
material m { diffuse [0.6 0.4 0.3]  specular [1 1 1]  shininess 17.5  back { diffuse [0.2 0.7 0.2] } }
object a { icosphere 3  translate [-1 0 0]  scale 0.7  material m  shading phong }
object b { icosphere 2  translate [0.5 0 0]  scale 0.7  material m  shading blinn_phong }
object c { cube 2  translate [1.5 0 0]  scale 0.4  material m  shading flat }
object d { plane 2  translate [0 -1 0]  scale 3  material m  shading gouraud }
)");
  const FloatImage plain = render(s, {}).image;
  RenderOptions opt;
  opt.debug_layers = true;
  opt.debug_light = 1;
  const FloatImage debug = render(s, opt).image;
  ASSERT_EQ(debug.channels(), 19);
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x)
      ASSERT_EQ(std::memcmp(plain.pixel(x, y), debug.pixel(x, y), 4 * sizeof(float)), 0)
          << x << "," << y;
}

TEST(ModelTable, GoochRendersThroughItsRow) {
  // The box's front face looks straight at the camera and the light (n.l = 1): pure warm,
  // the paper's k_yellow + beta·k_d from diffuse [0.5 0.25 0.125].
  Scene s = scene_from(kScene);
  for (Object& o : s.objects) o.shading = ShadingModel::gooch;
  const FloatImage img = render(s, {}).image;
  const float* box = img.pixel(20, 24);
  EXPECT_NEAR(box[0], 0.4f + 0.6f * 0.5f, 1e-6f);
  EXPECT_NEAR(box[1], 0.4f + 0.6f * 0.25f, 1e-6f);
  EXPECT_NEAR(box[2], 0.6f * 0.125f, 1e-6f);
}

// A post pass that checks what it sees and marks every covered pixel whose triangle faces
// the eye (face normal z > 0) by setting its alpha to 0.5.
class MarkFrontFacing : public PostPass {
 public:
  std::string_view name() const override { return "mark_front_facing"; }
  void run(const Scene& scene, const VisibleView& f, FloatImage& image) const override {
    ++runs;
    seen_objects = f.triangle_count.size();
    EXPECT_EQ(f.face_normals.size(), f.triangle_object.size());
    EXPECT_EQ(f.indices.size(), 3 * f.triangle_object.size());
    EXPECT_EQ(f.first_triangle.size(), scene.objects.size());
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        const uint32_t id = f.ids[(size_t(y) * size_t(f.width) + size_t(x)) * size_t(f.samples)];
        if (id == raster::kEmptySample) continue;
        if (f.face_normals[id & raster::kTriangleIdMask].z > 0.0f) image.pixel(x, y)[3] = 0.5f;
      }
  }
  mutable int runs = 0;
  mutable size_t seen_objects = 0;
};

TEST(PostPasses, RunAfterTheTilesWithTheVisibleFrame) {
  const Scene s = scene_from(kScene);
  auto pass = std::make_shared<MarkFrontFacing>();
  RenderOptions opt;
  opt.post_passes.push_back(pass);
  const RenderResult r = render(s, opt);
  EXPECT_EQ(pass->runs, 1);
  EXPECT_EQ(pass->seen_objects, 2u);
  const FloatImage plain = render(s, {}).image;
  int marked = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      const float* a = r.image.pixel(x, y);
      const float* b = plain.pixel(x, y);
      EXPECT_EQ(std::memcmp(a, b, 3 * sizeof(float)), 0);  // colour untouched
      marked += a[3] == 0.5f;
      EXPECT_TRUE(a[3] == 0.5f || a[3] == 1.0f);
    }
  EXPECT_EQ(r.image.pixel(20, 24)[3], 0.5f);  // the box's front face
  EXPECT_EQ(r.image.pixel(0, 0)[3], 1.0f);    // background
  EXPECT_GT(marked, 400);
  // reshade runs the same list on the stored frame.
  EXPECT_TRUE(same_bits(reshade(*r.visible, s, opt), r.image));
  EXPECT_EQ(pass->runs, 2);
}

TEST(Arena, TheCallersArenaRunsTheFrame) {
  const Scene s = scene_from(kScene);
  const FloatImage ref = render(s, {}).image;
  for (int threads : {1, 3}) {
    par::task_arena arena(threads);
    // A post pass that records the arena it runs in.
    struct Probe : PostPass {
      std::string_view name() const override { return "probe"; }
      void run(const Scene&, const VisibleView&, FloatImage&) const override {
        concurrency = par::this_task_arena::max_concurrency();
      }
      mutable int concurrency = 0;
    };
    auto probe = std::make_shared<Probe>();
    RenderOptions opt;
    opt.arena = &arena;
    opt.threads = 7;  // ignored: the arena decides
    opt.post_passes.push_back(probe);
    const RenderResult r = render(s, opt);
    EXPECT_EQ(probe->concurrency, threads);
    EXPECT_TRUE(same_bits(r.image, ref));
    EXPECT_TRUE(same_bits(reshade(*r.visible, s, opt), ref));
  }
}

}  // namespace
}  // namespace glint::render
