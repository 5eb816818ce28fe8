// LoadOptions::include_dirs: an include not next to the including file is searched in the
// include directories, in order (SPEC.md 10).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "glint/scene/load.h"

namespace glint::scene {
namespace {

namespace fs = std::filesystem;

class IncludePath : public testing::Test {
 protected:
  void SetUp() override {
    m_root = fs::temp_directory_path() / ("glint_include_path_" + std::to_string(getpid()));
    fs::remove_all(m_root);
    for (const char* d : {"scenes", "lib_a", "lib_b"}) fs::create_directories(m_root / d);
    write("lib_a/common.glint", "glint 1\nmaterial chrome { diffuse 0.25 }\n");
    write("lib_b/common.glint", "glint 1\nmaterial chrome { diffuse 0.75 }\n");
    write("lib_b/extra.glint", "glint 1\nmaterial rubber { diffuse 0.5 }\n");
  }
  void TearDown() override { fs::remove_all(m_root); }
  void write(const std::string& rel, const std::string& text) {
    std::ofstream(m_root / rel, std::ios::binary) << text;
  }
  std::string path(const std::string& rel) const { return (m_root / rel).string(); }
  fs::path m_root;
};

TEST_F(IncludePath, SearchedInOrderAfterTheIncludingFolder) {
  write("scenes/main.glint",
        "glint 1\ninclude \"common.glint\"\ninclude \"extra.glint\"\n"
        "object o { cube 1  material chrome }\nobject p { cube 1  material rubber }\n");
  LoadOptions options;
  options.include_dirs = {path("lib_a"), path("lib_b")};
  SourceManager sm;
  Diagnostics diags;
  auto scene = load_scene(path("scenes/main.glint"), options, sm, diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags, sm);
  EXPECT_EQ(scene->objects[0].front.diffuse, vec3(0.25f));  // lib_a comes first
  EXPECT_EQ(scene->objects[1].front.diffuse, vec3(0.5f));   // only in lib_b

  // The including file's folder comes before every include directory.
  write("scenes/common.glint", "glint 1\nmaterial chrome { diffuse 1 }\n");
  SourceManager sm2;
  Diagnostics diags2;
  auto local = load_scene(path("scenes/main.glint"), options, sm2, diags2);
  ASSERT_TRUE(local) << format_diagnostics(diags2, sm2);
  EXPECT_EQ(local->objects[0].front.diffuse, vec3(1.0f));
}

TEST_F(IncludePath, AMissingFileNamesTheDirectories) {
  write("scenes/main.glint", "glint 1\ninclude \"none.glint\"\n");
  LoadOptions options;
  options.include_dirs = {"lib_a"};
  SourceManager sm;
  Diagnostics diags;
  EXPECT_FALSE(load_scene(path("scenes/main.glint"), options, sm, diags));
  ASSERT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.items()[0].hint,
            "include paths are relative to the including file, then to the include "
            "directories: \"lib_a\"");
  // Without include directories nothing is searched but the including folder.
  write("scenes/other.glint", "glint 1\ninclude \"extra.glint\"\n");
  SourceManager sm2;
  Diagnostics diags2;
  EXPECT_FALSE(load_scene(path("scenes/other.glint"), {}, sm2, diags2));
  EXPECT_EQ(diags2.items()[0].hint, "include paths are relative to the including file");
}

}  // namespace
}  // namespace glint::scene
