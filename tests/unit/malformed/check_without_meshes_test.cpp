// `glint check` validates without tessellating (LoadOptions::make_meshes = false): it reports
// exactly the diagnostics a render's load reports, over the whole malformed corpus and every
// example, and a scene at the triangle budget checks in bounded memory and time.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "glint/scene/load.h"

namespace fs = std::filesystem;

namespace glint::scene {
namespace {

// Every scene of the corpus and of examples/, relative to the repository root.
std::vector<std::string> scene_paths() {
  std::vector<std::string> paths;
  for (const char* dir : {"tests/malformed", "examples"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(GLINT_SOURCE_DIR) / dir)) {
      if (e.is_regular_file() && e.path().extension() == ".glint") {
        paths.push_back(fs::relative(e.path(), GLINT_SOURCE_DIR).string());
      }
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

// Every diagnostic of loading `path`, formatted as the CLI prints them.
std::string diagnostics_of(const std::string& path, bool make_meshes, bool& built) {
  LoadOptions options;
  options.make_meshes = make_meshes;
  SourceManager sources;
  Diagnostics diags;
  const std::optional<Scene> scene = load_scene(path, options, sources, diags);
  built = scene.has_value();
  std::string text;
  for (const Diagnostic& d : diags.items()) text += format_diagnostic(d, sources);
  return text;
}

class CheckWithoutMeshes : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckWithoutMeshes, ReportsWhatARenderReports) {
  // Paths in the corpus are relative to the repository root, as the CLI test runs them.
  const fs::path cwd = fs::current_path();
  fs::current_path(GLINT_SOURCE_DIR);
  bool built_made = false, built_unmade = false;
  const std::string made = diagnostics_of(GetParam(), true, built_made);
  const std::string unmade = diagnostics_of(GetParam(), false, built_unmade);
  fs::current_path(cwd);
  EXPECT_EQ(unmade, made);
  EXPECT_EQ(built_unmade, built_made);
}

INSTANTIATE_TEST_SUITE_P(CorpusAndExamples, CheckWithoutMeshes, ::testing::ValuesIn(scene_paths()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

// Four distinct planes of 4096, 4095, 4094, 4093: 134,119,452 triangles, just under the frame
// budget of 2^27, each mesh distinct (nothing shared). Made, they take about 6 GB.
constexpr const char* kAtTheBudget = R"(glint 1
image { size 64 64 }
camera { position [0 3 3] }
light l point { position [0 5 5] }
object a { plane 4096  material { diffuse [1 1 1] } }
object b { plane 4095  material { diffuse [1 1 1] } }
object c { plane 4094  material { diffuse [1 1 1] } }
object d { plane 4093  material { diffuse [1 1 1] } }
)";

TEST(CheckWithoutMeshes, ASceneAtTheTriangleBudgetChecksInBoundedMemory) {
  const fs::path d = fs::path(GLINT_BINARY_DIR) / "check_without_meshes_test";
  fs::create_directories(d);
  const fs::path scene = d / "at_the_budget.glint";
  std::ofstream(scene) << kAtTheBudget;
  // 512 MiB of address space and 60 s: glint check itself needs about 14 MB here.
  const std::string cmd = "ulimit -v 524288 && env -u OCIO timeout 60 '" + std::string(GLINT_EXE) +
                          "' check '" + scene.string() + "' >'" + (d / "out.txt").string() +
                          "' 2>&1";
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  std::ifstream out(d / "out.txt");
  std::stringstream text;
  text << out.rdbuf();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << text.str();
  EXPECT_EQ(text.str(), scene.string() + ": ok\n");

  {
    LoadOptions options;
    options.make_meshes = false;
    SourceManager sources;
    Diagnostics diags;
    const auto s = load_scene_text("at_the_budget.glint", kAtTheBudget, options, sources, diags);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->objects.size(), 4u);
    for (const Object& o : s->objects) EXPECT_EQ(o.mesh->triangle_count(), 0u) << o.name;
  }
  // The budget still holds without meshes: one triangle less and the last plane is refused.
  LoadOptions options;
  options.make_meshes = false;
  options.max_frame_triangles = 134119452 - 1;
  SourceManager sources;
  Diagnostics diags;
  EXPECT_FALSE(load_scene_text("at_the_budget.glint", kAtTheBudget, options, sources, diags));
  ASSERT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.items()[0].message,
            "with this object the scene has 134119452 triangles; a frame may have at most "
            "134119451");
  EXPECT_EQ(diags.items()[0].loc.line, 8u);
}

}  // namespace
}  // namespace glint::scene
