#include "render/shading_pass.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>

#include "glint/raster/sample_pattern.h"
#include "glint/raster/visibility.h"
#include "render/shading_models.h"
#include "render/vertex_stage.h"

namespace glint::render {
namespace {

constexpr size_t kLightingGrain = 2048;

bool uses_vertex_colours(ShadingModel m) {
  return m == ShadingModel::gouraud || m == ShadingModel::flat_provoking;
}

bool is_per_pixel(ShadingModel m) {
  return m == ShadingModel::phong || m == ShadingModel::blinn_phong;
}

// Lights `count` points given by `point(i)` -> (p, n) with one material, writing clamp_colour'd
// colours through `store(i, colour)`, in blocks laid out for the batched kernel.
template <class Point, class Store>
void light_points(const ShadingState& s, const shade::SurfaceMaterial& m,
                  shade::SpecularModel model, size_t count, Point&& point, Store&& store) {
  constexpr size_t kBlock = 256;
  std::array<float, kBlock> px, py, pz, nx, ny, nz, r, g, b;
  for (size_t base = 0; base < count; base += kBlock) {
    const size_t n = std::min(kBlock, count - base);
    for (size_t i = 0; i < n; ++i) {
      const auto [p, nn] = point(base + i);
      px[i] = p.x, py[i] = p.y, pz[i] = p.z;
      nx[i] = nn.x, ny[i] = nn.y, nz[i] = nn.z;
    }
    const shade::PointBatch batch{px.data(), py.data(), pz.data(), nx.data(),
                                  ny.data(), nz.data(), n};
    shade::light_batch(s.inputs, m, batch, model, r.data(), g.data(), b.data());
    for (size_t i = 0; i < n; ++i) store(base + i, clamp_colour(vec3(r[i], g[i], b[i]), s.clamp));
  }
}

}  // namespace

std::vector<std::string> output_channels(const RenderOptions& options) {
  std::vector<std::string> names = {"R", "G", "B", "A"};
  if (options.debug_layers) {
    for (const char* layer : {"ambient", "diffuse", "specular", "emission"})
      for (const char* c : {"R", "G", "B"}) names.push_back(std::string(layer) + "." + c);
    if (options.debug_light >= 0) {
      names.push_back("light.n_dot_l");
      names.push_back("light.spot");
      names.push_back("light.attenuation");
    }
  }
  return names;
}

void prepare_shading(const Scene& scene, const RenderOptions& options, const VisibleFrame& frame,
                     ShadingState& state) {
  state.scene = &scene;
  state.lights.clear();
  for (const Light& l : scene.lights) state.lights.push_back(shade::to_eye(l, frame.view));
  state.inputs.scene_ambient = scene.light_model.ambient;
  state.inputs.local_viewer = scene.light_model.local_viewer;
  state.inputs.lights = state.lights;
  state.two_sided = scene.light_model.two_sided;
  state.clamp = scene.light_model.clamp;
  state.background = scene.image.background;
  state.debug = options.debug_layers;
  state.debug_light = options.debug_layers ? options.debug_light : -1;

  state.objects.resize(scene.objects.size());
  bool any_vertex = false, any_face = false;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    auto& s = state.objects[i];
    s.model = o.shading;
    s.front = shade::surface_material(o.front);
    s.back = o.back ? shade::surface_material(*o.back) : s.front;
    any_vertex |= uses_vertex_colours(o.shading);
    any_face |= o.shading == ShadingModel::flat;
  }
  const size_t nv = frame.clip.size(), nt = frame.triangle_object.size();
  state.vertex_front.resize(any_vertex ? nv : 0);
  state.vertex_back.resize(any_vertex && state.two_sided ? nv : 0);
  state.face_front.resize(any_face ? nt : 0);
  state.face_back.resize(any_face && state.two_sided ? nt : 0);

  // GL lights these models per vertex (per face for flat, at the provoking vertex) and clamps
  // before interpolation; that happens here, once per vertex, in parallel over ranges.
  const auto blinn = shade::SpecularModel::blinn;
  tbb::parallel_for(size_t(0), scene.objects.size(), [&](size_t oi) {
    const auto& s = state.objects[oi];
    const ObjectRange& r = frame.ranges[oi];
    const bool vertex = uses_vertex_colours(s.model), face = s.model == ShadingModel::flat;
    if (!vertex && !face) return;
    const size_t first = vertex ? r.first_vertex : r.first_triangle;
    const size_t count = vertex ? r.vertex_count : r.triangle_count;
    tbb::parallel_for(tbb::blocked_range<size_t>(first, first + count, kLightingGrain),
                      [&](const tbb::blocked_range<size_t>& br) {
                        const size_t b0 = br.begin(), n = br.size();
                        auto point = [&](bool back) {
                          return [&, back](size_t i) {
                            const size_t k = b0 + i;
                            // flat: lit once at the provoking (last) vertex, with the face normal.
                            const vec3 p = vertex ? frame.eye_position[k]
                                                  : frame.eye_position[frame.indices[3 * k + 2]];
                            const vec3 nn = vertex ? frame.eye_normal[k]
                                                   : eye_face_normal(frame, scene, uint32_t(k));
                            return std::pair<vec3, vec3>(p, back ? -nn : nn);
                          };
                        };
                        FrameVector<vec3>& front_out =
                            vertex ? state.vertex_front : state.face_front;
                        FrameVector<vec3>& back_out = vertex ? state.vertex_back : state.face_back;
                        light_points(state, s.front, blinn, n, point(false),
                                     [&](size_t i, vec3 c) { front_out[b0 + i] = c; });
                        if (state.two_sided)
                          light_points(state, s.back, blinn, n, point(true),
                                       [&](size_t i, vec3 c) { back_out[b0 + i] = c; });
                      });
  });
}

RegionCounts shade_region(const ShadingState& state, const VisibleFrame& frame, int x0, int y0,
                          int x1, int y1, FloatImage& image, TileScratch& scratch) {
  RegionCounts counts;
  const raster::VisibilityBuffer& vis = frame.visibility;
  const int spp = vis.samples;
  const auto offsets = raster::sample_offsets(spp);
  const int channels = image.channels();
  const int extra = channels - 4;
  const float inv_spp = 1.0f / float(spp);  // exact: spp is a power of two
  const SampleContext ctx{state, frame, float(vis.width), float(vis.height)};

  // 1. Requests: each pixel's distinct triangles in order of first appearance (deterministic),
  //    each to be shaded once at the centroid of the samples it covers (MSAA-style).
  auto& req = scratch.requests;
  req.clear();
  scratch.empty.clear();
  if (spp == 1) {  // the common case: no search, no centroid (the sample is the centre)
    const vec2 centre = offsets[0];
    uint32_t pixel = 0;
    for (int y = y0; y < y1; ++y) {
      const uint32_t* ids = &vis.ids[vis.index(x0, y, 0)];
      for (int x = x0; x < x1; ++x, ++pixel) {
        const uint32_t id = ids[x - x0];
        const bool empty = id == raster::kEmptySample;
        scratch.empty.push_back(uint8_t(empty));
        if (!empty) req.push_back({id, pixel, 1, vec2(float(x), float(y)) + centre});
      }
    }
  }
  for (int y = y0; y < y1 && spp > 1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const uint32_t* ids = &vis.ids[vis.index(x, y, 0)];
      const size_t first = req.size();
      int empty = 0;
      for (int s = 0; s < spp; ++s) {
        const uint32_t id = ids[s];
        if (id == raster::kEmptySample) {
          ++empty;
          continue;
        }
        size_t k = first;
        while (k < req.size() && req[k].id != id) ++k;
        if (k == req.size()) req.push_back({id, uint32_t(scratch.empty.size()), 0, vec2(0.0f)});
        ++req[k].count;
        req[k].pos += offsets[size_t(s)];
      }
      scratch.empty.push_back(uint8_t(empty));
      for (size_t k = first; k < req.size(); ++k)
        req[k].pos = vec2(float(x), float(y)) + req[k].pos / float(req[k].count);
    }
  }
  counts.shaded = req.size();

  // 2. Colours: per-pixel models in batches (runs of one object and facing), the others
  //    straight from their prepared vertex or face colours.
  const size_t stride = size_t(channels - 1);  // RGB + debug channels (no alpha) per request
  auto& colour = scratch.colour;
  colour.resize(req.size() * stride);
  for (size_t i = 0; i < req.size();) {
    const uint32_t tri = req[i].id & raster::kTriangleIdMask;
    const auto& o = state.objects[frame.triangle_object[tri]];
    if (!is_per_pixel(o.model) || extra > 0) {
      shade_sample(ctx, req[i].id, req[i].pos, &colour[i * stride], extra);
      ++i;
      continue;
    }
    const bool back = state.two_sided && (req[i].id & raster::kBackFacingBit) != 0;
    size_t end = i + 1;
    while (end < req.size()) {
      const uint32_t id = req[end].id;
      const uint32_t t = id & raster::kTriangleIdMask;
      if (frame.triangle_object[t] != frame.triangle_object[tri] ||
          (state.two_sided && ((id & raster::kBackFacingBit) != 0) != back))
        break;
      ++end;
    }
    const size_t base = i;
    light_points(
        state, back ? o.back : o.front, specular_model(o.model), end - i,
        [&](size_t k) {
          const Request& r = req[base + k];
          const uint32_t t = r.id & raster::kTriangleIdMask;
          const uint32_t* idx = &frame.indices[3 * size_t(t)];
          const glm::dvec3 b = barycentrics(frame, t, r.pos, ctx.width, ctx.height);
          const vec3 p = interpolate(frame.eye_position, idx, b);
          const vec3 n = glm::normalize(interpolate(frame.eye_normal, idx, b));
          return std::pair<vec3, vec3>(p, back ? -n : n);
        },
        [&](size_t k, vec3 c) {
          float* out = &colour[(base + k) * stride];
          out[0] = c.r, out[1] = c.g, out[2] = c.b;
        });
    i = end;
  }

  // 3. Box resolve in linear light, in request order.
  std::array<float, kMaxChannels> acc;
  size_t k = 0;
  size_t pixel = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x, ++pixel) {
      acc.fill(0.0f);
      for (; k < req.size() && req[k].pixel == pixel; ++k) {
        const float w = float(req[k].count);
        const float* c = &colour[k * stride];
        for (size_t ch = 0; ch < stride; ++ch) acc[ch] += w * c[ch];
      }
      const int empty = scratch.empty[pixel];
      if (empty > 0) {
        const float w = float(empty);
        acc[0] += w * state.background.r;
        acc[1] += w * state.background.g;
        acc[2] += w * state.background.b;
      }
      counts.covered += size_t(spp - empty);
      float* out = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) out[c] = acc[size_t(c)] * inv_spp;
      out[3] = 1.0f;  // the background is opaque, as a GL clear colour with alpha 1
      for (int c = 4; c < channels; ++c) out[c] = acc[size_t(c - 1)] * inv_spp;
    }
  }
  return counts;
}

}  // namespace glint::render
