// Conformance against glref, the independent OpenGL renderer (Mesa llvmpipe) in
// ../shared/tools/glref: every glref scene and glint's own scenes in tests/conformance/ are
// rendered by both at 1 sample per pixel and compared as 8-bit values (OIIO's quantisation
// rule on the linear float output, no view transform, as glref writes its PNG).
//
// Requirement, on a CPU with FMA (llvmpipe JIT-compiles for the host, and the fused viewport
// transform it then uses decides which sub-pixel a vertex snaps to; glint fuses the same
// operations, raster/setup.cpp): every pixel within 1/255 and within 2/255, except the few
// pixels each case lists in max_over1 / max_over2, each explained there. glint follows
// llvmpipe's fill rule, snapping and transform order (SPEC 12, "Rasterization"), so an edge
// pixel is no longer an excuse.
// On a CPU without FMA the looser bound of before holds: within 1/255 on at least 99.9% of
// pixels, within 2/255 everywhere except silhouette pixels and edge ties (below).
//
// Silhouette pixels: a pixel whose 3×3 neighbourhood sees more than one object, the
// background, or both a front- and a back-facing surface (the silhouette in npr.md's sense:
// where front and back faces meet; without culling the rim's back faces compete in depth with
// the front ones). Found from a glint render with one flat colour per object and facing.
// Edge ties: pixels whose centre lies within kTieDistance of an edge of the triangle glint
// sees there; one 1/256-pixel step of a snapped vertex may hand such a centre to the
// neighbouring triangle, which flat shading shows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/io/image_writer.h"
#include "glint/render/render.h"
#include "glint/scene/load.h"
#include "render/visible_frame.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

struct Case {
  const char* name;     // tests/conformance/glint/<name>.glint
  const char* json;     // the glref scene
  const char* shading;  // glref --shading override, or nullptr
  // Pixels allowed over 1/255 and over 2/255 (anywhere, silhouettes included) on an FMA CPU.
  size_t max_over1 = 0, max_over2 = 0;
};

const std::string kGlrefScenes = std::string(GLINT_SHARED_DIR) + "/tools/glref/scenes/";
const std::string kOwnScenes = std::string(GLINT_SOURCE_DIR) + "/tests/conformance/";

std::vector<Case> cases() {
  return {
      {"basic", "basic.json", nullptr},
      {"basic_flat", "basic.json", "flat"},
      {"basic_phong", "basic.json", "phong"},
      {"basic_phong-r", "basic.json", "phong-r"},
      {"spot", "spot.json", nullptr},
      {"spot_flat", "spot.json", "flat"},
      {"spot_phong", "spot.json", "phong"},
      {"spot_phong-r", "spot.json", "phong-r"},
      {"lights8", "lights8.json", nullptr},
      {"bench", "bench.json", nullptr},
      // 3 silhouette pixels of 2.07M (of 1M triangles, the rims' back faces in depth ties
      // with the front ones; flat shading shows which won), plus 2 within 1/255-2/255 there.
      {"bench_flat", "bench_flat.json", nullptr, 5, 3},
      {"bench_phong", "bench_phong.json", nullptr},
      {"two_sided", "two_sided.json", nullptr},
      {"nonuniform_scale", "nonuniform_scale.json", nullptr},
      {"attenuation", "attenuation.json", nullptr},
      {"many_lights", "many_lights.json", nullptr},
      {"hdr_flat", "hdr_flat.json", nullptr},
      // Edge scenes written for the fill rule and the vertex transform (small triangles at odd
      // angles, slivers, grids with every vertex on a pixel centre, clipping, culling).
      {"edges_grid_ortho", "edges_grid_ortho.json", nullptr},
      {"edges_grid_ortho_turned", "edges_grid_ortho_turned.json", nullptr},
      {"edges_ortho_wide", "edges_ortho_wide.json", nullptr},
      {"edges_cube_ortho", "edges_cube_ortho.json", nullptr},
      {"edges_cube_ortho_phong", "edges_cube_ortho.json", "phong"},
      {"edges_grid_persp", "edges_grid_persp.json", nullptr},
      {"edges_grid_persp_gouraud", "edges_grid_persp.json", "gouraud"},
      // 3 edge ties (centres within 2/256 pixel of a sliver's edge) on the grazing grid, whose
      // near rows are clipped; not explained further (llvmpipe's clipper may keep a vertex that
      // glint's guard-band clip makes anew, or the reverse).
      {"edges_slivers", "edges_slivers.json", nullptr, 3, 3},
      {"edges_slivers_gouraud", "edges_slivers.json", "gouraud"},
      {"edges_tiny", "edges_tiny.json", nullptr},
      {"edges_tiny_phong", "edges_tiny.json", "phong"},
      {"edges_odd_cubes", "edges_odd_cubes.json", nullptr},
      {"edges_odd_cubes_gouraud", "edges_odd_cubes.json", "gouraud"},
      {"edges_odd_cubes_phong-r", "edges_odd_cubes.json", "phong-r"},
      {"edges_clipped", "edges_clipped.json", nullptr},
      {"edges_clipped_gouraud", "edges_clipped.json", "gouraud"},
      {"edges_odd_size", "edges_odd_size.json", nullptr},
      {"edges_odd_size_phong", "edges_odd_size.json", "phong"},
  };
}

// llvmpipe fuses its viewport multiply-add only where the CPU has FMA.
bool host_has_fma() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

// Two sub-pixel steps (1/256 pixel each).
constexpr double kTieDistance = 2.0 / 256.0;

// True when pixel (x, y)'s centre is within kTieDistance of an edge of its visible triangle.
bool edge_tie(const render::VisibleFrame& f, int x, int y) {
  const uint32_t id = f.visibility.ids[f.visibility.index(x, y, 0)];
  if (id == raster::kEmptySample) return false;
  const uint32_t tri = id & raster::kTriangleIdMask;
  const double w = f.visibility.width, h = f.visibility.height;
  double X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    const vec4 c = f.clip[f.indices[3 * size_t(tri) + size_t(k)]];
    if (c.w <= 0) return false;  // clipped: no simple edge to measure
    X[k] = (double(c.x) / c.w * 0.5 + 0.5) * w;
    Y[k] = (0.5 - double(c.y) / c.w * 0.5) * h;
  }
  const double px = x + 0.5, py = y + 0.5;
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    const double ex = X[j] - X[k], ey = Y[j] - Y[k], len = std::hypot(ex, ey);
    if (len > 0 && std::abs(ex * (py - Y[k]) - ey * (px - X[k])) / len < kTieDistance) return true;
  }
  return false;
}

int quantize(float x) {
  if (x != x) return 0;
  const int v = int(std::roundf(x * 255.0f));
  return v < 0 ? 0 : v > 255 ? 255 : v;
}

Scene load(const std::string& path) {
  SourceManager sources;
  Diagnostics diags;
  auto s = scene::load_scene(path, {}, sources, diags);
  if (!s) ADD_FAILURE() << format_diagnostics(diags, sources);
  return s ? *s : Scene{};
}

// 2·(object index + 1) + (1 if back-facing) per pixel, 0 for the background, from a
// two-sided render with one emission colour per object and facing.
std::vector<int> surface_ids(Scene s) {
  s.lights.clear();
  s.light_model.ambient = vec3(0.0f);
  s.light_model.clamp = false;
  s.light_model.two_sided = true;
  s.image.background = vec3(0.0f);
  for (size_t i = 0; i < s.objects.size(); ++i) {
    Material m;
    m.ambient = m.diffuse = m.specular = vec3(0.0f);
    m.emission = vec3(float(i + 1), 0.0f, 0.0f);
    s.objects[i].front = m;
    m.emission.g = 1.0f;
    s.objects[i].back = m;
    s.objects[i].shading = ShadingModel::flat;
  }
  const FloatImage img = render::render(s, {}).image;
  std::vector<int> ids(size_t(img.width) * size_t(img.height));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      ids[size_t(y) * size_t(img.width) + size_t(x)] =
          2 * int(std::lround(p[0])) + int(std::lround(p[1]));
    }
  return ids;
}

class GlrefConformance : public ::testing::TestWithParam<Case> {};

TEST_P(GlrefConformance, MatchesOpenGL) {
  const Case& c = GetParam();
  const std::string glref = GLINT_GLREF_EXE;
  if (glref.empty() || !fs::exists(glref)) GTEST_SKIP() << "glref not built: skipped";
  std::string json = kOwnScenes + c.json;
  if (!fs::exists(json)) json = kGlrefScenes + c.json;
  if (!fs::exists(json)) GTEST_SKIP() << json << " missing: skipped";

  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "conformance";
  fs::create_directories(dir);
  const std::string prefix = (dir / c.name).string();
  std::string cmd = "LP_NUM_THREADS=2 '" + glref + "' '" + json + "' -o '" + prefix + "'";
  if (c.shading) cmd += std::string(" --shading ") + c.shading;
  cmd += " > '" + prefix + ".log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const FloatImage ref = io::read_image(prefix + ".exr");

  const Scene scene = load(kOwnScenes + "glint/" + c.name + ".glint");
  ASSERT_FALSE(scene.objects.empty());
  const render::RenderResult result = render::render(scene, {});
  const FloatImage& img = result.image;
  ASSERT_EQ(img.width, ref.width);
  ASSERT_EQ(img.height, ref.height);
  const std::vector<int> ids = surface_ids(scene);

  const int w = img.width, h = img.height;
  auto silhouette = [&](int x, int y) {
    const int id = ids[size_t(y) * size_t(w) + size_t(x)];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
        if (ids[size_t(yy) * size_t(w) + size_t(xx)] != id) return true;
      }
    return false;
  };
  size_t within1 = 0, over2 = 0, within2_interior = 0, interior = 0, worst_interior = 0, ties = 0;
  int worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int d = 0;
      for (int k = 0; k < 3; ++k)
        d = std::max(d, std::abs(quantize(img.pixel(x, y)[k]) - quantize(ref.pixel(x, y)[k])));
      worst = std::max(worst, d);
      within1 += d <= 1;
      over2 += d > 2;
      if (!silhouette(x, y) && d > 2 && edge_tie(*result.visible, x, y)) {
        ++ties;
      } else if (!silhouette(x, y)) {
        ++interior;
        within2_interior += d <= 2;
        worst_interior = std::max(worst_interior, size_t(d));
      }
    }
  const double total = double(w) * double(h);
  const double pct1 = 100.0 * double(within1) / total;
  std::printf(
      "[conformance] %-18s within 1/255: %8.4f%% of %zu px; non-silhouette within "
      "2/255: %zu of %zu; max diff %d (non-silhouette %zu); edge ties over 2/255: %zu; "
      "over 1/255: %zu, over 2/255: %zu\n",
      c.name, pct1, size_t(total), within2_interior, interior, worst, worst_interior, ties,
      size_t(total) - within1, over2);
  RecordProperty("within1_percent", std::to_string(pct1));
  RecordProperty("over1", std::to_string(size_t(total) - within1));
  RecordProperty("over2", std::to_string(over2));
  EXPECT_GE(pct1, 99.9);
  EXPECT_EQ(within2_interior, interior);
  EXPECT_LE(double(ties), std::max(1e-5 * total, double(c.max_over2)))
      << "edge ties are rare or they are not ties";
  if (host_has_fma()) {
    EXPECT_LE(size_t(total) - within1, c.max_over1) << "pixels over 1/255";
    EXPECT_LE(over2, c.max_over2) << "pixels over 2/255";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlrefConformance, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) {
                           std::string n = param_info.param.name;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace glint
