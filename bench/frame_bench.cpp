// Whole-frame benchmark: glint against glref (OpenGL on Mesa llvmpipe) on the same 1080p
// scene of 49 icospheres (1,003,520 triangles) with 8 lights, per shading model and thread
// count, in one run. Frames are timed the way glref times them: after set-up (scene loaded,
// meshes built), median of K frames after one warm-up frame; a glint frame is the whole of
// render::render (vertex stage, setup, binning, rasterization, shading, resolve). Whole
// processes are timed too (start-up, scene load, one frame, EXR write), for both renderers.
//
//   frame_bench GLREF_EXE GLINT_EXE [--frames K] [--process-runs R] [--models a,b]
//
// Run from the repository root with ../shared beside it (bench/run_frame_bench.sh does).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/render/render.h"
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

std::string run(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p.get())) out.append(buf, n);
  return out;
}

double field(const std::string& text, const std::string& key) {
  const size_t at = text.find(key + "=");
  return at == std::string::npos ? -1.0 : std::atof(text.c_str() + at + key.size() + 1);
}

struct Model {
  const char* name;  // glint shading model
  const char* glint_scene;
  const char* glref_scene;
  const char* glref_shading;  // glref --shading override or nullptr
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: frame_bench GLREF_EXE GLINT_EXE [--frames K] [--process-runs R] "
                 "[--models flat,gouraud,blinn_phong,phong]\n");
    return 2;
  }
  const std::string glref = argv[1], glint_exe = argv[2];
  int frames = 15, process_runs = 3;
  std::string only;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::atoi(argv[i + 1]);
    if (a == "--process-runs") process_runs = std::atoi(argv[i + 1]);
    if (a == "--models") {
      only = ",";
      only += argv[i + 1];
      only += ',';
    }
  }
  auto selected = [&](const char* name) {
    std::string key = ",";
    key += name;
    key += ',';
    return only.empty() || only.find(key) != std::string::npos;
  };
  const std::string glint_dir = "tests/conformance/glint/";
  const std::string glref_dir = "../shared/tools/glref/scenes/";
  const Model models[] = {
      {"flat", "bench_flat", "bench_flat", nullptr},
      {"gouraud", "bench", "bench", nullptr},
      {"blinn_phong", "bench_phong", "bench_phong", nullptr},  // glref "phong"
      {"phong", "bench_phong", "bench_phong", "phong-r"},      // glref "phong-r"
  };

  std::printf("frame_bench: %d frames after 1 warm-up, median; 1920x1080, 1 sample/pixel\n",
              frames);
  std::printf("%-12s %2s | %9s %9s %8s %8s | %11s %8s | %7s\n", "model", "T", "glint_ms", "min_ms",
              "Mtri/s", "Msmp/s", "llvmpipe_ms", "min_ms", "ratio");
  for (const Model& m : models) {
    if (!selected(m.name)) continue;
    glint::SourceManager sources;
    glint::Diagnostics diags;
    auto scene = glint::scene::load_scene(glint_dir + m.glint_scene + ".glint", {}, sources, diags);
    if (!scene) {
      std::fprintf(stderr, "%s", glint::format_diagnostics(diags, sources).c_str());
      return 1;
    }
    if (m.glref_shading) {  // the same scene in glint's reflection-vector model
      for (auto& o : scene->objects) o.shading = glint::ShadingModel::phong;
    }
    for (int threads : {1, 2}) {
      glint::render::RenderOptions opt;
      opt.threads = threads;
      std::vector<double> t, tv, ts, tl, tt;
      glint::render::RenderStats stats;
      // Frame after frame into the same result, as glref draws into the same framebuffer.
      glint::render::RenderResult r;
      for (int f = 0; f <= frames; ++f) {
        const auto t0 = clock_type::now();
        glint::render::render(*scene, opt, r);
        const double ms = ms_since(t0);
        stats = r.stats;
        if (f == 0) continue;
        t.push_back(ms);
        tv.push_back(stats.vertex_ms);
        ts.push_back(stats.setup_ms);
        tl.push_back(stats.lighting_ms);
        tt.push_back(stats.tiles_ms);
      }
      const double med = median(t);
      std::string cmd = "LP_NUM_THREADS=" + std::to_string(threads) + " '" + glref + "' " +
                        glref_dir + m.glref_scene + ".json --frames " + std::to_string(frames);
      if (m.glref_shading) cmd += std::string(" --shading ") + m.glref_shading;
      const std::string out = run(cmd + " 2>&1");
      const double gl = field(out, "median_ms"), gl_min = field(out, "min_ms");
      std::printf("%-12s %2d | %9.1f %9.1f %8.2f %8.2f | %11.1f %8.1f | %7.3f\n", m.name, threads,
                  med, *std::min_element(t.begin(), t.end()), double(stats.triangles) / med / 1e3,
                  double(stats.shaded) / med / 1e3, gl, gl_min, gl > 0 ? med / gl : 0.0);
      std::printf(
          "%-12s    stages (median ms): vertex %.1f, setup+binning %.1f, lighting %.1f, "
          "tiles %.1f\n",
          "", median(tv), median(ts), median(tl), median(tt));
      std::fflush(stdout);
    }
  }

  // Whole processes: start-up + load + one frame + EXR write, median of R runs each.
  std::printf("\nwhole process, median of %d runs (T=2): start-up, load, one frame, EXR write\n",
              process_runs);
  for (const Model& m : models) {
    if (m.glref_shading || !selected(m.name) || process_runs <= 0) continue;
    std::vector<double> g, r;
    for (int i = 0; i < process_runs; ++i) {
      auto t0 = clock_type::now();
      run("'" + glint_exe + "' render " + glint_dir + m.glint_scene +
          ".glint --threads 2 -q -o /tmp/frame_bench_glint.exr 2>&1");
      g.push_back(ms_since(t0));
      t0 = clock_type::now();
      run("LP_NUM_THREADS=2 '" + glref + "' " + glref_dir + m.glref_scene +
          ".json -o /tmp/frame_bench_glref 2>&1");
      r.push_back(ms_since(t0));
    }
    std::printf("%-12s glint %8.1f ms   glref %8.1f ms   ratio %.3f\n", m.name, median(g),
                median(r), median(g) / median(r));
  }
  // Peak memory of one 1080p frame at 4 samples per pixel (gouraud), in a fresh child process
  // so that nothing above counts: the process's peak RSS against the buffers the frame holds.
  std::fflush(stdout);
  if (const pid_t pid = fork(); pid == 0) {
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
    glint::SourceManager sources;
    glint::Diagnostics diags;
    auto scene = glint::scene::load_scene(glint_dir + "bench.glint", {}, sources, diags);
    if (!scene) _exit(1);
    scene->image.samples = 4;
    const glint::render::RenderResult r = glint::render::render(*scene, {});
    rusage after{};
    getrusage(RUSAGE_SELF, &after);
    const auto mib = [](double b) { return b / (1024.0 * 1024.0); };
    const auto& st = r.stats;
    const size_t held = st.geometry_bytes + st.setup_bytes + st.visibility_bytes +
                        st.shading_bytes + st.image_bytes;
    std::printf(
        "\nmemory, 1920x1080 at 4 samples/pixel (gouraud), one frame in a child process:\n"
        "  buffers held: geometry %.1f + setup %.1f + visibility %.1f + shading %.1f + "
        "image %.1f = %.1f MiB\n"
        "  peak RSS %.1f MiB (%.1f MiB before loading the scene: libraries, OCIO/OIIO)\n",
        mib(double(st.geometry_bytes)), mib(double(st.setup_bytes)),
        mib(double(st.visibility_bytes)), mib(double(st.shading_bytes)),
        mib(double(st.image_bytes)), mib(double(held)), double(after.ru_maxrss) / 1024.0,
        double(before.ru_maxrss) / 1024.0);
    std::fflush(stdout);
    _exit(0);
  } else if (pid > 0) {
    int status = 0;
    waitpid(pid, &status, 0);
  }
  return 0;
}
