// glint's metadata in TIFF and JPEG (packed into the ImageDescription, unpacked on read), the
// colour-space label OIIO would otherwise replace, and straight alpha in PNG and TIFF.
#include "io/metadata.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/io/image_writer.h"

namespace fs = std::filesystem;
using namespace glint::io;

namespace {

class MetadataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() /
            ("glint_meta_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
  fs::path m_dir;
};

glint::FloatImage rgba(std::vector<float> pixels) {
  glint::FloatImage img;
  img.width = int(pixels.size() / 4);
  img.height = 1;
  img.channel_names = {"R", "G", "B", "A"};
  img.pixels.assign(pixels.begin(), pixels.end());
  return img;
}

std::string find(const Attributes& a, const std::string& key) {
  std::string found = "<missing>";
  for (const auto& [k, v] : a)
    if (k == key) found = v;
  return found;
}

TEST(Metadata, PackedOnlyForTiffAndJpegAndUnpackedAgain) {
  const Attributes a = {{"Software", "glint 0.1.0"},
                        {"glint:scene", "a\\b\nc.glint"},
                        {"oiio:ColorSpace", "raw"},
                        {"glint:colorspace", "raw"}};
  EXPECT_EQ(attributes_for(ImageFormat::png, a), a);
  EXPECT_EQ(attributes_for(ImageFormat::exr, a), a);
  Attributes t = attributes_for(ImageFormat::tiff, a);
  EXPECT_EQ(t,
            (Attributes{{"Software", "glint 0.1.0"},
                        {"oiio:ColorSpace", "raw"},
                        {"ImageDescription",
                         "glint metadata\nglint:scene=a\\\\b\\nc.glint\nglint:colorspace=raw"}}));
  // What OIIO gives back for a JPEG: the description, and its own "sRGB".
  t[1].second = "sRGB";
  unpack_attributes(t);
  EXPECT_EQ(t, (Attributes{{"Software", "glint 0.1.0"},
                           {"glint:scene", "a\\b\nc.glint"},
                           {"glint:colorspace", "raw"},
                           {"oiio:ColorSpace", "raw"}}));
  // Someone else's description is left alone.
  Attributes other = {{"ImageDescription", "a photo"}, {"oiio:ColorSpace", "sRGB"}};
  unpack_attributes(other);
  EXPECT_EQ(other, (Attributes{{"ImageDescription", "a photo"}, {"oiio:ColorSpace", "sRGB"}}));
}

TEST_F(MetadataTest, GlintMetadataReadsBackFromTiffAndJpeg) {
  const Attributes meta = {{"glint:version", "0.1.0"},
                           {"glint:scene", "scenes/two\nlines.glint"},
                           {"glint:params", "k=0.5, c=[1 0 0]"},
                           {"glint:colorspace", "sRGB - Display"},
                           {"oiio:ColorSpace", "sRGB - Display"}};
  for (const std::string name : {"m.tif", "m.jpg", "m.png", "m.exr"}) {
    const PixelType type = name == "m.exr" ? PixelType::half : PixelType::uint8;
    write_image(path(name), rgba({0.25f, 0.5f, 0.75f, 1.f}), {type, meta});
    const ImageFileInfo info = read_image_info(path(name));
    for (const auto& [k, v] : meta) EXPECT_EQ(find(info.metadata, k), v) << name << " " << k;
    EXPECT_EQ(find(info.metadata, "ImageDescription"), "<missing>") << name;
    EXPECT_EQ(find(info.metadata, "Software"), "glint 0.1.0") << name;
  }
}

// `iinfo`/`oiiotool` as the oracle for the raw stored codes: with alpha, PNG and TIFF hold the
// straight colour as given (0.25 at A = 0.5 is code 64, not OIIO's un-premultiplied 127).
TEST_F(MetadataTest, StraightAlphaIsStoredAsGiven) {
  if (std::system("oiiotool --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  WriteOptions o{PixelType::uint8, {}};
  o.alpha = true;
  for (const std::string name : {"a.png", "a.tif"}) {
    write_image(path(name), rgba({0.25f, 0.5f, 1.f, 0.5f, 0.f, 0.f, 0.f, 0.f}), o);
    const ImageFileInfo info = read_image_info(path(name));
    EXPECT_EQ(info.channel_names, (std::vector<std::string>{"R", "G", "B", "A"})) << name;
    const std::string out = path(name + ".txt");
    const std::string cmd = "oiiotool --iconfig oiio:UnassociatedAlpha 1 --dumpdata '" +
                            path(name) + "' >'" + out + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream f(out);
    const std::string text((std::istreambuf_iterator<char>(f)), {});
    EXPECT_NE(text.find("Pixel (0, 0): 64 128 255 128 ("), std::string::npos) << name << "\n"
                                                                              << text;
    EXPECT_NE(text.find("Pixel (1, 0): 0 0 0 0 ("), std::string::npos) << text;
  }
  // Without the option: RGB only, as before.
  write_image(path("b.png"), rgba({0.25f, 0.5f, 1.f, 0.5f}), {PixelType::uint8, {}});
  EXPECT_EQ(read_image_info(path("b.png")).channel_names.size(), 3u);
}

}  // namespace
