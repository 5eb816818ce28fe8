#include "glint/serve/pixel_objects.h"

#include "glint/core/parallel.h"
#include "glint/raster/visibility.h"

namespace glint::serve {

void PixelObjectsPass::run(const Scene&, const render::VisibleView& frame, FloatImage&) const {
  PixelObjects& out = *m_out;
  out.width = frame.width;
  out.height = frame.height;
  const size_t pixels = size_t(frame.width) * size_t(frame.height);
  out.object.assign(pixels, -1);
  out.back_facing.assign(pixels, 0);
  const size_t samples = size_t(frame.samples);
  // Rows are independent and each writes only its own pixels: any thread count gives the same.
  par::parallel_for(
      par::blocked_range<int>(0, frame.height), [&](const par::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y) {
          for (int x = 0; x < frame.width; ++x) {
            const size_t p = size_t(y) * size_t(frame.width) + size_t(x);
            const uint32_t* ids = frame.ids.data() + p * samples;
            size_t best_count = 0;
            for (size_t s = 0; s < samples; ++s) {
              if (ids[s] == raster::kEmptySample) continue;
              const uint32_t object = frame.triangle_object[ids[s] & raster::kTriangleIdMask];
              size_t count = 0;
              for (size_t t = 0; t < samples; ++t) {
                count += ids[t] != raster::kEmptySample &&
                         frame.triangle_object[ids[t] & raster::kTriangleIdMask] == object;
              }
              if (count > best_count) {
                best_count = count;
                out.object[p] = int32_t(object);
                out.back_facing[p] = (ids[s] & raster::kBackFacingBit) != 0;
              }
            }
          }
        }
      });
}

std::optional<PixelSurface> surface_at(const PixelObjects& pixels, const Scene& scene, int x,
                                       int y) {
  if (x < 0 || y < 0 || x >= pixels.width || y >= pixels.height) return std::nullopt;
  const size_t p = size_t(y) * size_t(pixels.width) + size_t(x);
  const int32_t index = pixels.object[p];
  if (index < 0 || size_t(index) >= scene.objects.size()) return std::nullopt;
  const Object& o = scene.objects[size_t(index)];
  PixelSurface s;
  s.object = o.name;
  s.back_facing = pixels.back_facing[p] != 0;
  const bool back = s.back_facing && scene.light_model.two_sided && o.back;
  s.material = back ? o.back->name : o.front.name;
  return s;
}

}  // namespace glint::serve
