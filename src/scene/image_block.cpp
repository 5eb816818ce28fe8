// The `image { ... }` and `lighting { ... }` blocks and the top-level `ambient`.
#include <fmt/format.h>

#include <algorithm>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

// The samples per pixel the rasterizer's sample patterns exist for.
constexpr int kSampleCounts[] = {1, 4, 16};

}  // namespace

void build_image(const ast::Entry& block, BuildContext& cx) {
  ImageSettings& im = cx.scene.image;
  EntryReader r(block, cx);
  Values& val = cx.values;
  for (const ast::Entry& e : r.entries()) {
    if (e.key == "size") {
      auto w = r.value(e, 0);
      auto h = r.value(e, 1);
      if (w) set(val.integer(*w, "size", 1, kMaxImageSize), im.width);
      if (h) set(val.integer(*h, "size", 1, kMaxImageSize), im.height);
    } else if (e.key == "samples") {
      if (auto v = r.value(e)) {
        auto n = val.integer(*v, "samples", 1, 16);
        if (n && std::find(std::begin(kSampleCounts), std::end(kSampleCounts), *n) ==
                     std::end(kSampleCounts)) {
          cx.diags.error(v->loc, fmt::format("\"samples\" must be 1, 4 or 16, found {}", *n));
        } else {
          set(n, im.samples);
        }
      }
    } else if (e.key == "background") {
      // `background none`: transparent, alpha = coverage (format/SPEC.md §3).
      if (auto v = r.value(e)) {
        if (v->kind == ast::ValueKind::identifier && v->text == "none") {
          im.transparent = true;
          im.background = vec3(0.0f);
        } else {
          im.transparent = false;
          set(val.rgb(*v, "background"), im.background);
        }
      }
    }
  }
  r.finish();
  const uint64_t samples = uint64_t(im.width) * uint64_t(im.height) * uint64_t(im.samples);
  if (samples > kMaxFrameSamples)
    cx.diags.error(block.loc,
                   fmt::format("the image needs {}x{}x{} = {} samples; the limit is {} "
                               "(8 bytes each for visibility alone)",
                               im.width, im.height, im.samples, samples, kMaxFrameSamples),
                   "lower the size or the samples per pixel");
}

void build_lighting(const ast::Entry& block, BuildContext& cx) {
  LightModel& lm = cx.scene.light_model;
  EntryReader r(block, cx);
  for (const ast::Entry& e : r.entries()) {
    auto v = r.value(e);
    if (!v) continue;
    if (e.key == "two_sided") set(cx.values.boolean(*v, e.key), lm.two_sided);
    if (e.key == "local_viewer") set(cx.values.boolean(*v, e.key), lm.local_viewer);
    if (e.key == "clamp") set(cx.values.boolean(*v, e.key), lm.clamp);
  }
  r.finish();
}

}  // namespace glint::scene
