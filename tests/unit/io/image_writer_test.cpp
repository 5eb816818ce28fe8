#include "glint/io/image_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>
#include <tuple>

#include "glint/core/error.h"
#include "glint/core/version.h"

namespace fs = std::filesystem;
using glint::FloatImage;
using namespace glint::io;

namespace {

// A fresh directory per test, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir =
        fs::temp_directory_path() / ("glint_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(m_dir)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path m_dir;
};

FloatImage rgb_row(const std::vector<float>& values) {
  // One pixel per value, the same in R, G and B.
  FloatImage img;
  img.width = int(values.size());
  img.height = 1;
  img.channel_names = {"R", "G", "B"};
  for (float v : values) {
    img.pixels.push_back(v);
    img.pixels.push_back(v);
    img.pixels.push_back(v);
  }
  return img;
}

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

bool have_oiiotool() {
  return std::system("command -v oiiotool > /dev/null 2>&1") == 0;
}

std::string find_meta(const ImageFileInfo& info, const std::string& key) {
  for (const auto& [k, v] : info.metadata) {
    if (k == key) return v;
  }
  return "<missing>";
}

int channel_index(const FloatImage& img, const std::string& name) {
  for (int c = 0; c < img.channels(); ++c) {
    if (img.channel_names[size_t(c)] == name) return c;
  }
  return -1;
}

// Samples probing OIIO's quantiser: code boundaries (k + 0.5) / max and their 1-ulp
// neighbours, and the specials.
std::vector<float> quantisation_probe(float max) {
  std::vector<float> v = {0.f,
                          1.f,
                          0.5f,
                          -0.1f,
                          1.5f,
                          std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          -0.f,
                          1e-30f};
  const int step = max > 255.f ? 257 : 1;  // 16 bit: every 257th boundary
  for (int k = 0; k < int(max); k += step) {
    const float x = (float(k) + 0.5f) / max;
    v.push_back(std::nextafter(x, 0.f));
    v.push_back(x);
    v.push_back(std::nextafter(x, 2.f));
  }
  return v;
}

// Independent statement of the rule: round half away from zero of the float product.
long expected_code(float x, float max) {
  if (std::isnan(x)) return 0;
  const float p = x * max;
  if (p <= 0.f) return 0;
  if (p >= max) return long(max);
  const float f = std::floor(p);
  return long(f) + (p - f >= 0.5f ? 1 : 0);
}

}  // namespace

TEST(IoExtensions, SupportedAndDefaults) {
  EXPECT_TRUE(is_supported_extension("a.png"));
  EXPECT_TRUE(is_supported_extension("dir.x/a.EXR"));
  EXPECT_TRUE(is_supported_extension("a.TiF"));
  EXPECT_TRUE(is_supported_extension("a.tiff"));
  EXPECT_TRUE(is_supported_extension("a.jpg"));
  EXPECT_TRUE(is_supported_extension("a.JPEG"));
  EXPECT_FALSE(is_supported_extension("a.bmp"));
  EXPECT_FALSE(is_supported_extension("png"));
  EXPECT_FALSE(is_supported_extension("a.png.gz"));
  EXPECT_EQ(default_pixel_type("a.png"), PixelType::uint8);
  EXPECT_EQ(default_pixel_type("a.tif"), PixelType::uint8);
  EXPECT_EQ(default_pixel_type("a.jpeg"), PixelType::uint8);
  EXPECT_EQ(default_pixel_type("a.exr"), PixelType::half);
  EXPECT_THROW(default_pixel_type("a.bmp"), glint::Error);
}

TEST(IoExtensions, BitDepthsPerFormat) {
  EXPECT_EQ(supported_bit_depths("a.png"), (std::vector<int>{8, 16}));
  EXPECT_EQ(supported_bit_depths("a.TIFF"), (std::vector<int>{8, 16}));
  EXPECT_EQ(supported_bit_depths("a.jpeg"), (std::vector<int>{8}));
  EXPECT_EQ(supported_bit_depths("a.exr"), (std::vector<int>{16, 32}));
  EXPECT_TRUE(supported_bit_depths("a.bmp").empty());
  EXPECT_EQ(pixel_type_for_bits("a.png", 0), PixelType::uint8);
  EXPECT_EQ(pixel_type_for_bits("a.png", 16), PixelType::uint16);
  EXPECT_EQ(pixel_type_for_bits("a.exr", 0), PixelType::half);
  EXPECT_EQ(pixel_type_for_bits("a.exr", 32), PixelType::float32);
  EXPECT_EQ(pixel_type_for_bits("a.exr", 8), std::nullopt);
  EXPECT_EQ(pixel_type_for_bits("a.jpg", 16), std::nullopt);
  EXPECT_EQ(pixel_type_for_bits("a.png", 32), std::nullopt);
  EXPECT_EQ(pixel_type_for_bits("a.bmp", 8), std::nullopt);
}

TEST_F(IoTest, UnsupportedExtensionIsAnError) {
  try {
    write_image(path("x.bmp"), rgb_row({0.5f}), {PixelType::uint8, {}});
    FAIL() << "no error";
  } catch (const glint::Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.bmp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unsupported extension"), std::string::npos);
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoTest, InvalidTypeCombinationsAreErrors) {
  const FloatImage img = rgb_row({0.5f});
  for (const auto& [name, type] :
       std::vector<std::pair<std::string, PixelType>>{{"a.exr", PixelType::uint8},
                                                      {"a.exr", PixelType::uint16},
                                                      {"a.png", PixelType::float32},
                                                      {"a.png", PixelType::half},
                                                      {"a.jpg", PixelType::uint16},
                                                      {"a.jpg", PixelType::half},
                                                      {"a.tif", PixelType::float32}}) {
    try {
      write_image(path(name), img, {type, {}});
      ADD_FAILURE() << name << " " << to_string(type) << " accepted";
    } catch (const glint::Error& e) {
      EXPECT_NE(std::string(e.what()).find("cannot store"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoTest, ExrFloatRoundTripIsExactWithLayers) {
  FloatImage img;
  img.width = 3;
  img.height = 2;
  img.channel_names = {"R", "G", "B", "A", "diffuse.R", "diffuse.G", "diffuse.B", "depth.Z"};
  const float specials[] = {0.18f, -5.25f, 1e-30f, 65504.f * 4.f, 0.1f, 1.f / 3.f, 16.f, 0.f};
  for (size_t i = 0; i < size_t(6 * 8); ++i) {
    img.pixels.push_back(specials[i % 8] * float(1 + i));
  }
  img.pixels[5] = std::numeric_limits<float>::quiet_NaN();
  write_image(path("f.exr"), img, {PixelType::float32, {}});
  const FloatImage back = read_image(path("f.exr"));
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  ASSERT_EQ(back.channels(), 8);
  EXPECT_EQ(read_image_info(path("f.exr")).type, PixelType::float32);
  for (int c = 0; c < 8; ++c) {
    const int bc = channel_index(back, img.channel_names[size_t(c)]);
    ASSERT_GE(bc, 0) << img.channel_names[size_t(c)];
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 3; ++x) {
        const float a = img.pixel(x, y)[c];
        const float b = back.pixel(x, y)[bc];
        if (std::isnan(a)) {
          EXPECT_TRUE(std::isnan(b));
        } else {
          EXPECT_EQ(a, b) << img.channel_names[size_t(c)] << " " << x << "," << y;
        }
      }
    }
  }
  // Beauty channels come first, as given.
  EXPECT_EQ(back.channel_names[0], "R");
  EXPECT_EQ(back.channel_names[3], "A");
}

TEST_F(IoTest, ExrHalfIsWithinHalfPrecision) {
  std::vector<float> values;
  for (int i = 0; i < 200; ++i) values.push_back(std::ldexp(1.f + float(i) / 197.f, i % 20 - 10));
  values.push_back(0.f);
  values.push_back(-0.18f);
  const FloatImage img = rgb_row(values);
  write_image(path("h.exr"), img, {PixelType::half, {}});
  EXPECT_EQ(read_image_info(path("h.exr")).type, PixelType::half);
  const FloatImage back = read_image(path("h.exr"));
  ASSERT_EQ(back.pixels.size(), img.pixels.size());
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    // half has an 11-bit significand: round to nearest is within 2^-11 relative.
    EXPECT_NEAR(back.pixels[i], img.pixels[i], std::abs(img.pixels[i]) * 0x1p-11f) << i;
  }
}

TEST_F(IoTest, Png8QuantisesLikeOiio) {
  const std::vector<float> probe = quantisation_probe(255.f);
  write_image(path("q.png"), rgb_row(probe), {PixelType::uint8, {}});
  const ImageFileInfo info = read_image_info(path("q.png"));
  EXPECT_EQ(info.type, PixelType::uint8);
  EXPECT_EQ(info.channel_names, (std::vector<std::string>{"R", "G", "B"}));
  const FloatImage back = read_image(path("q.png"));
  ASSERT_EQ(back.pixels.size(), probe.size() * 3);
  auto code = [&](size_t i) { return std::lround(back.pixels[3 * i] * 255.f); };
  // Hand-checked values.
  EXPECT_EQ(code(0), 0);
  EXPECT_EQ(code(1), 255);
  EXPECT_EQ(code(2), 128);  // 127.5 is an exact tie: away from zero
  EXPECT_EQ(code(3), 0);    // -0.1
  EXPECT_EQ(code(4), 255);  // 1.5
  EXPECT_EQ(code(5), 0);    // NaN
  EXPECT_EQ(code(6), 255);  // +Inf
  EXPECT_EQ(code(7), 0);    // -Inf
  EXPECT_EQ(code(8), 0);    // -0
  EXPECT_EQ(code(9), 0);    // 1e-30
  for (size_t i = 0; i < probe.size(); ++i) {
    EXPECT_EQ(code(i), expected_code(probe[i], 255.f)) << "x=" << probe[i];
  }
}

TEST_F(IoTest, Png16QuantisesLikeOiio) {
  const std::vector<float> probe = quantisation_probe(65535.f);
  write_image(path("q16.png"), rgb_row(probe), {PixelType::uint16, {}});
  EXPECT_EQ(read_image_info(path("q16.png")).type, PixelType::uint16);
  const FloatImage back = read_image(path("q16.png"));
  auto code = [&](size_t i) { return std::lround(double(back.pixels[3 * i]) * 65535.0); };
  EXPECT_EQ(code(2), 32768);  // 32767.5 tie
  EXPECT_EQ(code(3), 0);
  EXPECT_EQ(code(4), 65535);
  EXPECT_EQ(code(5), 0);
  for (size_t i = 0; i < probe.size(); ++i) {
    EXPECT_EQ(code(i), expected_code(probe[i], 65535.f)) << "x=" << probe[i];
  }
}

// The quantiser against OIIO's own: oiiotool converts the same float EXR to 8 and 16 bit.
TEST_F(IoTest, QuantisationMatchesOiiotoolExactly) {
  if (!have_oiiotool()) GTEST_SKIP() << "oiiotool not found";
  for (const auto& [type, max, d] : std::vector<std::tuple<PixelType, float, std::string>>{
           {PixelType::uint8, 255.f, "uint8"}, {PixelType::uint16, 65535.f, "uint16"}}) {
    const std::vector<float> probe = quantisation_probe(max);
    const FloatImage img = rgb_row(probe);
    write_image(path("p.exr"), img, {PixelType::float32, {}});
    write_image(path("glint.png"), img, {type, {}});
    const std::string cmd = "oiiotool '" + path("p.exr") + "' -d " + d + " -o '" +
                            path("oracle.png") + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const FloatImage a = read_image(path("glint.png"));
    const FloatImage b = read_image(path("oracle.png"));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    int mismatches = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) mismatches += a.pixels[i] != b.pixels[i];
    EXPECT_EQ(mismatches, 0) << d;
  }
}

TEST_F(IoTest, TiffRoundTrip16AndDropsAlpha) {
  FloatImage img;
  img.width = 2;
  img.height = 1;
  img.channel_names = {"R", "G", "B", "A"};
  img.pixels = {0.f, 0.5f, 1.f, 0.25f, 0.25f, 2.f, -1.f, 1.f};
  write_image(path("t.tif"), img, {PixelType::uint16, {}});
  const FloatImage back = read_image(path("t.tif"));
  ASSERT_EQ(back.channel_names, (std::vector<std::string>{"R", "G", "B"}));
  const long expected[] = {0, 32768, 65535, 16384, 65535, 0};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(std::lround(double(back.pixels[i]) * 65535.0), expected[i]) << i;
  }
}

TEST_F(IoTest, JpegWritesRgb) {
  FloatImage img = rgb_row(std::vector<float>(64, 0.5f));
  write_image(path("j.jpg"), img, {PixelType::uint8, {}});
  const FloatImage back = read_image(path("j.jpg"));
  ASSERT_EQ(back.channels(), 3);
  EXPECT_NEAR(back.pixels[0], 128.f / 255.f, 2.f / 255.f);
}

TEST_F(IoTest, NonExrNeedsRgbChannels) {
  FloatImage img;
  img.width = 1;
  img.height = 1;
  img.channel_names = {"Y"};
  img.pixels = {0.5f};
  EXPECT_THROW(write_image(path("y.png"), img, {PixelType::uint8, {}}), glint::Error);
  write_image(path("y.exr"), img, {PixelType::half, {}});  // EXR takes any channels
  EXPECT_EQ(entries(), (std::vector<std::string>{"y.exr"}));
}

TEST_F(IoTest, MalformedImagesAreErrors) {
  FloatImage img = rgb_row({0.1f, 0.2f});
  img.pixels.pop_back();
  EXPECT_THROW(write_image(path("a.exr"), img, {PixelType::half, {}}), glint::Error);
  FloatImage dup = rgb_row({0.1f});
  dup.channel_names = {"R", "R", "B"};
  EXPECT_THROW(write_image(path("a.exr"), dup, {PixelType::half, {}}), glint::Error);
  EXPECT_THROW(write_image(path("a.exr"), FloatImage{}, {PixelType::half, {}}), glint::Error);
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoTest, MetadataReadsBackFromExrAndPng) {
  const std::vector<std::pair<std::string, std::string>> meta = {
      {"glint:version", glint::kVersion},
      {"glint:scene", "scenes/cornell.glint"},
      {"glint:params", "spp=4 width=64"},
      {"glint:display", "sRGB"},
      {"glint:view", "ACES 1.0 - SDR Video"}};
  for (const auto& [name, type] :
       std::vector<std::pair<std::string, PixelType>>{{"m.exr", PixelType::half},
                                                      {"m.png", PixelType::uint8},
                                                      {"m16.png", PixelType::uint16}}) {
    write_image(path(name), rgb_row({0.25f, 0.5f}), {type, meta});
    const ImageFileInfo info = read_image_info(path(name));
    for (const auto& [k, v] : meta) EXPECT_EQ(find_meta(info, k), v) << name << " " << k;
    EXPECT_EQ(find_meta(info, "Software"), std::string("glint ") + glint::kVersion) << name;
  }
  EXPECT_EQ(find_meta(read_image_info(path("m.exr")), "compression"), "zip");
}

TEST_F(IoTest, MissingDirectoryIsAClearErrorAndLeavesNothing) {
  const std::string p = path("nope/sub/out.png");
  try {
    write_image(p, rgb_row({0.5f}), {PixelType::uint8, {}});
    FAIL() << "no error";
  } catch (const glint::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoTest, ParentIsAFileIsAnError) {
  std::ofstream(path("file")) << "x";
  EXPECT_THROW(write_image(path("file/out.exr"), rgb_row({0.5f}), {PixelType::half, {}}),
               glint::Error);
  EXPECT_EQ(entries(), (std::vector<std::string>{"file"}));
}

TEST_F(IoTest, FailedWriteLeavesExistingFileUntouched) {
  write_image(path("keep.png"), rgb_row({0.25f, 0.75f}), {PixelType::uint8, {}});
  const std::string before = slurp(path("keep.png"));
  // Fails validation (no temp file yet).
  EXPECT_THROW(write_image(path("keep.png"), rgb_row({0.5f}), {PixelType::half, {}}), glint::Error);
  FloatImage bad = rgb_row({0.5f});
  bad.channel_names = {"X", "Y", "Z"};
  EXPECT_THROW(write_image(path("keep.png"), bad, {PixelType::uint8, {}}), glint::Error);
  EXPECT_EQ(slurp(path("keep.png")), before);
  EXPECT_EQ(entries(), (std::vector<std::string>{"keep.png"}));
}

// The temporary file has been written when the rename fails: it must be removed.
TEST_F(IoTest, FailedRenameRemovesTheTemporaryFile) {
  fs::create_directories(m_dir / "out.exr" / "child");
  try {
    write_image(path("out.exr"), rgb_row({0.5f}), {PixelType::half, {}});
    FAIL() << "no error";
  } catch (const glint::Error& e) {
    EXPECT_NE(std::string(e.what()).find("rename"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.exr"}));
  EXPECT_TRUE(fs::is_directory(m_dir / "out.exr" / "child"));
}

TEST_F(IoTest, OverwriteReplacesTheFile) {
  write_image(path("o.png"), rgb_row({0.f}), {PixelType::uint8, {}});
  write_image(path("o.png"), rgb_row({1.f, 1.f}), {PixelType::uint8, {}});
  const FloatImage back = read_image(path("o.png"));
  EXPECT_EQ(back.width, 2);
  EXPECT_EQ(back.pixels[0], 1.f);
  EXPECT_EQ(entries(), (std::vector<std::string>{"o.png"}));
}

TEST_F(IoTest, ReadMissingFileIsAnError) {
  try {
    read_image(path("missing.exr"));
    FAIL() << "no error";
  } catch (const glint::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.exr"), std::string::npos);
  }
  std::ofstream(path("junk.png")) << "not a png";
  EXPECT_THROW(read_image(path("junk.png")), glint::Error);
}

// Temporary names are reserved with O_EXCL, so writers racing for one destination never share
// a temporary file; the destination always ends up a complete image from one of them.
TEST_F(IoTest, ConcurrentWritesToOneDestination) {
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([this, t] {
      const FloatImage img = rgb_row(std::vector<float>(256, 0.25f * float(t)));
      for (int i = 0; i < 10; ++i) write_image(path("race.png"), img, {PixelType::uint8, {}});
    });
  }
  for (auto& th : threads) th.join();
  const FloatImage back = read_image(path("race.png"));
  ASSERT_EQ(back.width, 256);
  for (float v : back.pixels) EXPECT_EQ(v, back.pixels[0]);
  EXPECT_EQ(entries(), (std::vector<std::string>{"race.png"}));
}

TEST(IoExtensions, OneLowerCasingAndFormatLookup) {
  EXPECT_EQ(lowercase_extension("dir.X/a.PnG"), ".png");
  EXPECT_EQ(lowercase_extension("a.tar.GZ"), ".gz");
  EXPECT_EQ(lowercase_extension("noext"), "");
  EXPECT_EQ(image_format("a.EXR"), ImageFormat::exr);
  EXPECT_EQ(image_format("a.png"), ImageFormat::png);
  EXPECT_EQ(image_format("a.Tif"), ImageFormat::tiff);
  EXPECT_EQ(image_format("a.tiff"), ImageFormat::tiff);
  EXPECT_EQ(image_format("a.jpg"), ImageFormat::jpeg);
  EXPECT_EQ(image_format("a.JPEG"), ImageFormat::jpeg);
  EXPECT_EQ(image_format("a.bmp"), ImageFormat::unknown);
  EXPECT_EQ(image_format("png"), ImageFormat::unknown);
  EXPECT_STREQ(format_name(ImageFormat::tiff), "TIFF");
  EXPECT_STREQ(format_name(ImageFormat::unknown), "unknown");
}

// The Diagnostics entry point: the same message, at the location given, and false.
TEST_F(IoTest, WriteErrorsAreDiagnosticsAtTheirLocation) {
  glint::Diagnostics diags;
  const glint::FileLoc loc{0, 3, 7, 5};
  EXPECT_FALSE(write_image(path("x.jpg"), rgb_row({0.5f}), {PixelType::uint16, {}}, diags, loc));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message,
            "cannot write \"" + path("x.jpg") + "\": JPEG cannot store uint16 pixels (use uint8)");
  EXPECT_EQ(diags.items()[0].loc.line, 3u);
  EXPECT_EQ(diags.items()[0].loc.column, 7u);
  EXPECT_TRUE(entries().empty());
  EXPECT_TRUE(write_image(path("x.png"), rgb_row({0.5f}), {PixelType::uint8, {}}, diags));
  EXPECT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(entries(), (std::vector<std::string>{"x.png"}));
}

TEST_F(IoTest, PngCompressionLevelChangesTheFileNotThePixels) {
  // A gradient with a noisy band: every level (and the Up filter below level 6) reads back
  // the same 8- and 16-bit codes; stored (0) is the largest file and 9 the smallest.
  FloatImage img;
  img.width = 97;
  img.height = 61;
  img.channel_names = {"R", "G", "B", "A"};
  uint32_t seed = 12345;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      seed = seed * 1664525u + 1013904223u;
      const float noise = y > 20 && y < 40 ? float(seed >> 8) / float(1 << 24) : 0.0f;
      img.pixels.insert(img.pixels.end(), {float(x) / 96.0f, float(y) / 60.0f, noise, 1.0f});
    }
  }
  for (PixelType type : {PixelType::uint8, PixelType::uint16}) {
    std::vector<size_t> sizes;
    FloatImage first;
    for (int level : {0, 1, 6, 9}) {
      WriteOptions o;
      o.type = type;
      o.png_compression = level;
      const std::string p = path("l" + std::to_string(level) + ".png");
      write_image(p, img, o);
      sizes.push_back(fs::file_size(p));
      const FloatImage back = read_image(p);
      if (level == 0) first = back;
      EXPECT_TRUE(back.pixels == first.pixels) << "level " << level << " " << to_string(type);
    }
    EXPECT_GT(sizes[0], sizes[1]) << to_string(type);
    EXPECT_GE(sizes[1], sizes[3]) << to_string(type);
  }
  WriteOptions bad;
  bad.type = PixelType::uint8;
  bad.png_compression = 10;
  glint::Diagnostics diags;
  EXPECT_FALSE(write_image(path("bad.png"), img, bad, diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message, "cannot write \"" + path("bad.png") +
                                          "\": PNG compression level 10 is not between 0 and 9");
  EXPECT_FALSE(fs::exists(path("bad.png")));
}
