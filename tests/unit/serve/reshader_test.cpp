// The preview's choice per frame: re-shade from the kept visibility when only shading changed,
// render fully otherwise; the image equals render::render of the same scene either way.
#include "glint/serve/reshader.h"

#include <gtest/gtest.h>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/scene/load.h"

namespace glint::serve {
namespace {

constexpr const char* kScene =
    "glint 1\n"
    "image { size 48 32  samples 4 }\n"
    "param z = 4\n"
    "param y = 0\n"
    "param shininess = 32\n"
    "param model = phong\n"
    "camera { position [0 0 $z]  look_at [0 0 0]  fov 40deg }\n"
    "material red { diffuse [0.8 0.1 0.1]  specular [1 1 1]  shininess $shininess }\n"
    "light key point { position [2 2 3] }\n"
    "object ball { icosphere 2  material red  shading $model  translate [0 $y 0] }\n"
    "object floor { plane 4  scale 3  translate [0 -1 0]  material red  shading gouraud }\n";

Scene scene_with(std::vector<scene::ParamOverride> sets) {
  SourceManager sources;
  Diagnostics diags;
  scene::LoadOptions options;
  options.overrides = std::move(sets);
  std::optional<Scene> s = scene::load_scene_text("test.glint", kScene, options, sources, diags);
  EXPECT_TRUE(s.has_value()) << format_diagnostics(diags, sources);
  return std::move(*s);
}

render::RenderOptions options() {
  render::RenderOptions o;
  o.threads = 2;
  return o;
}

void expect_as_rendered(const Shot& shot, const Scene& scene) {
  const FloatImage want = render::render(scene, options()).image;
  ASSERT_EQ(shot.image.width, want.width);
  ASSERT_EQ(shot.image.height, want.height);
  ASSERT_EQ(shot.image.channel_names, want.channel_names);
  EXPECT_EQ(shot.image.pixels, want.pixels);  // bit for bit
}

TEST(Reshader, TheFirstFrameRendersThenShadingChangesReshade) {
  Reshader r;
  EXPECT_EQ(r.visible(), nullptr);
  const Scene first = scene_with({});
  const Shot a = r.shade(first, options());
  EXPECT_EQ(a.path, ShadePath::rendered);
  EXPECT_EQ(a.why, "the first frame");
  expect_as_rendered(a, first);
  ASSERT_NE(r.visible(), nullptr);

  const Scene shinier = scene_with({{"shininess", "64"}});
  const Shot b = r.shade(shinier, options());
  EXPECT_EQ(b.path, ShadePath::reshaded);
  EXPECT_EQ(b.why, "only shading changed");
  expect_as_rendered(b, shinier);
  EXPECT_NE(b.image.pixels, a.image.pixels);  // the highlight did change

  // Another shading model is shading too (Gouraud lights the kept vertices).
  const Scene gouraud = scene_with({{"shininess", "64"}, {"model", "gouraud"}});
  const Shot c = r.shade(gouraud, options());
  EXPECT_EQ(c.path, ShadePath::reshaded);
  expect_as_rendered(c, gouraud);
}

TEST(Reshader, GeometryChangesRenderAndTheNewVisibilityIsKept) {
  Reshader r;
  r.shade(scene_with({}), options());

  const Scene closer = scene_with({{"z", "3"}});
  const Shot a = r.shade(closer, options());
  EXPECT_EQ(a.path, ShadePath::rendered);
  EXPECT_EQ(a.why, "the camera changed");
  expect_as_rendered(a, closer);

  // Re-shaded from the closer camera's visibility, not the first frame's.
  const Scene closer_shinier = scene_with({{"z", "3"}, {"shininess", "8"}});
  const Shot b = r.shade(closer_shinier, options());
  EXPECT_EQ(b.path, ShadePath::reshaded);
  expect_as_rendered(b, closer_shinier);

  const Scene raised = scene_with({{"z", "3"}, {"shininess", "8"}, {"y", "0.25"}});
  const Shot c = r.shade(raised, options());
  EXPECT_EQ(c.path, ShadePath::rendered);
  EXPECT_EQ(c.why, "the geometry of object \"ball\" changed");
  expect_as_rendered(c, raised);

  // Back to a scene of the first frame's geometry: a new full render, its geometry differs
  // from the one kept now.
  const Scene back = scene_with({{"shininess", "8"}});
  const Shot d = r.shade(back, options());
  EXPECT_EQ(d.path, ShadePath::rendered);
  EXPECT_EQ(d.why, "the camera changed");
  expect_as_rendered(d, back);
}

}  // namespace
}  // namespace glint::serve
