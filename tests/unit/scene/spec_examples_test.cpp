// Every ```glint block of format/SPEC.md is a complete scene that must load without
// diagnostics. The blocks are also kept as files in tests/spec/ (named by a first line
// `// file: NAME.glint`, else example_NN.glint) so that includes between examples resolve and
// the examples can be run by hand; this test fails when a file and its block drift apart.
// GLINT_UPDATE_SPEC=1 rewrites tests/spec/ from SPEC.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "glint/scene/load.h"

namespace glint::scene {
namespace {

namespace fs = std::filesystem;

struct Example {
  std::string file;  // name in tests/spec/
  std::string text;
  int line = 0;  // of the opening fence in SPEC.md
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Example> extract_examples() {
  std::istringstream spec(read_file(fs::path(GLINT_SOURCE_DIR) / "format/SPEC.md"));
  std::vector<Example> out;
  std::string line;
  int number = 0;
  std::optional<Example> current;
  while (std::getline(spec, line)) {
    ++number;
    if (!current && line == "```glint") {
      current = Example{};
      current->line = number;
    } else if (current && line == "```") {
      const std::string tag = "// file: ";
      if (current->text.rfind(tag, 0) == 0) {
        current->file = current->text.substr(tag.size(), current->text.find('\n') - tag.size());
      } else {
        char name[32];
        std::snprintf(name, sizeof name, "example_%02zu.glint", out.size() + 1);
        current->file = name;
      }
      out.push_back(*current);
      current.reset();
    } else if (current) {
      current->text += line + "\n";
    }
  }
  return out;
}

TEST(SpecExamples, FilesMatchTheSpec) {
  const fs::path dir = fs::path(GLINT_SOURCE_DIR) / "tests/spec";
  std::vector<Example> examples = extract_examples();
  ASSERT_GE(examples.size(), 8u);
  const char* update = std::getenv("GLINT_UPDATE_SPEC");
  std::set<std::string> names;
  for (const Example& e : examples) {
    EXPECT_TRUE(names.insert(e.file).second) << "two examples named " << e.file;
    if (update && *update == '1') std::ofstream(dir / e.file, std::ios::binary) << e.text;
    EXPECT_EQ(read_file(dir / e.file), e.text)
        << "tests/spec/" << e.file << " differs from the block at SPEC.md:" << e.line
        << " (run with GLINT_UPDATE_SPEC=1)";
  }
  for (const auto& f : fs::directory_iterator(dir)) {
    if (f.path().extension() == ".glint") {
      EXPECT_TRUE(names.count(f.path().filename().string()))
          << f.path() << " is not an example in SPEC.md any more";
    }
  }
}

TEST(SpecExamples, EveryExampleLoads) {
  fs::path old_cwd = fs::current_path();
  fs::current_path(GLINT_SOURCE_DIR);
  for (const Example& e : extract_examples()) {
    SourceManager sm;
    Diagnostics diags;
    // Loaded from SPEC.md's text, named as its file so that includes resolve in tests/spec/.
    auto scene = load_scene_text("tests/spec/" + e.file, e.text, {}, sm, diags);
    EXPECT_TRUE(scene) << "SPEC.md:" << e.line << "\n" << format_diagnostics(diags, sm);
    EXPECT_EQ(diags.items().size(), 0u) << "SPEC.md:" << e.line;
  }
  fs::current_path(old_cwd);
}

}  // namespace
}  // namespace glint::scene
