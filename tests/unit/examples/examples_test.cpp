// Golden images of examples/: every examples/*.glint (not the include-only files below
// examples/include/) is rendered by the glint program at its own size and settings and
// compared with tests/scenes/examples/NAME.png within the golden tolerance
// (tests/support/image_compare.h: every channel within 1/255, at most 0.1% of the pixels
// different). The sweep examples' frames and contact sheets, written by examples/sweeps.sh,
// are compared with tests/scenes/examples/sweeps/ in the same way.
// tests/scenes/examples/README.md says how the references are made.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "glint/io/image_reader.h"
#include "support/image_compare.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

const fs::path kSource(GLINT_SOURCE_DIR);

// Examples that warn on purpose: gltf_truck's file has textures, which glint ignores with a
// warning. Every other example must render with --werror.
const std::set<std::string> kExamplesThatWarn = {"gltf_truck"};

// The scene files directly in examples/ (include-only files live in examples/include/).
std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(kSource / "examples"))
    if (e.is_regular_file() && e.path().extension() == ".glint")
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> reference_names() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(kSource / "tests/scenes/examples"))
    if (e.is_regular_file() && e.path().extension() == ".png")
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Every example has a reference and every reference an example.
TEST(Examples, EveryExampleHasAReference) {
  const std::vector<std::string> examples = example_names();
  EXPECT_GE(examples.size(), size_t(20));
  EXPECT_EQ(examples, reference_names());
}

std::vector<std::string> png_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png")
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// `got` matches the reference `want` within the golden tolerance, and the reference is not
// blank: some pixel differs from the top-left one (the background).
void expect_matches_reference(const fs::path& got_path, const fs::path& want_path) {
  const FloatImage got = io::read_image(got_path.string());
  const FloatImage want = io::read_image(want_path.string());
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  ASSERT_EQ(got.channels(), want.channels());
  const test::ImageDifference diff = test::compare_images(got, want);
  EXPECT_LE(diff.worst, test::kGoldenMaxChannelDiff);
  EXPECT_LE(double(diff.differing), test::kGoldenMaxDifferingFraction * double(diff.pixels))
      << diff.differing << " of " << diff.pixels << " pixels differ";
  const size_t c = size_t(want.channels());
  bool varied = false;
  for (size_t i = c; i < want.pixels.size() && !varied; ++i)
    varied = want.pixels[i] != want.pixels[i % c];
  EXPECT_TRUE(varied);
}

class ExampleGolden : public testing::TestWithParam<std::string> {};

TEST_P(ExampleGolden, MatchesReference) {
  const std::string name = GetParam();
  const fs::path out = fs::temp_directory_path() / ("glint_example_" + name + ".png");
  fs::remove(out);
  const std::string werror = kExamplesThatWarn.count(name) ? "" : " --werror";
  const std::string cmd = std::string("'") + GLINT_EXE + "' render '" +
                          (kSource / "examples" / (name + ".glint")).string() + "' -o '" +
                          out.string() + "'" + werror + " --quiet >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  expect_matches_reference(out, kSource / "tests/scenes/examples" / (name + ".png"));
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(All, ExampleGolden, testing::ValuesIn(example_names()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

// examples/sweeps.sh renders the sweep examples with `glint sweep` (every frame and a labelled
// contact sheet of each, with --werror): it writes exactly the files of
// tests/scenes/examples/sweeps/, and each matches its reference.
TEST(ExampleSweeps, FramesAndSheetsMatchReferences) {
  const fs::path out = fs::temp_directory_path() / "glint_example_sweeps";
  fs::remove_all(out);
  const std::string cmd = std::string("bash '") + (kSource / "examples/sweeps.sh").string() +
                          "' '" + GLINT_EXE + "' '" + out.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const fs::path refs = kSource / "tests/scenes/examples/sweeps";
  const std::vector<std::string> written = png_names(out / "sweeps");
  ASSERT_EQ(written, png_names(refs));
  // Six frames and a sheet for each of the two sweeps.
  EXPECT_EQ(written.size(), size_t(14));
  for (const std::string& name : written) {
    SCOPED_TRACE(name);
    expect_matches_reference(out / "sweeps" / name, refs / name);
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace glint
