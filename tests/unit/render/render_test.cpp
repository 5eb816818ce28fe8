// The render driver: determinism across thread counts, re-shading from stored visibility,
// the vertex stage's normal transforms, and perspective-correct barycentrics.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "glint/core/diagnostic.h"
#include "glint/core/error.h"
#include "glint/core/source_manager.h"
#include "glint/geom/primitives.h"
#include "glint/render/camera.h"
#include "glint/render/render.h"
#include "glint/scene/load.h"
#include "render/interpolation.h"
#include "render/vertex_stage.h"

namespace glint::render {
namespace {

Scene scene_from(const std::string& text) {
  SourceManager sources;
  Diagnostics diags;
  auto s = scene::load_scene_text("test.glint", text, {}, sources, diags);
  EXPECT_TRUE(s.has_value()) << format_diagnostics(diags, sources);
  return s ? *s : Scene{};
}

const char* kBusyScene = R"(glint 1
image  { size 203 157  samples SPP  background [0.1 0.2 0.3] }
camera { position [0 1.5 5]  look_at [0 0.3 0]  fov 50deg }
lighting { two_sided on }
light key spot { position [2 4 3]  direction [-0.5 -1 -0.6]  cutoff 35deg  exponent 10  attenuation [1 0.1 0.02] }
light fill directional { direction [1 -0.3 -0.4]  diffuse [0.2 0.2 0.4] }
light bulb point { position [-2 1 2]  diffuse [0.5 0.3 0.2]  attenuation [0.5 0 0.3] }
material a { diffuse [0.8 0.3 0.2]  specular [1 1 1]  shininess 30  back { diffuse [0.2 0.8 0.2] } }
object s1 { icosphere 3  translate [-1.2 0.8 0]  material a  shading phong }
object s2 { icosphere 2  translate [0 0.8 -1]  scale [1 0.6 1]  material a  shading gouraud }
object s3 { icosphere 2  translate [1.3 0.8 0.5]  scale 0.7  material a  shading flat }
object s4 { cube 2  translate [0.3 0.3 1.4]  rotate 30deg [0 1 0]  scale 0.3  material a  shading blinn_phong }
object fl { plane 8  scale 4  rotate 8deg [1 0 0]  material a  shading flat_provoking }
)";

std::string busy(int spp) {
  std::string s = kBusyScene;
  s.replace(s.find("SPP"), 3, std::to_string(spp));
  return s;
}

TEST(Render, IdenticalAtAnyThreadCount) {
  for (int spp : {1, 4, 16}) {
    const Scene s = scene_from(busy(spp));
    RenderOptions one, two, eight;
    one.threads = 1;
    two.threads = 2;
    eight.threads = 8;
    const FloatImage a = render(s, one).image;
    const FloatImage b = render(s, two).image;
    const FloatImage c = render(s, eight).image;
    ASSERT_EQ(a.pixels.size(), size_t(203 * 157 * 4));
    EXPECT_TRUE(a.pixels == b.pixels) << spp << " spp";
    EXPECT_TRUE(a.pixels == c.pixels) << spp << " spp";
  }
}

TEST(Render, RangedLightAnalyticAndIdenticalAtAnyThreadCount) {
  // A wall facing the eye (z = 0), a point light 1 unit in front of it with range 1.5:
  // at d the colour is n.L · clamp(1 - (d/1.5)^4, 0, 1)^2 (diffuse 1, no attenuation), and
  // beyond 1.5 nothing at all. 64 px over 4 units: pixel (i, j) is at x = (i + 0.5)/16 - 2.
  for (const char* shading : {"phong", "blinn_phong"}) {
    std::string text = R"(glint 1
image  { size 64 64  background [0 0 0] }
camera { projection orthographic  height 4  position [0 0 5]  look_at [0 0 0] }
ambient [0 0 0]
light bulb point { position [0 0 1]  specular 0  range 1.5 }
object wall { plane 8  rotate 90deg [1 0 0]  scale 3  shading SHADING
              material { ambient [0 0 0]  diffuse [1 1 1]  specular [0 0 0] } }
)";
    text.replace(text.find("SHADING"), 7, shading);
    const Scene sc = scene_from(text);
    ASSERT_EQ(sc.lights.at(0).range, 1.5f);
    RenderOptions one, two, eight;
    one.threads = 1;
    two.threads = 2;
    eight.threads = 8;
    const FloatImage a = render(sc, one).image;
    EXPECT_TRUE(a.pixels == render(sc, two).image.pixels) << shading;
    EXPECT_TRUE(a.pixels == render(sc, eight).image.pixels) << shading;
    for (auto [i, j] : {std::pair{32, 32}, std::pair{40, 30}, std::pair{50, 20}}) {
      const double x = (i + 0.5) / 16 - 2, y = 2 - (j + 0.5) / 16;
      const double d = std::sqrt(x * x + y * y + 1.0);
      const double q4 = std::pow(d / 1.5, 4.0);
      const double want = (1.0 / d) * std::pow(std::max(1.0 - q4, 0.0), 2.0);
      EXPECT_NEAR(a.pixel(i, j)[0], want, 1e-6) << shading << " " << i << "," << j;
      EXPECT_NEAR(a.pixel(i, j)[2], want, 1e-6) << shading << " " << i << "," << j;
    }
    EXPECT_GT(a.pixel(40, 30)[0], 0.1f);
    // d = sqrt(1 + 1.4^2 + 0) > 1.5 at x = 1.40625: exactly black, as the corners.
    EXPECT_EQ(a.pixel(54, 32)[0], 0.0f);
    EXPECT_EQ(a.pixel(0, 0)[0], 0.0f);
    EXPECT_EQ(a.pixel(63, 63)[1], 0.0f);
  }
}

TEST(Render, SpotExponentAbove128IsCosToTheExponent) {
  // GL stops the spot exponent at 128; glint computes any (pow_poly in the batch kernel).
  // Flat shading lights each triangle at its last vertex V, so the inputs are exact: the
  // spot at eye (0, 0, -4) above the wall at eye z = -5, V = (r, 0) or (0, r) with r a
  // short binary fraction, so d = (-V, 1) and d² = 1 + r² are exact and the float cosine to
  // the axis (0, 0, -1) is c = 1 / sqrt(d²), which is also n.L (face normal +z). Diffuse 1,
  // nothing else: the pixel is c^exponent · c, evaluated here in double from that float c.
  // 64 px over 2 units: pixel (i, j) is centred at x = (i + 0.5)/32 - 1, y = 1 - (j + 0.5)/32.
  for (auto [exponent, r] : {std::pair{200.0, 0.0625f}, std::pair{200.0, 0.125f},
                             std::pair{1000.0, 0.03125f}, std::pair{1000.0, 0.046875f}}) {
    // A wedge to the right of (r, 0) and one above (0, r), each ending at V (provoking).
    const std::string v = std::to_string(r);
    const std::string text =
        "glint 1\n"
        "image  { size 64 64  background [0 0 0] }\n"
        "camera { projection orthographic  height 2  position [0 0 5]  look_at [0 0 0] }\n"
        "ambient [0 0 0]\n"
        "light s spot { position [0 0 1]  direction [0 0 -1]  cutoff 30deg  specular 0  "
        "exponent " +
        std::to_string(int(exponent)) +
        " }\n"
        "object w { shading flat\n"
        "  material { ambient [0 0 0]  diffuse [1 1 1]  specular [0 0 0] }\n"
        "  mesh { positions [[0.75 -0.25 0] [0.75 0.25 0] [" +
        v + " 0 0]  [0.25 0.75 0] [-0.25 0.75 0] [0 " + v + " 0]]  indices [0 1 2  3 4 5] } }\n";
    const Scene sc = scene_from(text);
    ASSERT_EQ(sc.lights.at(0).exponent, float(exponent));
    const FloatImage im = render(sc, {}).image;
    const float dd = 1.0f + r * r;
    const float c = 1.0f / std::sqrt(dd);
    const double want = std::pow(double(c), exponent) * double(c);
    // (0.6875, -0.015625): inside the right wedge; (0.015625, 0.6875): inside the upper one.
    for (auto [i, j] : {std::pair{53, 32}, std::pair{32, 10}}) {
      EXPECT_NEAR(im.pixel(i, j)[0], want, 1e-6) << exponent << " r " << r << " " << i << "," << j;
      EXPECT_NEAR(im.pixel(i, j)[1], want, 1e-6) << exponent << " r " << r;
    }
    EXPECT_GT(want, 0.2);  // a value that the exponent shapes, not an underflow
  }
}

TEST(Render, ReusedBuffersGiveTheSameImage) {
  // Frame after frame into one result: other sizes and sample counts in between, and a
  // result whose visible frame is still held elsewhere (it must not be overwritten).
  const Scene a = scene_from(busy(4));
  const Scene b = scene_from(busy(1));
  const FloatImage fresh_a = render(a, {}).image;
  const FloatImage fresh_b = render(b, {}).image;
  RenderResult r;
  render(a, {}, r);
  EXPECT_TRUE(r.image.pixels == fresh_a.pixels);
  render(b, {}, r);
  EXPECT_TRUE(r.image.pixels == fresh_b.pixels);
  const std::shared_ptr<const VisibleFrame> held = r.visible;
  render(a, {}, r);
  EXPECT_TRUE(r.image.pixels == fresh_a.pixels);
  EXPECT_NE(r.visible, held);
  EXPECT_TRUE(reshade(*held, b, {}).pixels == fresh_b.pixels);
  Scene small = b;
  small.image.width = 17;
  small.image.height = 9;
  render(small, {}, r);
  EXPECT_EQ(r.image.pixels.size(), size_t(17 * 9 * 4));
  EXPECT_TRUE(r.image.pixels == render(small, {}).image.pixels);
}

TEST(Render, BackgroundIsExactAndOpaque) {
  const Scene s = scene_from(busy(4));
  const FloatImage img = render(s, {}).image;
  const float* p = img.pixel(0, 0);  // top-left corner sees only the background
  EXPECT_EQ(p[0], 0.1f);
  EXPECT_EQ(p[1], 0.2f);
  EXPECT_EQ(p[2], 0.3f);
  EXPECT_EQ(p[3], 1.0f);
}

TEST(Render, ReshadeEqualsRenderBitForBit) {
  const Scene s = scene_from(busy(4));
  RenderResult first = render(s, {});
  // Shading-only changes: material, light colour, spot exponent and cutoff, attenuation,
  // shading model, light-model flags.
  Scene changed = scene_from(busy(4));
  changed.objects[0].front.diffuse = vec3(0.1f, 0.9f, 0.4f);
  changed.objects[0].front.shininess = vec3(5.0f);
  changed.objects[1].shading = ShadingModel::phong;
  changed.objects[2].shading = ShadingModel::gouraud;
  changed.lights[0].exponent = 2.0f;
  changed.lights[0].cutoff_deg = 50.0f;
  changed.lights[2].quadratic_attenuation = 1.0f;
  changed.lights[1].diffuse = vec3(1.0f, 0.0f, 0.0f);
  changed.light_model.local_viewer = true;
  ASSERT_TRUE(can_reshade(*first.visible, changed));
  const FloatImage re = reshade(*first.visible, changed, {});
  const FloatImage full = render(changed, {}).image;
  EXPECT_TRUE(re.pixels == full.pixels);
  EXPECT_FALSE(re.pixels == first.image.pixels);
}

TEST(Render, KeptWeightsChangeNeitherTheRenderNorAnyReshade) {
  // keep_weights stores every request's interpolation weights, also of the face- and
  // provoking-lit objects, so that a frame that shades them with an interpolating model reads
  // the right weights: each reshade from a kept frame equals a plain render bit for bit.
  for (int spp : {1, 4}) {
    const Scene s = scene_from(busy(spp));
    RenderOptions keep;
    keep.keep_weights = true;
    const RenderResult kept = render(s, keep);
    EXPECT_TRUE(kept.image.pixels == render(s, {}).image.pixels) << spp << " spp";
    Scene changed = s;
    changed.objects[0].shading = ShadingModel::gouraud;
    changed.objects[1].shading = ShadingModel::blinn_phong;
    changed.objects[2].shading = ShadingModel::phong;    // flat in the kept frame
    changed.objects[4].shading = ShadingModel::gouraud;  // flat_provoking in the kept frame
    changed.objects[0].front.shininess = vec3(3.0f);
    changed.lights[0].exponent = 4.0f;
    const FloatImage full = render(changed, {}).image;
    const FloatImage re = reshade(*kept.visible, changed, {});
    EXPECT_TRUE(re.pixels == full.pixels) << spp << " spp";
    FloatImage into;  // the buffer-reusing overload, twice into the same image
    reshade(*kept.visible, s, {}, into);
    EXPECT_TRUE(into.pixels == kept.image.pixels) << spp << " spp";
    reshade(*kept.visible, changed, {}, into);
    EXPECT_TRUE(into.pixels == full.pixels) << spp << " spp";
    EXPECT_FALSE(full.pixels == kept.image.pixels);
  }
}

TEST(Render, AReshadeFromAKeptFrameLightsOnlyWhatItSeesAndStaysExact) {
  // A kept frame lists the vertices and faces its samples see, and re-shading lights only
  // those. Here one sphere hides behind another (nothing of it seen), one is half off-screen,
  // and the models swap between vertex-lit, face-lit and per-sample, both sides lit.
  const Scene s = scene_from(R"(glint 1
image  { size 96 64 }
camera { position [0 0 6]  look_at [0 0 0]  fov 40deg }
lighting { two_sided on }
light key point { position [2 3 4]  attenuation [1 0.05 0.01] }
light rim spot { position [-3 1 3]  direction [3 -1 -3]  cutoff 30deg  exponent 8 }
material a { diffuse [0.8 0.3 0.2]  specular [1 1 1]  shininess 20  back { diffuse [0.2 0.8 0.2] } }
object front { icosphere 3  scale 1.4  material a  shading gouraud }
object hidden { icosphere 3  translate [0 0 -3]  scale 0.5  material a  shading flat }
object edge { icosphere 3  translate [3.2 0 0]  material a  shading flat_provoking }
object floor { plane 4  translate [0 -1.5 0]  scale 6  material a  shading flat }
)");
  RenderOptions keep;
  keep.keep_weights = true;
  const RenderResult kept = render(s, keep);
  EXPECT_TRUE(kept.image.pixels == render(s, {}).image.pixels);
  FloatImage into;
  std::shared_ptr<ReshadeBuffers> buffers;
  for (float shininess : {1.0f, 7.5f, 128.0f}) {
    Scene changed = s;
    for (Object& o : changed.objects) o.front.shininess = o.back->shininess = vec3(shininess);
    changed.objects[0].shading = shininess < 2.0f ? ShadingModel::flat : ShadingModel::gouraud;
    changed.objects[1].shading = ShadingModel::gouraud;
    changed.objects[2].shading = shininess > 100.0f ? ShadingModel::phong : ShadingModel::gouraud;
    changed.objects[3].shading = ShadingModel::flat_provoking;
    const FloatImage full = render(changed, {}).image;
    reshade(*kept.visible, changed, {}, into, buffers);  // buffers from the frame before
    EXPECT_TRUE(into.pixels == full.pixels) << "shininess " << shininess;
    EXPECT_NE(buffers, nullptr);
    // A reshade from a frame that keeps no lists lights everything: the same image.
    EXPECT_TRUE(reshade(*render(s, {}).visible, changed, {}).pixels == full.pixels);
  }
}

TEST(Render, ReshadeComparesEveryObjectsMeshEvenWhenMeshesAreShared) {
  // Both objects share one icosphere in the kept frame; in the new scene only the second
  // one's mesh differs (same pair of meshes for the first, a new pair for the second).
  const char* text = R"(glint 1
image  { size 32 24 }
camera { position [0 0 5] }
light key point { position [1 2 3] }
object a { icosphere 2  translate [-1 0 0] }
object b { icosphere N  translate [1 0 0] }
)";
  auto with = [&](int n) {
    std::string t = text;
    t.replace(t.find('N'), 1, std::to_string(n));
    return scene_from(t);
  };
  const RenderResult first = render(with(2), {});
  std::string why;
  EXPECT_TRUE(can_reshade(*first.visible, with(2), &why));
  EXPECT_FALSE(can_reshade(*first.visible, with(1), &why));
  EXPECT_EQ(why, "the geometry of object \"b\" changed");
}

TEST(Render, ReshadeRefusesGeometryChanges) {
  const Scene s = scene_from(busy(1));
  RenderResult first = render(s, {});
  Scene moved = s;
  moved.camera.position.x += 0.01f;
  std::string why;
  EXPECT_FALSE(can_reshade(*first.visible, moved, &why));
  EXPECT_EQ(why, "the camera changed");
  EXPECT_THROW(reshade(*first.visible, moved, {}), Error);
  Scene transformed = s;
  transformed.objects[3].model = glm::translate(transformed.objects[3].model, vec3(0, 1, 0));
  EXPECT_FALSE(can_reshade(*first.visible, transformed, &why));
  EXPECT_EQ(why, "the geometry of object \"s4\" changed");
  Scene culled = s;
  culled.objects[0].cull = CullMode::back;
  EXPECT_FALSE(can_reshade(*first.visible, culled, &why));
  // A scene built again from the same text has new mesh objects with the same content.
  EXPECT_TRUE(can_reshade(*first.visible, scene_from(busy(1))));
}

TEST(Render, DebugLayersSplitTheColourIntoItsTerms) {
  // clamp off and per-pixel models: the four term layers add up to the colour, and the focus
  // light's factors are those of the equation (a directional light: attenuation and spot 1).
  const Scene s = scene_from(R"(glint 1
image { size 64 48 }
camera { position [0 0 4] }
lighting { clamp off }
light sun directional { direction [-1 -1 -1]  ambient [0.1 0.1 0.1]  diffuse [0.7 0.7 0.6] }
light bulb point { position [1 1 2]  attenuation [1 0 0.5]  diffuse [0.4 0.2 0.2] }
object a { icosphere 3  material { ambient [0.2 0.1 0.1]  diffuse [0.6 0.3 0.3]  specular [1 1 1]
                                   shininess 20  emission [0.05 0 0] }  shading blinn_phong }
)");
  RenderOptions opt;
  opt.debug_layers = true;
  opt.debug_light = 0;
  const FloatImage img = render(s, opt).image;
  ASSERT_EQ(img.channels(), 19);
  EXPECT_EQ(img.channel_names[4], "ambient.R");
  EXPECT_EQ(img.channel_names[16], "light.n_dot_l");
  int covered = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      if (p[13] != 0.05f) continue;  // emission.R: 0.05 on the sphere, 0 on the background
      ++covered;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(p[c], p[4 + c] + p[7 + c] + p[10 + c] + p[13 + c], 1e-6f) << x << "," << y;
      EXPECT_GE(p[16], -1.0f);
      EXPECT_LE(p[16], 1.0f);
      EXPECT_EQ(p[17], 1.0f);  // spot factor of a light without a cone
      EXPECT_EQ(p[18], 1.0f);  // a directional light is not attenuated
    }
  EXPECT_GT(covered, 600);
}

TEST(VertexStage, NonUniformScaleUsesTheInverseTranspose) {
  // An ellipsoid x²/4 + y² + z² = 1 (sphere scaled [2 1 1]): the normal at the surface point
  // (2cosθ, sinθ, 0) is proportional to (cosθ/2, sinθ, 0).
  Scene s;
  s.camera.position = vec3(0, 0, 10);
  Object o;
  o.mesh = std::make_shared<geom::Mesh>(geom::icosphere(2, geom::SphereNormals::exact));
  o.model = glm::scale(mat4(1.0f), vec3(2, 1, 1));
  s.objects.push_back(o);
  VisibleFrame f;
  run_vertex_stage(s, f);
  const mat3 view_rot(f.view);  // camera looks down -z from +z: a translation only
  for (size_t v = 0; v < o.mesh->vertex_count(); ++v) {
    const vec3 p = o.mesh->positions[v];
    const vec3 expected = glm::normalize(view_rot * vec3(p.x / 2.0f, p.y, p.z));
    EXPECT_NEAR(glm::length(f.eye_normal[v]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(f.eye_normal[v], expected), 1.0f, 1e-6f) << v;
  }
}

TEST(VertexStage, NormalsPolicies) {
  // Uniform scale 2: the inverse transpose shrinks normals to length 1/2. `rescale` restores
  // unit length with one factor (GL_RESCALE_NORMAL), `none` leaves them as GL would.
  EXPECT_FLOAT_EQ(rescale_normal_factor(glm::scale(mat4(1.0f), vec3(2.0f))), 2.0f);
  for (NormalsPolicy policy :
       {NormalsPolicy::normalize, NormalsPolicy::rescale, NormalsPolicy::none}) {
    Scene s;
    Object o;
    o.mesh = std::make_shared<geom::Mesh>(geom::plane(1));
    o.model = glm::scale(mat4(1.0f), vec3(2.0f));
    o.normals = policy;
    s.objects.push_back(o);
    VisibleFrame f;
    run_vertex_stage(s, f);
    const float expected = policy == NormalsPolicy::none ? 0.5f : 1.0f;
    for (const vec3& n : f.eye_normal) EXPECT_NEAR(glm::length(n), expected, 1e-6f);
  }
}

TEST(Barycentrics, PerspectiveCorrectCheckerboardOnATiltedPlane) {
  // A plane tilted away from the camera, checkered in object space (8×8 squares over
  // [-1,1]²). For every pixel centre, the checker square found through glint's barycentrics
  // must equal the square hit by the exact view ray (ray-plane intersection in double),
  // except where the exact hit lies within 1e-4 of a square border.
  Scene s;
  s.image.width = 160;
  s.image.height = 120;
  s.camera.position = vec3(0, 0.6f, 2.2f);
  s.camera.look_at = vec3(0, 0, 0);
  s.camera.fov_y_deg = 60;
  Object o;
  o.mesh = std::make_shared<geom::Mesh>(geom::plane(1));
  o.model = glm::rotate(mat4(1.0f), glm::radians(35.0f), vec3(1, 0, 0));
  s.objects.push_back(o);
  VisibleFrame f;
  run_vertex_stage(s, f);
  const glm::dmat4 inv_vp = glm::inverse(glm::dmat4(f.projection) * glm::dmat4(f.view));
  const glm::dmat4 inv_model = glm::inverse(glm::dmat4(o.model));
  auto square = [](double u, double v) {
    return (int(std::floor((u + 1) * 4)) + int(std::floor((v + 1) * 4))) & 1;
  };
  int compared = 0, mismatches = 0;
  for (int y = 0; y < s.image.height; ++y)
    for (int x = 0; x < s.image.width; ++x) {
      const vec2 pos(float(x) + 0.5f, float(y) + 0.5f);
      const double xn = 2.0 * pos.x / s.image.width - 1, yn = 1 - 2.0 * pos.y / s.image.height;
      // Exact: the ray through the pixel centre, in object space, hits y = 0 at t.
      glm::dvec4 a = inv_model * inv_vp * glm::dvec4(xn, yn, -1, 1);
      glm::dvec4 b = inv_model * inv_vp * glm::dvec4(xn, yn, 1, 1);
      const glm::dvec3 p0 = glm::dvec3(a) / a.w, p1 = glm::dvec3(b) / b.w;
      const double t = -p0.y / (p1.y - p0.y);
      const glm::dvec3 hit = p0 + t * (p1 - p0);
      if (std::abs(hit.x) >= 1 || std::abs(hit.z) >= 1) continue;
      const double bu = (hit.x + 1) * 4, bv = (hit.z + 1) * 4;
      if (std::abs(bu - std::round(bu)) < 1e-4 || std::abs(bv - std::round(bv)) < 1e-4) continue;
      // glint: which of the plane's two triangles contains the point, then interpolate.
      for (uint32_t tri = 0; tri < 2; ++tri) {
        const glm::dvec3 w = barycentrics(f, tri, pos, float(s.image.width), float(s.image.height));
        if (w.x < -1e-9 || w.y < -1e-9 || w.z < -1e-9) continue;
        const uint32_t* idx = &f.indices[3 * tri];
        glm::dvec3 q(0.0);
        for (int k = 0; k < 3; ++k) q += w[k] * glm::dvec3(o.mesh->positions[idx[k]]);
        EXPECT_NEAR(q.x, hit.x, 1e-5);
        EXPECT_NEAR(q.z, hit.z, 1e-5);
        mismatches += square(q.x, q.z) != square(hit.x, hit.z);
        ++compared;
        break;
      }
    }
  EXPECT_GT(compared, 5000);
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace glint::render
