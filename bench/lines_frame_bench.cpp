// Edge-line cost on the 1080p bench frame (issue 8: at most 1.5x the frame without lines):
// tests/conformance/glint/bench.glint as it is, and the same scene with a top-level
// `lines { silhouette on  crease CREASE }` (lines on every object), rendered alternately in one
// process, K frames each after one warm-up frame each; prints every frame's time, the medians,
// their spread (min..max) and the ratio of the medians.
//
//   lines_frame_bench [--frames K] [--threads T] [--crease 30deg]
//
// Run from the repository root.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/render/render.h"
#include "glint/scene/load.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

glint::Scene load(const std::string& text) {
  glint::SourceManager sources;
  glint::Diagnostics diags;
  auto s = glint::scene::load_scene_text("tests/conformance/glint/bench.glint", text, {}, sources,
                                         diags);
  if (!s) {
    std::fprintf(stderr, "%s", glint::format_diagnostics(diags, sources).c_str());
    std::exit(1);
  }
  return *s;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 9, threads = 0;
  std::string crease = "30deg";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::atoi(argv[i + 1]);
    if (a == "--threads") threads = std::atoi(argv[i + 1]);
    if (a == "--crease") crease = argv[i + 1];
  }
  std::ifstream in("tests/conformance/glint/bench.glint");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.empty()) {
    std::fprintf(stderr, "run from the repository root\n");
    return 1;
  }
  const glint::Scene plain = load(text);
  const glint::Scene lined =
      load(text + "\nlines { silhouette on  crease " + crease + "  boundary off }\n");
  glint::render::RenderOptions options;
  options.threads = threads;
  glint::render::RenderResult a, b;
  glint::render::render(plain, options, a);  // warm-up
  glint::render::render(lined, options, b);
  std::vector<double> ta, tb, post;
  for (int f = 0; f < frames; ++f) {
    for (int which = 0; which < 2; ++which) {
      const auto t0 = std::chrono::steady_clock::now();
      glint::render::render(which ? lined : plain, options, which ? b : a);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      (which ? tb : ta).push_back(ms);
      if (which) post.push_back(b.stats.post_ms);
      std::printf("frame %d %-8s %8.1f ms\n", f, which ? "lines" : "no-lines", ms);
    }
  }
  const double ma = median(ta), mb = median(tb);
  std::printf("no lines: median %.1f ms (min %.1f, max %.1f)\n", ma,
              *std::min_element(ta.begin(), ta.end()), *std::max_element(ta.begin(), ta.end()));
  std::printf("lines:    median %.1f ms (min %.1f, max %.1f); lines pass median %.1f ms\n", mb,
              *std::min_element(tb.begin(), tb.end()), *std::max_element(tb.begin(), tb.end()),
              median(post));
  std::printf("ratio of medians: %.3f (limit 1.5)\n", mb / ma);
  return 0;
}
