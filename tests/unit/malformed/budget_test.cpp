// Work budgets checked before the work, files that are what they claim, and output
// confinement: the hostile inputs of issue 11, each asserting its exact first diagnostic.
// None of these may be slow: every budget stops its input before the expensive part.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "glint/geom/primitives.h"
#include "glint/scene/load.h"

namespace fs = std::filesystem;

namespace glint::scene {
namespace {

struct Loaded {
  SourceManager sm;
  Diagnostics diags;
  std::optional<Scene> scene;
  std::string first_error() const {
    for (const Diagnostic& d : diags.items()) {
      if (d.severity == Severity::error) return format_diagnostic(d, sm);
    }
    return {};
  }
};

std::unique_ptr<Loaded> load_file(const fs::path& path, LoadOptions options = {}) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene(path.string(), options, l->sm, l->diags);
  return l;
}

std::unique_ptr<Loaded> load_text(const std::string& name, const std::string& text,
                                  LoadOptions options = {}) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene_text(name, text, options, l->sm, l->diags);
  return l;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "budget_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string fmt_include(int depth) {
  return "include \"d" + std::to_string(depth) + ".glint\"\n";
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(Budget, IncludeFanOutStopsAtTheFileLimit) {
  // Two includes per file, 16 deep: 65535 files without a budget.
  const fs::path dir = scratch("fanout");
  for (int depth = 0; depth < 16; ++depth) {
    const std::string next = depth + 1 < 16 ? fmt_include(depth + 1) : "";
    write(dir / ("d" + std::to_string(depth) + ".glint"), "glint 1\n" + next + next);
  }
  write(dir / "main.glint", "glint 1\ninclude \"d0.glint\"\n");
  auto l = load_file(dir / "main.glint");
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->sm.file_count(), kMaxIncludeFiles);
  const std::string first = l->first_error();
  EXPECT_NE(first.find("\": the scene would read more than 1024 files, the limit (--max-includes "
                       "N raises it)\n"),
            std::string::npos)
      << first;
  EXPECT_EQ(first.find("hint:"), std::string::npos) << first;
}

TEST(Budget, IncludedBytesAddUp) {
  const fs::path dir = scratch("bytes");
  write(dir / "big.glint", "glint 1\n" + std::string(600, ' ') + "\n");
  write(dir / "main.glint", "glint 1\ninclude \"big.glint\"\ninclude \"big.glint\"\n");
  LoadOptions o;
  o.max_source_bytes = 1000;
  // The cycle check does not stop a file included twice side by side; the byte budget does.
  auto l = load_file(dir / "main.glint", o);
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->first_error(),
            (dir / "main.glint").string() + ":3:9: error: cannot read included file \"" +
                (dir / "big.glint").string() +
                "\": with this file the scene's sources would total 1266 bytes, over the limit "
                "of 1000 (--max-source-bytes N raises it)\n"
                "    3 | include \"big.glint\"\n"
                "      |         ^~~~~~~~~~~\n");
}

TEST(Budget, ExpressionCostIsCheckedBeforeEvaluation) {
  // ~40 KB of expression at subdiv 4096: about 40 minutes of evaluation without a budget.
  std::string expr;
  for (int i = 0; expr.size() < 40000; ++i) expr += (i ? "+" : "") + std::string("sin(x*3)");
  auto l = load_text("t.glint",
                     "glint 1\nobject h { heightfield { height \"" + expr + "\" subdiv 4096 } }\n");
  EXPECT_FALSE(l->scene);
  const uint64_t nodes = 4 * 4445 + 4444;  // x 3 * sin per term, + between terms
  const uint64_t vertices = 4097ull * 4097ull;
  EXPECT_EQ(l->diags.items().at(0).message, "height expression of " + std::to_string(nodes) +
                                                " nodes at " + std::to_string(vertices) +
                                                " vertices is " + std::to_string(nodes * vertices) +
                                                " evaluations; the limit is 536870912");
  EXPECT_EQ(l->diags.items().at(0).hint,
            "use a smaller subdiv or a shorter expression, or raise the limit with "
            "--max-expression-work N");
}

TEST(Budget, ExpressionCostAddsUpOverHeightfields) {
  LoadOptions o;
  o.max_expression_work = 3 * 5 * 5 + 10;  // "x*z" is 3 nodes; subdiv 4 is 25 vertices
  auto l = load_text("t.glint",
                     "glint 1\nobject a { heightfield { height \"x*z\" subdiv 4 } }\n"
                     "object b { heightfield { height \"x*x\" subdiv 4 } }\n",
                     o);
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->diags.items().at(0).message,
            "height expression of 3 nodes at 25 vertices is 75 evaluations (150 with the "
            "heightfields before it); the limit is 85");
}

TEST(Budget, FrameTrianglesAreCountedBeforeTessellation) {
  // 1700 icospheres of subdiv 6 (81920 triangles each): the 1639th is over 2^27.
  std::string text = "glint 1\n";
  for (int i = 0; i < 1700; ++i) text += "object o" + std::to_string(i) + " { icosphere 6 }\n";
  auto l = load_text("t.glint", text);
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->diags.error_count(), 1u);
  EXPECT_EQ(l->first_error(),
            "t.glint:1640:16: error: with this object the scene has 134266880 triangles; a frame "
            "may have at most 134217728\n"
            " 1640 | object o1638 { icosphere 6 }\n"
            "      |                ^~~~~~~~~\n"
            "hint: use fewer or coarser objects, or raise the limit with --max-triangles N\n");
}

TEST(Budget, NothingIsTessellatedAfterTheBudgetError) {
  // Distinct meshes (no cache hit): each plane 4096 is 2^25 triangles and ~1.5 GB; the
  // fifth goes over, and the twenty after it must not be made at all.
  LoadOptions o;
  o.max_frame_triangles = 3 * 2 * 9;
  std::string text =
      "glint 1\nobject a { plane 3 }\nobject b { plane 3 }\nobject c { plane 3 }\n"
      "object d { plane 3 }\n";
  for (int i = 0; i < 20; ++i) {
    text += "object z" + std::to_string(i) + " { plane " + std::to_string(4000 + i) + " }\n";
  }
  auto l = load_text("t.glint", text, o);
  EXPECT_EQ(l->diags.error_count(), 1u);
  EXPECT_EQ(l->diags.items().at(0).message,
            "with this object the scene has 72 triangles; a frame may have at most 54");
  EXPECT_EQ(l->diags.items().at(0).loc.line, 5u);
}

// The count made from the parameters is the count tessellation makes.
TEST(Budget, PredictedTrianglesMatchTheMeshes) {
  const struct {
    std::string geometry;
    size_t triangles;
  } cases[] = {
      {"icosphere 2", geom::icosphere(2).triangle_count()},
      {"plane 5", geom::plane(5).triangle_count()},
      {"cube 3", geom::cube(3).triangle_count()},
      {"cylinder 7", geom::cylinder(7).triangle_count()},
      {"cone 9", geom::cone(9).triangle_count()},
      {"uv_sphere [6 5]", geom::uv_sphere(6, 5).triangle_count()},
      {"torus [5 4 1 0.3]", geom::torus(5, 4, 1.0f, 0.3f).triangle_count()},
      {"heightfield { height \"x\" subdiv 6 }",
       geom::heightfield(6, [](float x, float) { return x; }).triangle_count()},
      {"mesh { positions [[0 0 0] [1 0 0] [0 1 0] [1 1 0]] indices [0 1 2 2 1 3] }", 2},
  };
  for (const auto& c : cases) {
    // A budget of exactly the mesh passes, one less fails: the count is exact.
    LoadOptions o;
    o.max_frame_triangles = c.triangles;
    auto ok = load_text("t.glint", "glint 1\nobject a { " + c.geometry + " }\n", o);
    EXPECT_TRUE(ok->scene) << c.geometry << ": " << ok->first_error();
    if (ok->scene) {
      EXPECT_EQ(ok->scene->objects.at(0).mesh->triangle_count(), c.triangles);
    }
    o.max_frame_triangles = c.triangles - 1;
    auto over = load_text("t.glint", "glint 1\nobject a { " + c.geometry + " }\n", o);
    EXPECT_FALSE(over->scene) << c.geometry;
  }
}

TEST(Files, IncludesMustBeRegularFilesAndScenes) {
  const fs::path dir = scratch("files");
  const fs::path fifo = dir / "pipe.glint";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  write(dir / "passwd", "root:x:0:0:root:/root:/bin/bash\n");
  write(dir / "main.glint",
        "glint 1\ninclude \"pipe.glint\"\ninclude \"passwd\"\ninclude \"/dev/zero\"\n");
  auto l = load_file(dir / "main.glint");
  EXPECT_FALSE(l->scene);
  const std::string all = format_diagnostics(l->diags, l->sm);
  const std::string main = (dir / "main.glint").string();
  EXPECT_EQ(all, main + ":2:9: error: cannot read included file \"" + fifo.string() +
                     "\": not a regular file\n"
                     "    2 | include \"pipe.glint\"\n"
                     "      |         ^~~~~~~~~~~~\n"
                     "hint: include paths are relative to the including file\n" +
                     main + ":3:9: error: included file \"" + (dir / "passwd").string() +
                     "\" is not a glint scene\n"
                     "    3 | include \"passwd\"\n"
                     "      |         ^~~~~~~~\n"
                     "hint: a scene file starts with the line \"glint 1\"\n" +
                     main +
                     ":4:9: error: cannot read included file \"/dev/zero\": not a "
                     "regular file\n"
                     "    4 | include \"/dev/zero\"\n"
                     "      |         ^~~~~~~~~~~\n"
                     "hint: include paths are relative to the including file\n");
  EXPECT_EQ(all.find("root:x"), std::string::npos);
}

TEST(Files, AnIncludeMayStartWithCommentsBeforeItsVersionLine) {
  const fs::path dir = scratch("comments");
  write(dir / "lib.glint", "\xEF\xBB\xBF// library\n/* block\n */\n  glint 1\nambient 0.5\n");
  write(dir / "main.glint", "glint 1\ninclude \"lib.glint\"\n");
  auto l = load_file(dir / "main.glint");
  ASSERT_TRUE(l->scene) << l->first_error();
  EXPECT_FLOAT_EQ(l->scene->light_model.ambient.r, 0.5f);
}

// Output paths stay under the scene's folder unless allowed.
TEST(Confinement, OutputPathsStayInTheSceneFolder) {
  const fs::path dir = scratch("confine");
  fs::create_directories(dir / "scenes" / "sub");
  fs::create_symlink("/tmp", dir / "scenes" / "out_link");
  const fs::path scene = dir / "scenes" / "s.glint";
  const fs::path canon = fs::weakly_canonical(dir);
  const struct {
    std::string file;
    std::string resolved;  // empty: allowed
  } cases[] = {
      {"x.png", ""},
      {"sub/x.png", ""},
      {"sub/../x.png", ""},
      {"new_dir/x.png", ""},
      {"../x.png", (canon / "x.png").string()},
      {"sub/../../x.png", (canon / "x.png").string()},
      {"/tmp/glint_confinement_x.png", "/tmp/glint_confinement_x.png"},
      {"out_link/x.png", "/tmp/x.png"},
  };
  for (const auto& c : cases) {
    write(scene, "glint 1\noutput { file \"" + c.file + "\" }\n");
    auto l = load_file(scene);
    if (c.resolved.empty()) {
      EXPECT_TRUE(l->scene) << c.file << ": " << l->first_error();
      continue;
    }
    EXPECT_FALSE(l->scene) << c.file;
    EXPECT_EQ(l->first_error(),
              scene.string() + ":2:15: error: output file \"" + c.file +
                  "\" is outside the scene's folder (it resolves to \"" + c.resolved +
                  "\")\n"
                  "    2 | output { file \"" +
                  c.file + "\" }\n      |               ^" + std::string(c.file.size() + 1, '~') +
                  "\nhint: a scene writes only under its own folder; give --allow-outside to "
                  "let it write there, or use -o\n");
    LoadOptions allow;
    allow.allow_outside = true;
    auto allowed = load_file(scene, allow);
    EXPECT_TRUE(allowed->scene) << c.file << ": " << allowed->first_error();
    if (allowed->scene) {
      EXPECT_EQ(allowed->scene->output.path, c.file);
    }
  }
}

TEST(Confinement, ReadsAreFree) {
  const fs::path dir = scratch("reads");
  fs::create_directories(dir / "common");
  fs::create_directories(dir / "scenes");
  write(dir / "common" / "m.glint", "glint 1\nambient 0.25\n");
  write(dir / "scenes" / "s.glint", "glint 1\ninclude \"../common/m.glint\"\n");
  auto l = load_file(dir / "scenes" / "s.glint");
  ASSERT_TRUE(l->scene) << l->first_error();
  EXPECT_FLOAT_EQ(l->scene->light_model.ambient.g, 0.25f);
}

TEST(Ranges, PositiveFloatsMustNotRoundToZero) {
  auto l = load_text("t.glint", "glint 1\ncamera { near 1e-50 }\n");
  EXPECT_FALSE(l->scene);
  EXPECT_EQ(l->diags.items().at(0).message, "\"near\" is too small for a float: 1e-50");
  EXPECT_EQ(l->diags.items().at(0).hint, "positive numbers must be at least 1.2e-38");
}

}  // namespace
}  // namespace glint::scene
