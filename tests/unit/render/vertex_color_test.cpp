// Vertex colours (geom::Mesh::colors): as GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE, the
// colour replaces the material's ambient and diffuse, at the vertex for Gouraud and
// interpolated perspective-correctly for Phong.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>

#include "glint/render/render.h"
#include "render/interpolation.h"
#include "render/visible_frame.h"

namespace glint::render {
namespace {

const double kCos20 = std::cos(20.0 * 3.14159265358979323846 / 180.0);
const double kLit = 0.25 + 0.5 * kCos20;

// One triangle facing the camera (+z), vertices red, green, blue; one directional light along
// -z with diffuse 0.5 and scene ambient 0.25, no specular; the triangle is turned 20° about y,
// so n.l = cos 20° everywhere and every lit colour is colour × (0.25 + 0.5 cos 20°),
// whatever the material's own ambient and diffuse.
Scene coloured_triangle(ShadingModel shading) {
  Scene s;
  s.image.width = 64;
  s.image.height = 48;
  s.image.background = vec3(0.0f);
  s.camera.position = vec3(0.2f, 0.1f, 3.0f);
  s.camera.look_at = vec3(0.0f);
  s.camera.fov_y_deg = 50;
  s.light_model.ambient = vec3(0.25f);
  Light l;
  l.type = LightType::directional;
  l.direction = vec3(0.0f, 0.0f, -1.0f);
  l.diffuse = vec3(0.5f);
  l.specular = vec3(0.0f);
  s.lights.push_back(l);
  auto mesh = std::make_shared<geom::Mesh>();
  mesh->positions = {vec3(-1, -1, 0), vec3(1, -1, 0), vec3(-0.2f, 1, 0)};
  mesh->normals = {vec3(0, 0, 1), vec3(0, 0, 1), vec3(0, 0, 1)};
  mesh->indices = {0, 1, 2};
  mesh->face_normals = {vec3(0, 0, 1)};
  mesh->colors = {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
  Object o;
  o.name = "tri";
  o.mesh = mesh;
  o.model = glm::rotate(mat4(1.0f), glm::radians(20.0f), vec3(0, 1, 0));  // perspective varies
  o.front.ambient = vec3(0.9f, 0.1f, 0.4f);
  o.front.diffuse = vec3(0.3f, 0.8f, 0.6f);
  o.shading = shading;
  s.objects.push_back(o);
  return s;
}

TEST(VertexColors, ReplaceAmbientAndDiffuseInGouraudAndPhong) {
  for (ShadingModel m : {ShadingModel::gouraud, ShadingModel::phong}) {
    const Scene s = coloured_triangle(m);
    const RenderResult r = render(s, {});
    const VisibleFrame& f = *r.visible;
    const float w = float(s.image.width), h = float(s.image.height);
    int covered = 0;
    for (int y = 0; y < s.image.height; ++y)
      for (int x = 0; x < s.image.width; ++x) {
        if (f.visibility.ids[f.visibility.index(x, y, 0)] == raster::kEmptySample) continue;
        ++covered;
        const glm::dvec3 b = barycentrics(f, 0, vec2(float(x) + 0.5f, float(y) + 0.5f), w, h);
        const float* px = r.image.pixel(x, y);
        // The perspective-correct mix of red, green and blue, times kLit.
        EXPECT_NEAR(px[0], kLit * b.x, 1e-6) << int(m) << " " << x << "," << y;
        EXPECT_NEAR(px[1], kLit * b.y, 1e-6) << int(m) << " " << x << "," << y;
        EXPECT_NEAR(px[2], kLit * b.z, 1e-6) << int(m) << " " << x << "," << y;
      }
    EXPECT_GT(covered, 300);
  }
}

TEST(VertexColors, AtTheVerticesThePixelsAreTheVertexColours) {
  // The pixel nearest each projected vertex is almost that vertex's pure colour.
  const Scene s = coloured_triangle(ShadingModel::gouraud);
  const RenderResult r = render(s, {});
  const VisibleFrame& f = *r.visible;
  for (int v = 0; v < 3; ++v) {
    const vec4 c = f.clip[size_t(v)];
    const vec2 ndc = vec2(c) / c.w;
    // Towards the centroid by 1.5 pixels, so the pixel is inside.
    const vec4 m = (f.clip[0] + f.clip[1] + f.clip[2]) / 3.0f;
    const vec2 mid = vec2(m) / m.w;
    vec2 px((ndc.x + 1) * 0.5f * float(s.image.width), (1 - ndc.y) * 0.5f * float(s.image.height));
    const vec2 pm((mid.x + 1) * 0.5f * float(s.image.width),
                  (1 - mid.y) * 0.5f * float(s.image.height));
    px += glm::normalize(pm - px) * 1.5f;
    const float* p = r.image.pixel(int(px.x), int(px.y));
    EXPECT_GT(p[v], kLit * 0.85) << v;
    EXPECT_NEAR(p[0] + p[1] + p[2], kLit, 1e-6) << v;
  }
}

TEST(VertexColors, ObjectsWithoutColoursKeepTheMaterial) {
  Scene s = coloured_triangle(ShadingModel::gouraud);
  auto plain = std::make_shared<geom::Mesh>(*s.objects[0].mesh);
  plain->colors.clear();
  s.objects[0].mesh = plain;
  const RenderResult r = render(s, {});
  const float* p = r.image.pixel(32, 30);
  // ambient 0.25 × k_a + 0.5 cos 20° × k_d
  EXPECT_NEAR(p[0], 0.25 * 0.9 + 0.5 * kCos20 * 0.3, 1e-6);
  EXPECT_NEAR(p[1], 0.25 * 0.1 + 0.5 * kCos20 * 0.8, 1e-6);
  EXPECT_NEAR(p[2], 0.25 * 0.4 + 0.5 * kCos20 * 0.6, 1e-6);
}

}  // namespace
}  // namespace glint::render
