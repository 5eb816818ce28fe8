#include "render/shading_pass.h"

#include <array>
#include <optional>
#include <utility>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/raster/sample_pattern.h"
#include "glint/raster/visibility.h"
#include "render/interpolation.h"
#include "render/vertex_stage.h"

namespace glint::render {
namespace {

constexpr size_t kLightingGrain = 2048;

// Runs `model` over `count` points given by `point(i)` -> (p, n) with one material, in
// batches, handing each colour to `store(i, colour)`.
template <class Point, class Store>
void shade_points(const shade::ShadeContext& ctx, const shade::ModelTraits& model,
                  const Material& m, size_t count, PointScratch& sc, Point&& point, Store&& store) {
  for (size_t base = 0; base < count; base += kShadeBatch) {
    const size_t n = std::min(kShadeBatch, count - base);
    for (size_t i = 0; i < n; ++i) {
      const auto [p, nn] = point(base + i);
      sc.px[i] = p.x, sc.py[i] = p.y, sc.pz[i] = p.z;
      sc.nx[i] = nn.x, sc.ny[i] = nn.y, sc.nz[i] = nn.z;
    }
    const shade::SurfaceBatch batch{
        {sc.px.data(), sc.py.data(), sc.pz.data(), sc.nx.data(), sc.ny.data(), sc.nz.data(), n},
        &m};
    model.shade(ctx, batch, {sc.r.data(), sc.g.data(), sc.b.data()});
    for (size_t i = 0; i < n; ++i) store(base + i, vec3(sc.r[i], sc.g[i], sc.b[i]));
  }
}

// A colored object's points (a mesh with vertex colours): as GL_COLOR_MATERIAL with
// GL_AMBIENT_AND_DIFFUSE, point i's colour `color(i)` replaces the material's ambient and
// diffuse, so each point is shaded alone with its own copy of the material. Objects without
// colours never come here and keep the batched path.
template <class Point, class Color, class Store>
void shade_colored_points(const shade::ShadeContext& ctx, const shade::ModelTraits& model,
                          const Material& m, size_t count, PointScratch& sc, Point&& point,
                          Color&& color, Store&& store) {
  Material mc = m;
  for (size_t i = 0; i < count; ++i) {
    const auto [p, nn] = point(i);
    sc.px[0] = p.x, sc.py[0] = p.y, sc.pz[0] = p.z;
    sc.nx[0] = nn.x, sc.ny[0] = nn.y, sc.nz[0] = nn.z;
    mc.ambient = mc.diffuse = color(i);
    const shade::SurfaceBatch batch{
        {sc.px.data(), sc.py.data(), sc.pz.data(), sc.nx.data(), sc.ny.data(), sc.nz.data(), 1},
        &mc};
    model.shade(ctx, batch, {sc.r.data(), sc.g.data(), sc.b.data()});
    store(i, vec3(sc.r[0], sc.g[0], sc.b[0]));
  }
}

// The surface point a model sees for request `r` of triangle `tri`: interpolated for smooth
// fetches, the provoking vertex otherwise (with the face normal for face-lit models).
struct SurfacePoint {
  vec3 p, n;
};
inline SurfacePoint surface_point(const VisibleFrame& f, shade::Fetch fetch, uint32_t tri,
                                  const uint32_t* idx, const glm::dvec3& b, bool back) {
  SurfacePoint s;
  switch (fetch) {
    case shade::Fetch::computed:
    case shade::Fetch::interpolated:
      s.p = interpolate(f.eye_position, idx, b);
      s.n = glm::normalize(interpolate(f.eye_normal, idx, b));
      break;
    case shade::Fetch::provoking:
      s.p = f.eye_position[idx[2]];
      s.n = f.eye_normal[idx[2]];
      break;
    case shade::Fetch::face:
      s.p = f.eye_position[idx[2]];
      s.n = eye_face_normal(f, tri);
      break;
  }
  if (back) s.n = -s.n;
  return s;
}

inline bool needs_barycentrics(shade::Fetch fetch) {
  return fetch == shade::Fetch::computed || fetch == shade::Fetch::interpolated;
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
  state.lights.clear();
  for (const Light& l : scene.lights) state.lights.push_back(shade::to_eye(l, frame.view));
  state.inputs.scene_ambient = scene.light_model.ambient;
  state.inputs.local_viewer = scene.light_model.local_viewer;
  state.inputs.lights = state.lights;
  state.context.lighting = &state.inputs;
  state.context.clamp = scene.light_model.clamp;
  state.two_sided = scene.light_model.two_sided;
  state.background = scene.image.background;
  state.transparent = scene.image.transparent;
  state.debug = options.debug_layers;
  state.debug_light = options.debug_layers ? options.debug_light : -1;

  state.linked.clear();
  state.objects.resize(scene.objects.size());
  bool any_vertex = false, any_face = false;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    auto& s = state.objects[i];
    if (size_t(o.shading) >= options.models.size() ||
        options.models[size_t(o.shading)].model != o.shading)
      throw Error("the shading model table has no row for the model of object \"" + o.name + "\"");
    s.model = &options.models[size_t(o.shading)];
    s.front = o.front;
    s.back = o.back ? *o.back : o.front;
    s.context = &state.context;
    s.inputs = &state.inputs;
    s.debug_light = state.debug_light;
    if (o.lights) {  // light linking: only the listed lights (ambient and emission stay)
      auto& l = state.linked.emplace_back();
      s.debug_light = -1;
      for (const uint32_t li : *o.lights) {
        if (int(li) == state.debug_light) s.debug_light = int(l.lights.size());
        l.lights.push_back(state.lights[li]);
      }
      l.inputs = state.inputs;
      l.inputs.lights = l.lights;
      l.context = state.context;
      l.context.lighting = &l.inputs;
      s.context = &l.context;
      s.inputs = &l.inputs;
    }
    any_vertex |= s.model->lit_at == shade::LitAt::vertex;
    any_face |= s.model->lit_at == shade::LitAt::face;
  }
  const size_t nv = frame.clip.size(), nt = frame.triangle_object.size();
  state.vertex_front.resize(any_vertex ? nv : 0);
  state.vertex_back.resize(any_vertex && state.two_sided ? nv : 0);
  state.face_front.resize(any_face ? nt : 0);
  state.face_back.resize(any_face && state.two_sided ? nt : 0);

  // Face- and vertex-lit models (GL's flat and Gouraud) light once per face or vertex, and
  // GL clamps before interpolation; that happens here, in parallel over ranges.
  // A frame that lists what its visibility sees (a sweep's base frame) has only those lit:
  // each point's colour depends on that point alone, so the seen ones come out the same.
  const bool seen_only = !frame.seen_vertex_begin.empty();
  par::parallel_for(size_t(0), scene.objects.size(), [&](size_t oi) {
    const auto& s = state.objects[oi];
    const ObjectRange& r = frame.ranges[oi];
    if (s.model->lit_at == shade::LitAt::sample) return;
    const bool vertex = s.model->lit_at == shade::LitAt::vertex;
    // Positions 0..count of this object's work map to frame vertices (faces) `at(j)`.
    const std::vector<size_t>& begin = vertex ? frame.seen_vertex_begin : frame.seen_triangle_begin;
    const uint32_t* seen =
        seen_only ? (vertex ? frame.seen_vertices : frame.seen_triangles).data() + begin[oi]
                  : nullptr;
    const size_t first = seen_only ? 0 : vertex ? r.first_vertex : r.first_triangle;
    const size_t count = seen_only ? begin[oi + 1] - begin[oi]
                         : vertex  ? r.vertex_count
                                   : r.triangle_count;
    const auto at = [&](size_t j) { return seen ? size_t(seen[j]) : j; };
    par::parallel_for(
        par::blocked_range<size_t>(first, first + count, kLightingGrain),
        [&](const par::blocked_range<size_t>& br) {
          const size_t b0 = br.begin(), n = br.size();
          auto point = [&](bool back) {
            return [&, back](size_t i) {
              const size_t k = at(b0 + i);
              // face-lit: at the provoking (last) vertex, with the face normal.
              const vec3 p =
                  vertex ? frame.eye_position[k] : frame.eye_position[frame.indices[3 * k + 2]];
              const vec3 nn = vertex ? frame.eye_normal[k] : eye_face_normal(frame, uint32_t(k));
              return std::pair<vec3, vec3>(p, back ? -nn : nn);
            };
          };
          FrameVector<vec3>& front_out = vertex ? state.vertex_front : state.face_front;
          FrameVector<vec3>& back_out = vertex ? state.vertex_back : state.face_back;
          PointScratch sc;
          if (r.colored) {
            // at the vertex; face-lit: the provoking vertex's colour, as GL_FLAT.
            auto color = [&](size_t i) {
              const size_t k = at(b0 + i);
              return frame.vertex_color[vertex ? k : frame.indices[3 * k + 2]];
            };
            shade_colored_points(*s.context, *s.model, s.front, n, sc, point(false), color,
                                 [&](size_t i, vec3 c) { front_out[at(b0 + i)] = c; });
            if (state.two_sided)
              shade_colored_points(*s.context, *s.model, s.back, n, sc, point(true), color,
                                   [&](size_t i, vec3 c) { back_out[at(b0 + i)] = c; });
            return;
          }
          shade_points(*s.context, *s.model, s.front, n, sc, point(false),
                       [&](size_t i, vec3 c) { front_out[at(b0 + i)] = c; });
          if (state.two_sided)
            shade_points(*s.context, *s.model, s.back, n, sc, point(true),
                         [&](size_t i, vec3 c) { back_out[at(b0 + i)] = c; });
        });
  });
}

RegionCounts shade_region(const ShadingState& state, const VisibleFrame& frame, int x0, int y0,
                          int x1, int y1, FloatImage& image, TileScratch& scratch,
                          std::vector<vec3>* keep, const std::vector<vec3>* kept) {
  RegionCounts counts;
  const raster::VisibilityBuffer& vis = frame.visibility;
  const int spp = vis.samples;
  const auto offsets = raster::sample_offsets(spp);
  const int channels = image.channels();
  const int extra = channels - 4;
  const float inv_spp = 1.0f / float(spp);  // exact: spp is a power of two
  const float width = float(vis.width), height = float(vis.height);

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
  if (keep) keep->resize(req.size());
  if (kept && kept->size() != req.size())
    throw Error("the kept interpolation weights do not match the visibility");

  // 2. Colours, in batches of one object and facing (one path for beauty and debug layers):
  //    decode each request into a surface point where the model or the debug layers need
  //    one, fetch face- or vertex-lit colours, run per-sample models over the batch, then
  //    the debug terms over the same points.
  const size_t stride = size_t(channels - 1);  // RGB + debug channels (no alpha) per request
  auto& colour = scratch.colour;
  colour.resize(req.size() * stride);
  PointScratch& pts = scratch.points;
  for (size_t i = 0; i < req.size();) {
    const uint32_t tri = req[i].id & raster::kTriangleIdMask;
    const uint32_t object = frame.triangle_object[tri];
    // Back faces use the back material and the negated normal only in a two-sided model.
    const bool back = state.two_sided && (req[i].id & raster::kBackFacingBit) != 0;
    size_t end = i + 1;
    while (end < req.size() && end - i < kShadeBatch) {
      const uint32_t id = req[end].id;
      if (frame.triangle_object[id & raster::kTriangleIdMask] != object ||
          (state.two_sided && ((id & raster::kBackFacingBit) != 0) != back))
        break;
      ++end;
    }
    const size_t n = end - i;
    const auto& o = state.objects[object];
    const shade::ModelTraits& model = *o.model;
    const Material& material = back ? o.back : o.front;
    const shade::Fetch fetch = model.fetch;
    const bool points = fetch == shade::Fetch::computed || extra > 0;
    const bool footprint = model.needs_footprint && fetch == shade::Fetch::computed;
    // Vertex colours interpolated (perspective-correct) to the points that a per-sample
    // model or the debug layers light.
    const bool colored = points && frame.ranges[object].colored;
    const FrameVector<vec3>& vertex_colours = back ? state.vertex_back : state.vertex_front;
    const FrameVector<vec3>& face_colours = back ? state.face_back : state.face_front;
    for (size_t k = 0; k < n; ++k) {
      const Request& r = req[i + k];
      const uint32_t t = r.id & raster::kTriangleIdMask;
      const uint32_t* idx = &frame.indices[3 * size_t(t)];
      // Every use of b is interpolate()'s float(b.x), ..., so float weights kept from an
      // earlier pass give the same points and colours. They are kept for every model's
      // requests: a later frame may shade the object with a model that interpolates.
      glm::dvec3 b(1.0 / 3.0);
      if (kept) {
        b = glm::dvec3((*kept)[i + k]);
      } else if (keep || needs_barycentrics(fetch)) {
        b = barycentrics(frame, t, r.pos, width, height);
      }
      if (keep) (*keep)[i + k] = vec3(b);
      if (points) {
        const SurfacePoint s = surface_point(frame, fetch, t, idx, b, back);
        pts.px[k] = s.p.x, pts.py[k] = s.p.y, pts.pz[k] = s.p.z;
        pts.nx[k] = s.n.x, pts.ny[k] = s.n.y, pts.nz[k] = s.n.z;
        if (colored) {
          pts.color[k] = fetch == shade::Fetch::computed || fetch == shade::Fetch::interpolated
                             ? interpolate(frame.vertex_color, idx, b)
                             : frame.vertex_color[idx[2]];
        }
      }
      if (footprint) {  // the same triangle's plane one pixel right and one pixel down
        for (auto [d, to] : {std::pair(vec2(1.0f, 0.0f), &scratch.right),
                             std::pair(vec2(0.0f, 1.0f), &scratch.down)}) {
          const glm::dvec3 bd = barycentrics(frame, t, r.pos + d, width, height);
          const SurfacePoint s = surface_point(frame, fetch, t, idx, bd, back);
          to->px[k] = s.p.x, to->py[k] = s.p.y, to->pz[k] = s.p.z;
          to->nx[k] = s.n.x, to->ny[k] = s.n.y, to->nz[k] = s.n.z;
        }
      }
      if (fetch == shade::Fetch::computed) continue;  // the model runs over the batch below
      const vec3 c = fetch == shade::Fetch::face        ? face_colours[t]
                     : fetch == shade::Fetch::provoking ? vertex_colours[idx[2]]
                                                        : interpolate(vertex_colours, idx, b);
      float* out = &colour[(i + k) * stride];
      out[0] = c.r, out[1] = c.g, out[2] = c.b;
    }
    if (fetch == shade::Fetch::computed && colored) {
      PointScratch& one = scratch.colored_point;
      shade_colored_points(
          *o.context, model, material, n, one,
          [&](size_t k) {
            return std::pair<vec3, vec3>(vec3(pts.px[k], pts.py[k], pts.pz[k]),
                                         vec3(pts.nx[k], pts.ny[k], pts.nz[k]));
          },
          [&](size_t k) { return pts.color[k]; },
          [&](size_t k, vec3 c) {
            float* out = &colour[(i + k) * stride];
            out[0] = c.r, out[1] = c.g, out[2] = c.b;
          });
    } else if (fetch == shade::Fetch::computed) {
      auto batch_of = [n](const PointScratch& p) {
        return shade::PointBatch{
            p.px.data(), p.py.data(), p.pz.data(), p.nx.data(), p.ny.data(), p.nz.data(), n};
      };
      const shade::PointBatch right = batch_of(scratch.right), down = batch_of(scratch.down);
      const shade::SurfaceBatch batch{batch_of(pts), &material, footprint ? &right : nullptr,
                                      footprint ? &down : nullptr};
      model.shade(*o.context, batch, {pts.r.data(), pts.g.data(), pts.b.data()});
      for (size_t k = 0; k < n; ++k) {
        float* out = &colour[(i + k) * stride];
        out[0] = pts.r[k], out[1] = pts.g[k], out[2] = pts.b[k];
      }
    }
    // Debug layers: the unclamped terms at each point, with the normal the model lights with.
    std::optional<Material> colored_material;
    if (extra > 0 && colored) colored_material = material;
    for (size_t k = 0; extra > 0 && k < n; ++k) {
      const vec3 p(pts.px[k], pts.py[k], pts.pz[k]), nn(pts.nx[k], pts.ny[k], pts.nz[k]);
      if (colored) colored_material->ambient = colored_material->diffuse = pts.color[k];
      const shade::LightTerms t = shade::light_terms(
          *o.inputs, colored ? *colored_material : material, p, nn, model.specular, o.debug_light);
      const vec3 terms[4] = {t.ambient, t.diffuse, t.specular, t.emission};
      float* d = &colour[(i + k) * stride] + 3;
      for (const vec3& v : terms) {
        *d++ = v.r;
        *d++ = v.g;
        *d++ = v.b;
      }
      if (extra > 12) {
        d[0] = t.focus_n_dot_l;
        d[1] = t.focus_spot;
        d[2] = t.focus_attenuation;
      }
    }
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
      // The background is opaque, as a GL clear colour with alpha 1, unless `background none`:
      // then it adds nothing and alpha is the covered fraction (colour premultiplied).
      out[3] = state.transparent ? float(spp - empty) * inv_spp : 1.0f;
      for (int c = 4; c < channels; ++c) out[c] = acc[size_t(c - 1)] * inv_spp;
    }
  }
  return counts;
}

}  // namespace glint::render
