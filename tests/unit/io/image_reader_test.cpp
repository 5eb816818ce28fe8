// io/image_reader.h: images a scene names are read with located diagnostics, and a channel
// subset is read without the other channels.
#include "glint/io/image_reader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "glint/io/image_writer.h"

namespace fs = std::filesystem;
using namespace glint;

namespace {

class ImageReader : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() /
            ("glint_reader_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
  fs::path m_dir;
};

const FileLoc kAt{0, 7, 12, 9};

io::ImageSource source(const std::string& p) {
  return io::ImageSource{p, kAt, "heightfield image", "image paths are relative to the scene file"};
}

TEST_F(ImageReader, ReadsTheFirstChannelsOnly) {
  FloatImage img;
  img.width = 2;
  img.height = 1;
  img.channel_names = {"R", "G", "B", "A"};
  img.pixels = {0.25f, 0.5f, 0.75f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f};
  io::write_image(path("four.exr"), img, {io::PixelType::float32, {}});
  Diagnostics diags;
  std::optional<FloatImage> r = io::read_image(source(path("four.exr")), 1, diags);
  ASSERT_TRUE(r);
  EXPECT_TRUE(diags.items().empty());
  EXPECT_EQ(r->channels(), 1);
  EXPECT_EQ(r->channel_names, std::vector<std::string>{"R"});
  EXPECT_EQ(std::vector<float>(r->pixels.begin(), r->pixels.end()),
            (std::vector<float>{0.25f, 2.0f}));
  // Asking for more channels than the file has gives all of them.
  std::optional<FloatImage> all = io::read_image(source(path("four.exr")), 9, diags);
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->pixels == img.pixels);
}

TEST_F(ImageReader, FailuresAreLocatedErrors) {
  std::ofstream(path("junk.png")) << "not a png";
  Diagnostics diags;
  EXPECT_FALSE(io::read_image_info(source(path("missing.png")), diags));
  EXPECT_FALSE(io::read_image(source(path("junk.png")), 1, diags));
  EXPECT_FALSE(io::read_image_info(source(m_dir.string()), diags));
  ASSERT_EQ(diags.items().size(), 3u);
  for (const Diagnostic& d : diags.items()) {
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_EQ(d.loc.line, kAt.line);
    EXPECT_EQ(d.loc.column, kAt.column);
    EXPECT_EQ(d.hint, "image paths are relative to the scene file");
  }
  EXPECT_EQ(diags.items()[0].message, "cannot read heightfield image \"" + path("missing.png") +
                                          "\": No such file or directory");
  EXPECT_EQ(diags.items()[1].message.rfind(
                "cannot read heightfield image \"" + path("junk.png") + "\": ", 0),
            0u);
  EXPECT_GT(diags.items()[1].message.size(), path("junk.png").size() + 35);  // OIIO says why
  EXPECT_EQ(diags.items()[2].message,
            "cannot read heightfield image \"" + m_dir.string() + "\": it is a directory");
}

TEST_F(ImageReader, OnlyRegularFiles) {
  // /dev/null opens at once but is no image file; a FIFO would block a plain open.
  ASSERT_EQ(::mkfifo(path("fifo.png").c_str(), 0600), 0);
  Diagnostics diags;
  EXPECT_FALSE(io::read_image_info(source(path("fifo.png")), diags));
  EXPECT_FALSE(io::read_image(source("/dev/null"), 1, diags));
  ASSERT_EQ(diags.items().size(), 2u);
  EXPECT_EQ(diags.items()[0].message,
            "cannot read heightfield image \"" + path("fifo.png") + "\": it is not a regular file");
  EXPECT_EQ(diags.items()[1].message,
            "cannot read heightfield image \"/dev/null\": it is not a regular file");
}

TEST_F(ImageReader, InfoWithoutPixels) {
  FloatImage img;
  img.width = 3;
  img.height = 2;
  img.channel_names = {"R", "G", "B"};
  img.pixels.assign(18, 0.5f);
  io::write_image(path("a.png"), img, {io::PixelType::uint16, {}});
  Diagnostics diags;
  std::optional<io::ImageFileInfo> info = io::read_image_info(source(path("a.png")), diags);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->width, 3);
  EXPECT_EQ(info->height, 2);
  EXPECT_EQ(info->type, io::PixelType::uint16);
  EXPECT_EQ(info->channel_names, (std::vector<std::string>{"R", "G", "B"}));
}

}  // namespace
