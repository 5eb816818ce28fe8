#include "glint/render/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/raster/raster.h"
#include "render/lines_pass.h"
#include "render/shading_pass.h"
#include "render/vertex_stage.h"
#include "render/visible_frame.h"

namespace glint::render {
namespace {

// Triangles per task when post passes get their face normals.
constexpr size_t kFaceNormalGrain = 4096;

int resolve_threads(int requested) {
  return requested > 0 ? requested : par::info::default_concurrency();
}

GeometryKey geometry_key(const Scene& scene) {
  GeometryKey k;
  k.camera = scene.camera;
  k.width = scene.image.width;
  k.height = scene.image.height;
  k.samples = scene.image.samples;
  for (const Object& o : scene.objects) k.objects.push_back({o.mesh, o.model, o.cull, o.normals});
  return k;
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.projection == b.projection && a.position == b.position && a.look_at == b.look_at &&
         a.up == b.up && a.fov_y_deg == b.fov_y_deg && a.ortho_height == b.ortho_height &&
         a.near_plane == b.near_plane && a.far_plane == b.far_plane;
}

// Meshes are compared by content, so a scene built again from the same text (a parameter
// sweep) re-shades: a memcmp of the buffers is far cheaper than rasterizing.
bool same_mesh(const geom::Mesh& a, const geom::Mesh& b) {
  return &a == &b ||
         (a.positions == b.positions && a.indices == b.indices && a.normals == b.normals &&
          a.face_normals == b.face_normals && a.colors == b.colors);
}

raster::Cull to_raster(CullMode c) {
  switch (c) {
    case CullMode::back:
      return raster::Cull::back;
    case CullMode::front:
      return raster::Cull::front;
    case CullMode::none:
      return raster::Cull::none;
  }
  return raster::Cull::none;
}

void resize_image(FloatImage& img, const Scene& scene, const RenderOptions& options) {
  img.width = scene.image.width;
  img.height = scene.image.height;
  img.channel_names = output_channels(options);
  // Every pixel is written by the shading pass.
  img.pixels.resize(size_t(img.width) * size_t(img.height) * img.channel_names.size());
}

// Runs `tile(x0, y0, x1, y1)` over all kTileSize² tiles in parallel.
template <class F>
void for_each_tile(int width, int height, F&& tile) {
  const int tx = (width + raster::kTileSize - 1) / raster::kTileSize;
  const int ty = (height + raster::kTileSize - 1) / raster::kTileSize;
  par::parallel_for(par::blocked_range2d<int>(0, ty, 1, 0, tx, 1),
                    [&](const par::blocked_range2d<int>& r) {
                      for (int j = r.rows().begin(); j < r.rows().end(); ++j)
                        for (int i = r.cols().begin(); i < r.cols().end(); ++i) tile(i, j);
                    });
}

// Runs `f` in the caller's arena, or in a fresh one of options.threads threads.
template <class F>
void in_arena(const RenderOptions& options, F&& f) {
  if (options.arena) {
    options.arena->execute(f);
    return;
  }
  par::task_arena arena(resolve_threads(options.threads));
  arena.execute(f);
}

// ---- The frame's passes, in order. render() runs all of them, reshade() lighting onwards.

// vertex: object -> world -> eye -> clip, normals, face normals.
void vertex_pass(const Scene& scene, VisibleFrame& frame) {
  run_vertex_stage(scene, frame);
}

// setup: clipping, fixed-point triangle setup and binning; a visibility buffer of the size.
void setup_pass(const Scene& scene, VisibleFrame& frame) {
  std::vector<raster::DrawCall> draws;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    draws.push_back({frame.ranges[i].first_triangle, frame.ranges[i].triangle_count,
                     to_raster(scene.objects[i].cull)});
  raster::RasterInput in;
  in.width = scene.image.width;
  in.height = scene.image.height;
  in.samples = scene.image.samples;
  in.clip = frame.clip;
  in.indices = frame.indices;
  in.draws = draws;
  frame.setup = raster::setup(in, std::move(frame.setup));
  if (frame.visibility.width != in.width || frame.visibility.height != in.height ||
      frame.visibility.samples != in.samples)
    frame.visibility = raster::make_visibility(in.width, in.height, in.samples);
}

// tiles: one task per tile; with `rasterize`, rasterize its bin into `target` (the frame's
// own visibility buffer) first, then shade it while it is still in cache.
// `keep`: the frame's tile_weights to fill (one entry per tile already); `kept`: to read.
using TileScratches = par::enumerable_thread_specific<TileScratch>;

RegionCounts tile_pass(const ShadingState& state, const VisibleFrame& frame,
                       const raster::FrameSetup* rasterize, raster::VisibilityBuffer* target,
                       FloatImage& image, std::vector<std::vector<vec3>>* keep = nullptr,
                       TileScratches* reused = nullptr) {
  const int ts = raster::kTileSize;
  const int tiles_x = (image.width + ts - 1) / ts;
  const std::vector<std::vector<vec3>>* kept =
      !keep && !frame.tile_weights.empty() ? &frame.tile_weights : nullptr;
  std::atomic<size_t> shaded{0}, covered{0};
  TileScratches own;
  TileScratches& scratch = reused ? *reused : own;
  for_each_tile(image.width, image.height, [&](int tx, int ty) {
    if (rasterize) raster::rasterize_tile(*rasterize, tx, ty, *target);
    const size_t tile = size_t(ty) * size_t(tiles_x) + size_t(tx);
    const RegionCounts c =
        shade_region(state, frame, tx * ts, ty * ts, std::min(image.width, (tx + 1) * ts),
                     std::min(image.height, (ty + 1) * ts), image, scratch.local(),
                     keep ? &(*keep)[tile] : nullptr, kept ? &(*kept)[tile] : nullptr);
    shaded += c.shaded;
    covered += c.covered;
  });
  return {shaded, covered};
}

// Fills the frame's seen_* lists from its visibility buffer (after the tile pass).
void collect_seen(VisibleFrame& f) {
  std::vector<uint8_t> triangle_seen(f.triangle_object.size(), 0);
  for (const uint32_t id : f.visibility.ids) {
    if (id != raster::kEmptySample) triangle_seen[id & raster::kTriangleIdMask] = 1;
  }
  std::vector<uint8_t> vertex_seen(f.clip.size(), 0);
  f.seen_triangles.clear();
  for (size_t t = 0; t < triangle_seen.size(); ++t) {
    if (!triangle_seen[t]) continue;
    f.seen_triangles.push_back(uint32_t(t));
    for (int k = 0; k < 3; ++k) vertex_seen[f.indices[3 * t + size_t(k)]] = 1;
  }
  f.seen_vertices.clear();
  for (size_t v = 0; v < vertex_seen.size(); ++v) {
    if (vertex_seen[v]) f.seen_vertices.push_back(uint32_t(v));
  }
  // Each object's run: its ranges are disjoint and ascending in object order.
  const auto begins = [&](const std::vector<uint32_t>& seen, auto first) {
    std::vector<size_t> b(f.ranges.size() + 1, seen.size());
    for (size_t o = 0; o < f.ranges.size(); ++o)
      b[o] = size_t(std::lower_bound(seen.begin(), seen.end(), first(f.ranges[o])) - seen.begin());
    return b;
  };
  f.seen_vertex_begin =
      begins(f.seen_vertices, [](const ObjectRange& r) { return r.first_vertex; });
  f.seen_triangle_begin =
      begins(f.seen_triangles, [](const ObjectRange& r) { return r.first_triangle; });
}

// Frame-wide arrays a post pass sees that the frame does not keep (made only for post passes).
struct ViewStorage {
  std::vector<vec3> face_normals;
  std::vector<uint32_t> ranges;
};

// `face_normals`: fill VisibleView::face_normals (a frame-sized array; the lines pass needs it
// only for outlines).
VisibleView visible_view(const VisibleFrame& f, ViewStorage& store, bool face_normals) {
  VisibleView v;
  v.width = f.visibility.width;
  v.height = f.visibility.height;
  v.samples = f.visibility.samples;
  v.ids = {f.visibility.ids.data(), f.visibility.ids.size()};
  v.depth = {f.visibility.depth.data(), f.visibility.depth.size()};
  v.visibility = &f.visibility;
  const size_t nt = face_normals ? f.triangle_object.size() : 0;
  store.face_normals.resize(nt);
  par::parallel_for(par::blocked_range<size_t>(0, nt, kFaceNormalGrain),
                    [&](const par::blocked_range<size_t>& r) {
                      for (size_t t = r.begin(); t < r.end(); ++t)
                        store.face_normals[t] = eye_face_normal(f, uint32_t(t));
                    });
  v.face_normals = store.face_normals;
  v.triangle_object = {f.triangle_object.data(), f.triangle_object.size()};
  v.indices = {f.indices.data(), f.indices.size()};
  v.clip = {f.clip.data(), f.clip.size()};
  v.eye_position = {f.eye_position.data(), f.eye_position.size()};
  v.view = f.view;
  v.projection = f.projection;
  const size_t n = f.ranges.size();
  std::vector<uint32_t>& ranges = store.ranges;
  ranges.resize(3 * n);
  for (size_t i = 0; i < n; ++i) {
    ranges[i] = f.ranges[i].first_triangle;
    ranges[n + i] = f.ranges[i].triangle_count;
    ranges[2 * n + i] = f.ranges[i].first_vertex;
  }
  v.first_triangle = {ranges.data(), n};
  v.triangle_count = {ranges.data() + n, n};
  v.first_vertex = {ranges.data() + 2 * n, n};
  return v;
}

// post: after the tile pass's barrier (tile_pass returns when every tile is done).
void post_passes(const Scene& scene, const RenderOptions& options, const VisibleFrame& frame,
                 FloatImage& image) {
  const bool lines = scene_has_lines(scene);
  if (options.post_passes.empty() && !lines) return;
  ViewStorage store;
  const VisibleView view =
      visible_view(frame, store, !options.post_passes.empty() || scene_has_outlines(scene));
  // The scene's own edge lines first: the caller's passes see the image a plain render gives.
  if (lines) LinesPass().run(scene, view, image);
  for (const auto& pass : options.post_passes) pass->run(scene, view, image);
}

}  // namespace

RenderResult render(const Scene& scene, const RenderOptions& options) {
  RenderResult result;
  render(scene, options, result);
  return result;
}

void render(const Scene& scene, const RenderOptions& options, RenderResult& result) {
  // Reuse the previous frame's buffers when this result is their only owner.
  std::shared_ptr<VisibleFrame> frame;
  if (result.visible && result.visible.use_count() == 1)
    frame = std::const_pointer_cast<VisibleFrame>(std::move(result.visible));
  else
    frame = std::make_shared<VisibleFrame>();
  result.visible.reset();
  frame->key = geometry_key(scene);
  resize_image(result.image, scene, options);
  result.stats = {};
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  in_arena(options, [&] {
    const auto t0 = clock::now();
    vertex_pass(scene, *frame);
    const auto t1 = clock::now();
    setup_pass(scene, *frame);
    const auto t2 = clock::now();
    // A reused frame's lists are the previous visibility's: this frame lights everything.
    frame->seen_vertices.clear();
    frame->seen_triangles.clear();
    frame->seen_vertex_begin.clear();
    frame->seen_triangle_begin.clear();
    ShadingState state;
    prepare_shading(scene, options, *frame, state);
    const auto t3 = clock::now();
    frame->tile_weights.clear();
    if (options.keep_weights) {
      const int ts = raster::kTileSize;
      frame->tile_weights.resize(size_t((result.image.width + ts - 1) / ts) *
                                 size_t((result.image.height + ts - 1) / ts));
    }
    const RegionCounts counts =
        tile_pass(state, *frame, frame->setup.get(), &frame->visibility, result.image,
                  options.keep_weights ? &frame->tile_weights : nullptr);
    if (options.keep_weights) collect_seen(*frame);
    const auto t4 = clock::now();
    post_passes(scene, options, *frame, result.image);
    const auto t5 = clock::now();

    const VisibleFrame& f = *frame;
    const raster::FrameSetup& setup = *f.setup;
    result.stats.triangles = f.triangle_object.size();
    result.stats.triangles_rasterized = raster::setup_triangle_count(setup);
    result.stats.geometry_bytes = f.clip.size() * sizeof(vec4) +
                                  (f.eye_position.size() + f.eye_normal.size()) * sizeof(vec3) +
                                  (f.indices.size() + f.triangle_object.size()) * sizeof(uint32_t);
    result.stats.setup_bytes = raster::setup_memory_bytes(setup);
    result.stats.visibility_bytes =
        f.visibility.ids.size() * sizeof(uint32_t) + f.visibility.depth.size() * sizeof(float);
    result.stats.shading_bytes = (state.vertex_front.size() + state.vertex_back.size() +
                                  state.face_front.size() + state.face_back.size()) *
                                 sizeof(vec3);
    result.stats.image_bytes = result.image.pixels.size() * sizeof(float);
    result.stats.shaded = counts.shaded;
    result.stats.covered_samples = counts.covered;
    result.stats.vertex_ms = ms(t0, t1);
    result.stats.setup_ms = ms(t1, t2);
    result.stats.lighting_ms = ms(t2, t3);
    result.stats.tiles_ms = ms(t3, t4);
    result.stats.post_ms = ms(t4, t5);
  });
  result.visible = std::move(frame);
}

bool can_reshade(const VisibleFrame& visible, const Scene& b, std::string* why) {
  auto fail = [&](std::string reason) {
    if (why) *why = std::move(reason);
    return false;
  };
  const GeometryKey& a = visible.key;
  if (!same_camera(a.camera, b.camera)) return fail("the camera changed");
  if (a.width != b.image.width || a.height != b.image.height) return fail("the image size changed");
  if (a.samples != b.image.samples) return fail("the samples per pixel changed");
  if (a.objects.size() != b.objects.size()) return fail("the number of objects changed");
  // Objects share meshes (a builder makes one per distinct tessellation): each pair of
  // meshes is compared once.
  std::vector<std::pair<const geom::Mesh*, const geom::Mesh*>> equal;
  for (size_t i = 0; i < b.objects.size(); ++i) {
    const auto& o = a.objects[i];
    const Object& n = b.objects[i];
    const std::pair<const geom::Mesh*, const geom::Mesh*> pair(o.mesh.get(), n.mesh.get());
    const bool known = std::find(equal.begin(), equal.end(), pair) != equal.end();
    if (!known && !same_mesh(*o.mesh, *n.mesh))
      return fail(fmt::format("the geometry of object \"{}\" changed", n.name));
    if (!known) equal.push_back(pair);
    if (o.model != n.model || o.cull != n.cull || o.normals != n.normals)
      return fail(fmt::format("the geometry of object \"{}\" changed", n.name));
  }
  return true;
}

FloatImage reshade(const VisibleFrame& visible, const Scene& scene, const RenderOptions& options) {
  FloatImage image;
  reshade(visible, scene, options, image);
  return image;
}

struct ReshadeBuffers {
  FrameVector<vec3> vertex_front, vertex_back, face_front, face_back;
  TileScratches tiles;
};

void reshade(const VisibleFrame& visible, const Scene& scene, const RenderOptions& options,
             FloatImage& image) {
  std::shared_ptr<ReshadeBuffers> buffers;
  reshade(visible, scene, options, image, buffers);
}

void reshade(const VisibleFrame& visible, const Scene& scene, const RenderOptions& options,
             FloatImage& image, std::shared_ptr<ReshadeBuffers>& buffers) {
  std::string why;
  if (!can_reshade(visible, scene, &why))
    throw Error("cannot re-shade from stored visibility: " + why);
  if (!buffers) buffers = std::make_shared<ReshadeBuffers>();
  resize_image(image, scene, options);
  in_arena(options, [&] {
    ShadingState state;
    // prepare_shading resizes them: the capacity stays, the contents are written again.
    const auto lend = [&] {
      std::swap(state.vertex_front, buffers->vertex_front);
      std::swap(state.vertex_back, buffers->vertex_back);
      std::swap(state.face_front, buffers->face_front);
      std::swap(state.face_back, buffers->face_back);
    };
    lend();
    prepare_shading(scene, options, visible, state);
    tile_pass(state, visible, nullptr, nullptr, image, nullptr, &buffers->tiles);
    post_passes(scene, options, visible, image);
    lend();  // back to the buffers
  });
}

}  // namespace glint::render
