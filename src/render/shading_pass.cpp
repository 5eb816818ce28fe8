#include "render/shading_pass.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>

#include "glint/raster/sample_pattern.h"
#include "glint/raster/visibility.h"
#include "render/shading_models.h"

namespace glint::render {
namespace {

constexpr size_t kLightingGrain = 2048;
constexpr int kTermChannels = 12;   // ambient, diffuse, specular, emission × RGB
constexpr int kFocusChannels = 3;   // n.l, spot factor, attenuation of the debug light

bool uses_vertex_colours(ShadingModel m) {
  return m == ShadingModel::gouraud || m == ShadingModel::flat_provoking;
}

vec3 clamp_if(vec3 c, bool clamp) { return clamp ? glm::clamp(c, vec3(0.0f), vec3(1.0f)) : c; }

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
  state.vertex_front.assign(any_vertex ? nv : 0, vec3(0.0f));
  state.vertex_back.assign(any_vertex && state.two_sided ? nv : 0, vec3(0.0f));
  state.face_front.assign(any_face ? nt : 0, vec3(0.0f));
  state.face_back.assign(any_face && state.two_sided ? nt : 0, vec3(0.0f));

  tbb::parallel_for(size_t(0), scene.objects.size(), [&](size_t oi) {
    const auto& s = state.objects[oi];
    const ObjectRange& r = frame.ranges[oi];
    if (uses_vertex_colours(s.model)) {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(r.first_vertex, r.first_vertex + r.vertex_count,
                                     kLightingGrain),
          [&](const tbb::blocked_range<size_t>& br) {
            for (size_t v = br.begin(); v < br.end(); ++v) {
              const vec3 p = frame.eye_position[v], n = frame.eye_normal[v];
              state.vertex_front[v] = clamp_if(
                  shade::light_point(state.inputs, s.front, p, n, shade::SpecularModel::blinn),
                  state.clamp);
              if (state.two_sided)
                state.vertex_back[v] = clamp_if(
                    shade::light_point(state.inputs, s.back, p, -n, shade::SpecularModel::blinn),
                    state.clamp);
            }
          });
    } else if (s.model == ShadingModel::flat) {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(r.first_triangle, r.first_triangle + r.triangle_count,
                                     kLightingGrain),
          [&](const tbb::blocked_range<size_t>& br) {
            for (size_t t = br.begin(); t < br.end(); ++t) {
              // GL_FLAT: lit once at the provoking (last) vertex, with the face normal.
              const vec3 p = frame.eye_position[frame.indices[3 * t + 2]];
              const vec3 n = frame.eye_face_normal[t];
              state.face_front[t] = clamp_if(
                  shade::light_point(state.inputs, s.front, p, n, shade::SpecularModel::blinn),
                  state.clamp);
              if (state.two_sided)
                state.face_back[t] = clamp_if(
                    shade::light_point(state.inputs, s.back, p, -n, shade::SpecularModel::blinn),
                    state.clamp);
            }
          });
    }
  });
}

RegionCounts shade_region(const ShadingState& state, const VisibleFrame& frame, int x0, int y0,
                          int x1, int y1, FloatImage& image) {
  RegionCounts counts;
  const raster::VisibilityBuffer& vis = frame.visibility;
  const int spp = vis.samples;
  const auto offsets = raster::sample_offsets(spp);
  const int channels = image.channels();
  const float inv_spp = 1.0f / float(spp);  // exact: spp is a power of two
  SampleContext ctx{state, frame, float(vis.width), float(vis.height)};

  // Accumulators for one pixel: colour + debug channels.
  std::array<float, 4 + kTermChannels + kFocusChannels> acc{};
  std::array<float, 4 + kTermChannels + kFocusChannels> one{};
  const int extra = channels - 4;

  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const uint32_t* ids = &vis.ids[vis.index(x, y, 0)];
      acc.fill(0.0f);
      // Unique triangles of this pixel in order of first appearance (deterministic), each
      // shaded once at the centroid of the samples it covers (MSAA-style).
      std::array<uint32_t, 16> uid;
      std::array<int, 16> count;
      std::array<vec2, 16> centroid;
      int unique = 0, empty = 0;
      for (int s = 0; s < spp; ++s) {
        const uint32_t id = ids[s];
        if (id == raster::kEmptySample) {
          ++empty;
          continue;
        }
        int k = 0;
        while (k < unique && uid[k] != id) ++k;
        if (k == unique) {
          uid[k] = id;
          count[k] = 0;
          centroid[k] = vec2(0.0f);
          ++unique;
        }
        ++count[k];
        centroid[k] += offsets[size_t(s)];
      }
      counts.shaded += size_t(unique);
      counts.covered += size_t(spp - empty);
      for (int k = 0; k < unique; ++k) {
        const vec2 pos = vec2(float(x), float(y)) + centroid[k] / float(count[k]);
        one.fill(0.0f);
        shade_sample(ctx, uid[k], pos, one.data(), extra);
        const float w = float(count[k]);
        for (int c = 0; c < channels; ++c) acc[size_t(c)] += w * one[size_t(c)];
      }
      if (empty > 0) {
        const float w = float(empty);
        acc[0] += w * state.background.r;
        acc[1] += w * state.background.g;
        acc[2] += w * state.background.b;
      }
      float* out = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) out[c] = acc[size_t(c)] * inv_spp;
      out[3] = 1.0f;  // the background is opaque, as a GL clear colour with alpha 1
      for (int c = 4; c < channels; ++c) out[c] = acc[size_t(c)] * inv_spp;
    }
  }
  return counts;
}

}  // namespace glint::render
