// glTF import benchmark: for each file given, the median of K runs of io::load_gltf (read,
// parse, check, decode accessors), scene::import_gltf (meshes, normals, materials) and one
// render::render of the result at 1280x720 (Gouraud, one headlight, a camera framing the
// bounds from +z), after one warm-up run. Then the same through the scene path: a scene file
// holding `gltf m "FILE" { }` built by scene::load_scene_text, and the file loaded on its own
// by scene::load_scene (framing camera, default lights, Phong) and rendered at 1280x720.
//
//   gltf_bench [--runs K] FILE...
//
// e.g. gltf_bench ../shared/assets/gltf/SheenCloth/SheenCloth.gltf
//      ../shared/assets/gltf/MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "glint/io/gltf.h"
#include "glint/render/render.h"
#include "glint/scene/gltf_import.h"
#include "glint/scene/load.h"

namespace {

using clock_type = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double ms_since(clock_type::time_point t) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t).count();
}

glint::Scene framed_scene(glint::scene::GltfImport imported) {
  using namespace glint;
  Scene s;
  s.image.width = 1280;
  s.image.height = 720;
  const scene::WorldBounds b = scene::world_bounds(imported.objects);
  const vec3 centre = (b.min + b.max) * 0.5f;
  const float radius = glm::length(b.max - b.min) * 0.5f;
  const float distance = radius / std::sin(glm::radians(s.camera.fov_y_deg * 0.5f));
  s.camera.look_at = centre;
  s.camera.position = centre + vec3(0.0f, 0.0f, distance);
  s.camera.near_plane = distance * 0.01f;
  s.camera.far_plane = distance + 2.0f * radius;
  Light l;
  l.type = LightType::directional;
  l.direction = vec3(0.0f, 0.0f, -1.0f);
  s.lights.push_back(l);
  s.objects = std::move(imported.objects);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glint;
  int runs = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: gltf_bench [--runs K] FILE...\n");
    return 2;
  }
  for (const std::string& f : files) {
    std::vector<double> load_ms, import_ms, render_ms;
    size_t drawn = 0, meshes = 0, objects = 0;
    for (int r = 0; r <= runs; ++r) {
      Diagnostics d;
      auto t = clock_type::now();
      auto model = io::load_gltf(f, {}, kNoLoc, d);
      const double lm = ms_since(t);
      if (!model) {
        std::fprintf(stderr, "%s: load failed\n", f.c_str());
        return 1;
      }
      t = clock_type::now();
      scene::GltfImport imported = scene::import_gltf(*model, {}, kNoLoc, d);
      const double im = ms_since(t);
      objects = imported.objects.size();
      meshes = imported.mesh_count;
      const Scene s = framed_scene(std::move(imported));
      t = clock_type::now();
      const render::RenderResult res = render::render(s, {});
      const double rm = ms_since(t);
      drawn = res.stats.triangles;
      if (r == 0) continue;  // warm-up
      load_ms.push_back(lm);
      import_ms.push_back(im);
      render_ms.push_back(rm);
    }
    std::printf(
        "%s: %zu objects, %zu meshes, %zu triangles drawn; median of %d: load %.2f ms, "
        "import %.2f ms, render 1280x720 %.2f ms\n",
        f.c_str(), objects, meshes, drawn, runs, median(load_ms), median(import_ms),
        median(render_ms));
    std::vector<double> entry_ms, direct_ms, direct_render_ms;
    const std::string text = "glint 1\ngltf m \"" + f + "\" { }\n";
    for (int r = 0; r <= runs; ++r) {
      SourceManager sm;
      Diagnostics d;
      auto t = clock_type::now();
      const auto entry = scene::load_scene_text("bench.glint", text, {}, sm, d);
      const double em = ms_since(t);
      t = clock_type::now();
      auto direct = scene::load_scene(f, {}, sm, d);
      const double dm = ms_since(t);
      if (!entry || !direct) {
        std::fprintf(stderr, "%s: scene path failed\n%s", f.c_str(),
                     format_diagnostics(d, sm).c_str());
        return 1;
      }
      direct->image.width = 1280;
      direct->image.height = 720;
      t = clock_type::now();
      const render::RenderResult res = render::render(*direct, {});
      const double rm = ms_since(t);
      if (r == 0) continue;  // warm-up
      entry_ms.push_back(em);
      direct_ms.push_back(dm);
      direct_render_ms.push_back(rm);
    }
    std::printf(
        "%s: scene path, median of %d: gltf entry built %.2f ms, file on its own loaded %.2f "
        "ms, rendered (Phong, 3 lights) 1280x720 %.2f ms\n",
        f.c_str(), runs, median(entry_ms), median(direct_ms), median(direct_render_ms));
  }
  return 0;
}
