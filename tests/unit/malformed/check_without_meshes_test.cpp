// `glint check` validates without tessellating (LoadOptions::make_meshes = false): it reports
// exactly the diagnostics a render's load reports, over the whole malformed corpus and every
// example, and a scene at the triangle budget checks in bounded memory and time.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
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

// What that check may take: seconds and a small fraction of the made meshes' ~6 GB.
constexpr unsigned kCheckSeconds = 60;
constexpr uint64_t kCheckPeakKiB = 256 * 1024;

TEST(CheckWithoutMeshes, ASceneAtTheTriangleBudgetChecksInBoundedMemory) {
  const fs::path d = fs::path(GLINT_BINARY_DIR) / "check_without_meshes_test";
  fs::create_directories(d);
  const fs::path scene = d / "at_the_budget.glint";
  std::ofstream(scene) << kAtTheBudget;
  // Peak memory from the child's rusage, not `ulimit -v`: sanitizer builds reserve terabytes
  // of address space. Made, these meshes take about 6 GB; glint check needs about 14 MB.
  const fs::path out = d / "out.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::unsetenv("OCIO");
    ::alarm(kCheckSeconds);
    ::execl(GLINT_EXE, GLINT_EXE, "check", scene.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  ASSERT_EQ(::wait4(pid, &status, 0, &usage), pid);
  std::ifstream out_file(out);
  std::stringstream text;
  text << out_file.rdbuf();
  ASSERT_TRUE(WIFEXITED(status)) << "killed (timed out?)";
  EXPECT_EQ(WEXITSTATUS(status), 0) << text.str();
  EXPECT_EQ(text.str(), scene.string() + ": ok\n");
  EXPECT_LT(uint64_t(usage.ru_maxrss), kCheckPeakKiB) << "peak RSS in KiB";

  {
    LoadOptions options;
    options.make_meshes = false;
    SourceManager sources;
    Diagnostics diags;
    const auto s = load_scene_text("at_the_budget.glint", kAtTheBudget, options, sources, diags);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->objects.size(), 4u);
    for (const Object& o : s->objects) EXPECT_EQ(o.mesh->triangle_count(), 0u) << o.name;
    // The frame's count is the budget's, made meshes or not.
    EXPECT_EQ(s->triangle_count, 134119452u);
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
