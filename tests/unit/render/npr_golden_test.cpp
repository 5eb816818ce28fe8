// Golden images of the NPR features: every tests/scenes/npr_*/scene.glint rendered and compared
// with reference.exr (32-bit float RGBA) beside it, within the `max_abs` of its `tolerance`
// file (the largest allowed difference of any channel of any pixel; each case's README says
// why). GLINT_UPDATE_GOLDEN=1 rewrites the references.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/io/image_reader.h"
#include "glint/io/image_writer.h"
#include "glint/render/render.h"
#include "glint/scene/load.h"

namespace glint::render {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> cases() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / "tests/scenes")) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.rfind("npr_", 0) == 0) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

class NprGolden : public testing::TestWithParam<std::string> {};

TEST_P(NprGolden, MatchesReference) {
  const fs::path dir = fs::path(GLINT_SOURCE_DIR) / "tests/scenes" / GetParam();
  SourceManager sources;
  Diagnostics diags;
  auto scene = scene::load_scene((dir / "scene.glint").string(), {}, sources, diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags, sources);
  EXPECT_TRUE(diags.items().empty()) << format_diagnostics(diags, sources);
  const FloatImage image = render(*scene, {}).image;
  const std::string ref_path = (dir / "reference.exr").string();
  if (std::getenv("GLINT_UPDATE_GOLDEN")) {
    io::WriteOptions w;
    w.type = io::PixelType::float32;
    io::write_image(ref_path, image, w);
  }
  std::ifstream tol_file(dir / "tolerance");
  std::string key;
  double max_abs = -1;
  tol_file >> key >> max_abs;
  ASSERT_EQ(key, "max_abs");
  ASSERT_GE(max_abs, 0.0);
  const FloatImage ref = io::read_image(ref_path);
  ASSERT_EQ(ref.width, image.width);
  ASSERT_EQ(ref.height, image.height);
  ASSERT_EQ(ref.pixels.size(), image.pixels.size());
  double worst = 0;
  size_t worst_at = 0;
  for (size_t i = 0; i < ref.pixels.size(); ++i) {
    const double d = std::abs(double(ref.pixels[i]) - double(image.pixels[i]));
    if (d > worst) worst = d, worst_at = i;
  }
  EXPECT_LE(worst, max_abs) << "at pixel " << worst_at / 4 % size_t(ref.width) << ","
                            << worst_at / 4 / size_t(ref.width) << " channel " << worst_at % 4;
}

INSTANTIATE_TEST_SUITE_P(Scenes, NprGolden, testing::ValuesIn(cases()),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace glint::render
