// The scene words of NPR (issue 8): shading gooch and cel, the Gooch and cel material keys and
// the lines block, with their values, defaults, errors and no-effect warnings.
#include <gtest/gtest.h>

#include "glint/scene/load.h"

namespace glint::scene {
namespace {

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  std::string text() const { return format_diagnostics(diags, sm); }
  std::vector<std::string> messages(Severity sev) const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.items())
      if (d.severity == sev) out.push_back(d.message);
    return out;
  }
};

std::unique_ptr<Loaded> load(const std::string& text) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text("t.glint", text, {}, l->sm, l->diags);
  return l;
}

std::string object(const std::string& body) {
  return "glint 1\nobject o { icosphere 1 " + body + " }\n";
}

void expect_vec(vec3 a, vec3 b) {
  EXPECT_FLOAT_EQ(a.x, b.x);
  EXPECT_FLOAT_EQ(a.y, b.y);
  EXPECT_FLOAT_EQ(a.z, b.z);
}

TEST(NprWords, ShadingModels) {
  auto g = load(object("shading gooch"));
  ASSERT_TRUE(g->scene) << g->text();
  EXPECT_EQ(g->scene->objects[0].shading, ShadingModel::gooch);
  auto c = load(object("shading cel"));
  ASSERT_TRUE(c->scene) << c->text();
  EXPECT_EQ(c->scene->objects[0].shading, ShadingModel::cel);
}

TEST(NprWords, GoochLectureForm) {
  auto l = load(object("shading gooch material { warm [0.9 0.6 0.2] cool [0.1 0.2 0.6] }"));
  ASSERT_TRUE(l->scene) << l->text();
  EXPECT_TRUE(l->diags.items().empty()) << l->text();
  const Material& m = l->scene->objects[0].front;
  ASSERT_TRUE(m.gooch);
  expect_vec(m.gooch->warm, vec3(0.9f, 0.6f, 0.2f));
  expect_vec(m.gooch->cool, vec3(0.1f, 0.2f, 0.6f));
}

TEST(NprWords, GoochPaperFormDefaultsAndKeys) {
  auto d = load(object("shading gooch"));
  ASSERT_TRUE(d->scene);
  const GoochPaper& p0 = d->scene->objects[0].front.gooch_paper;
  EXPECT_FLOAT_EQ(p0.blue, 0.4f);
  EXPECT_FLOAT_EQ(p0.yellow, 0.4f);
  EXPECT_FLOAT_EQ(p0.alpha, 0.2f);
  EXPECT_FLOAT_EQ(p0.beta, 0.6f);
  EXPECT_FALSE(d->scene->objects[0].front.gooch);
  auto l = load(object("shading gooch material { k_blue 0.5 k_yellow 0.3 alpha 0.1 beta 0.7 }"));
  ASSERT_TRUE(l->scene) << l->text();
  const GoochPaper& p = l->scene->objects[0].front.gooch_paper;
  EXPECT_FLOAT_EQ(p.blue, 0.5f);
  EXPECT_FLOAT_EQ(p.yellow, 0.3f);
  EXPECT_FLOAT_EQ(p.alpha, 0.1f);
  EXPECT_FLOAT_EQ(p.beta, 0.7f);
}

TEST(NprWords, GoochErrors) {
  auto both = load(object("shading gooch material { warm [1 1 0] cool [0 0 1] alpha 0.3 }"));
  EXPECT_FALSE(both->scene);
  EXPECT_EQ(both->text(),
            "t.glint:2:75: error: \"alpha\" and \"warm\" are two forms of the Gooch tones\n"
            "    2 | object o { icosphere 1 shading gooch material { warm [1 1 0] cool [0 0 1] "
            "alpha 0.3 } }\n"
            "      |                                                                           "
            "^~~~~\n"
            "hint: give warm and cool (the lecture's form), or k_blue, k_yellow, alpha and "
            "beta (the paper's form)\n");
  auto half = load(object("shading gooch material { warm [1 1 0] }"));
  EXPECT_FALSE(half->scene);
  EXPECT_EQ(
      half->messages(Severity::error),
      std::vector<std::string>{"\"warm\" needs \"cool\": the lecture's form gives both tones"});
  auto range = load(object("shading gooch material { k_blue 1.5 }"));
  EXPECT_FALSE(range->scene);
  EXPECT_EQ(range->messages(Severity::error).size(), 1u);
}

TEST(NprWords, CelBandsAndPalette) {
  auto b = load(object("shading cel material { bands 4 }"));
  ASSERT_TRUE(b->scene) << b->text();
  EXPECT_EQ(b->scene->objects[0].front.cel.bands, 4);
  EXPECT_TRUE(b->scene->objects[0].front.cel.thresholds.empty());
  auto p = load(
      object("shading cel material { thresholds [0.2 0.6] palette [[0 0 1] [0 1 0] [1 0 0]] }"));
  ASSERT_TRUE(p->scene) << p->text();
  const CelRamp& r = p->scene->objects[0].front.cel;
  ASSERT_EQ(r.thresholds.size(), 2u);
  EXPECT_FLOAT_EQ(r.thresholds[0], 0.2f);
  EXPECT_FLOAT_EQ(r.thresholds[1], 0.6f);
  ASSERT_EQ(r.palette.size(), 3u);
  expect_vec(r.palette[2], vec3(1, 0, 0));
}

TEST(NprWords, CelErrors) {
  auto order = load(object("shading cel material { thresholds [0.6 0.2] palette [1 2 3] }"));
  EXPECT_FALSE(order->scene);
  EXPECT_EQ(order->messages(Severity::error),
            std::vector<std::string>{"\"thresholds\" must ascend: 0.2 follows 0.6"});
  auto count = load(object("shading cel material { thresholds [0.5] palette [[0 0 0]] }"));
  EXPECT_FALSE(count->scene);
  EXPECT_EQ(count->text(),
            "t.glint:2:64: error: \"palette\" has 1 colours; 1 thresholds make 2 bands\n"
            "    2 | object o { icosphere 1 shading cel material { thresholds [0.5] palette "
            "[[0 0 0]] } }\n"
            "      |                                                                ^~~~~~~\n"
            "hint: give one more colour than thresholds\n");
  auto alone = load(object("shading cel material { thresholds [0.5] }"));
  EXPECT_EQ(alone->messages(Severity::error),
            std::vector<std::string>{"\"thresholds\" needs a \"palette\": one colour per band"});
  auto two =
      load(object("shading cel material { bands 3 thresholds [0.5] palette [[0 0 0] [1 1 1]] }"));
  EXPECT_EQ(two->messages(Severity::error),
            std::vector<std::string>{"\"thresholds\" and \"bands\" are two forms of the cel ramp"});
  auto zero = load(object("shading cel material { bands 0 }"));
  EXPECT_FALSE(zero->scene);
  auto range = load(object("shading cel material { thresholds [1.5] palette [[0 0 0] [1 1 1]] }"));
  EXPECT_FALSE(range->scene);
}

TEST(NprWords, ModelKeysWithoutTheModelWarn) {
  auto l = load(object("shading phong material { warm [1 1 0] cool [0 0 1] }"));
  ASSERT_TRUE(l->scene) << l->text();
  EXPECT_EQ(l->text(),
            "t.glint:2:49: warning: \"warm\" has no effect: only shading gooch reads it, and the "
            "object is shaded phong\n"
            "    2 | object o { icosphere 1 shading phong material { warm [1 1 0] cool [0 0 1] } "
            "}\n"
            "      |                                                 ^~~~\n"
            "hint: shade the object with `shading gooch`, or remove the key\n"
            "t.glint:2:62: warning: \"cool\" has no effect: only shading gooch reads it, and the "
            "object is shaded phong\n"
            "    2 | object o { icosphere 1 shading phong material { warm [1 1 0] cool [0 0 1] } "
            "}\n"
            "      |                                                              ^~~~\n"
            "hint: shade the object with `shading gooch`, or remove the key\n");
  // A named material warns only when no object using it has the model.
  auto named = load(
      "glint 1\nmaterial toon { bands 2 }\n"
      "object a { icosphere 1 material toon shading phong }\n"
      "object b { icosphere 1 material toon shading cel }\n");
  ASSERT_TRUE(named->scene) << named->text();
  EXPECT_TRUE(named->diags.items().empty()) << named->text();
  auto unused = load(
      "glint 1\nmaterial toon { bands 2 }\n"
      "object a { icosphere 1 material toon }\n");
  EXPECT_EQ(unused->messages(Severity::warning),
            std::vector<std::string>{"\"bands\" has no effect: only shading cel reads it, and no "
                                     "object with material \"toon\" is shaded so"});
}

TEST(NprWords, LinesDefaultsAndOverrides) {
  auto none = load(object(""));
  ASSERT_TRUE(none->scene);
  EXPECT_FALSE(none->scene->objects[0].lines);
  EXPECT_FALSE(none->scene->objects[0].adjacency);
  auto l = load(
      "glint 1\n"
      "object a { icosphere 1 lines { width 3 crease 30deg } }\n"
      "lines { silhouette on crease off boundary off width 2 color [1 0 0] }\n"
      "object b { icosphere 1 }\n"
      "object c { cube 1 lines { outline on silhouette off crease off } }\n");
  ASSERT_TRUE(l->scene) << l->text();
  const auto& o = l->scene->objects;
  ASSERT_TRUE(o[0].lines && o[1].lines && o[2].lines);
  // The default applies to objects before and after it; object keys override it per key.
  EXPECT_TRUE(o[0].lines->silhouette);
  EXPECT_FALSE(o[0].lines->boundary);
  EXPECT_FLOAT_EQ(o[0].lines->width, 3.0f);
  ASSERT_TRUE(o[0].lines->crease_deg);
  EXPECT_FLOAT_EQ(*o[0].lines->crease_deg, 30.0f);
  expect_vec(o[0].lines->color, vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(o[1].lines->width, 2.0f);
  EXPECT_FALSE(o[1].lines->crease_deg);
  EXPECT_FALSE(o[1].lines->outline);
  EXPECT_TRUE(o[2].lines->outline);
  EXPECT_FALSE(o[2].lines->any_edges());
  // Adjacency only where mesh edges are drawn, once per mesh (a and b share the icosphere).
  ASSERT_TRUE(o[0].adjacency);
  EXPECT_EQ(o[0].adjacency, o[1].adjacency);
  EXPECT_EQ(o[0].mesh, o[1].mesh);
  EXPECT_FALSE(o[2].adjacency);
  // Welded: the icosphere 1 (80 faces) is closed, 120 edges with two faces each.
  EXPECT_EQ(o[0].adjacency->edges.size(), 120u);
  for (const geom::Edge& e : o[0].adjacency->edges) EXPECT_FALSE(e.boundary());
}

TEST(NprWords, LinesBuiltInDefaults) {
  auto l = load(object("lines { }"));
  ASSERT_TRUE(l->scene) << l->text();
  const LineSettings& s = *l->scene->objects[0].lines;
  EXPECT_TRUE(s.silhouette);
  EXPECT_TRUE(s.boundary);
  EXPECT_FALSE(s.crease_deg);
  EXPECT_FALSE(s.outline);
  EXPECT_FLOAT_EQ(s.width, 1.0f);
  expect_vec(s.color, vec3(0.0f));
}

TEST(NprWords, LinesErrors) {
  auto w = load(object("lines { width 0 }"));
  EXPECT_FALSE(w->scene);
  EXPECT_EQ(w->text(),
            "t.glint:2:38: error: \"width\" must be above 0\n"
            "    2 | object o { icosphere 1 lines { width 0 } }\n"
            "      |                                      ^\n"
            "hint: turn the lines off with silhouette off, crease off, boundary off\n");
  auto c = load(object("lines { crease 200deg }"));
  EXPECT_EQ(c->messages(Severity::error),
            std::vector<std::string>{"\"crease\" must be in [0deg, 180deg], not 200deg"});
  auto word = load(object("lines { crease on }"));
  EXPECT_FALSE(word->scene);
  auto wide = load(object("lines { width 65 }"));
  EXPECT_FALSE(wide->scene);
  auto key = load(object("lines { colour [1 0 0] }"));
  EXPECT_FALSE(key->scene);
}

}  // namespace
}  // namespace glint::scene
