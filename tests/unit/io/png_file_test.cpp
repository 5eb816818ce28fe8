// glint's own PNG files (src/io/png_file.h, libpng directly) against OpenImageIO's: the encoder
// against OIIO's PNG writer (the module's encode) on the same blocks (the same chunks but OIIO's
// zero oFFs, the same compressed pixel bytes at every level and filter, the same pixels and
// string attributes when OIIO reads the two files back); the header reader against OIIO's
// (the module's read_info) on glint's files and on hand-made ones, including every kind it
// leaves to OIIO.
#include "io/png_file.h"

#include <gtest/gtest.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "glint/io/image_reader.h"
#include "io/oiio_module.h"

namespace fs = std::filesystem;

namespace glint::io {
namespace {

using Bytes = std::vector<unsigned char>;

const OiioModule& module() {
  std::string why;
  const OiioModule* m = oiio_module(why);
  if (m == nullptr) throw std::runtime_error(why);
  return *m;
}

struct Chunk {
  std::string type;
  Bytes body;
};

uint32_t be32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// The chunks of a PNG file, in order (the signature checked).
std::vector<Chunk> chunks(const Bytes& png) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_GE(png.size(), 8u);
  EXPECT_TRUE(std::equal(kSignature, kSignature + 8, png.begin()));
  std::vector<Chunk> out;
  size_t p = 8;
  while (p + 12 <= png.size()) {
    const uint32_t n = be32(&png[p]);
    Chunk c;
    c.type.assign(reinterpret_cast<const char*>(&png[p + 4]), 4);
    c.body.assign(png.begin() + long(p + 8), png.begin() + long(p + 8 + n));
    out.push_back(std::move(c));
    p += 12 + n;
  }
  EXPECT_EQ(p, png.size());
  return out;
}

std::vector<std::string> types_of(const std::vector<Chunk>& cs) {
  std::vector<std::string> t;
  for (const Chunk& c : cs) t.push_back(c.type);
  return t;
}

// All IDAT payloads joined: the zlib stream.
Bytes idat(const std::vector<Chunk>& cs) {
  Bytes z;
  for (const Chunk& c : cs) {
    if (c.type == "IDAT") z.insert(z.end(), c.body.begin(), c.body.end());
  }
  return z;
}

// A block with a gradient, noise-like detail and (RGBA) a varying alpha.
struct TestBlock {
  PixelBlock block;
  std::vector<uint8_t> u8;
  std::vector<uint16_t> u16;
};

TestBlock test_block(int channels, PixelType type) {
  TestBlock t;
  PixelBlock& b = t.block;
  b.width = 37;
  b.height = 23;
  b.channel_names = {"R", "G", "B"};
  if (channels == 4) {
    b.channel_names.push_back("A");
    b.alpha_channel = 3;
    // As io/image_writer.cpp passes it: OIIO would otherwise un-premultiply the samples.
    b.attributes.emplace_back("oiio:UnassociatedAlpha", "1");
  }
  b.file_type = b.data_type = type;
  const size_t n = size_t(b.width) * size_t(b.height) * size_t(channels);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t v = uint32_t(i * 2654435761u) >> 7;
    if (type == PixelType::uint8) t.u8.push_back(uint8_t(i % 3 == 0 ? i / 7 : v));
    if (type == PixelType::uint16) t.u16.push_back(uint16_t(i % 3 == 0 ? i * 97 : v));
  }
  b.data = type == PixelType::uint8 ? static_cast<const void*>(t.u8.data()) : t.u16.data();
  b.attributes.insert(b.attributes.begin(), {{"Software", "glint test"},
                                             {"glint:scene", "scenes/caf\xc3\xa9 \"one\".glint"},
                                             {"glint:params", "shininess=32 spot=1e-05"},
                                             {"oiio:ColorSpace", "sRGB - Display"}});
  return t;
}

class PngEncoderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::path(GLINT_BINARY_DIR) / "png_file_test" / std::to_string(::getpid());
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  std::string save(const std::string& name, const Bytes& bytes) {
    const fs::path p = m_dir / name;
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return p.string();
  }

  // Encodes `block` both ways and checks that the files agree; returns glint's.
  Bytes compare_with_oiio(const PixelBlock& block) {
    Bytes ours, theirs;
    EXPECT_EQ(encode_png(block, ours), "");
    EXPECT_EQ(module().encode("x.png", block, theirs), "");
    const std::vector<Chunk> a = chunks(ours);
    std::vector<Chunk> b = chunks(theirs);
    // OIIO adds an oFFs chunk of offset (0, 0), the default; glint leaves it out.
    std::erase_if(b, [](const Chunk& c) {
      return c.type == "oFFs" && c.body == Bytes{0, 0, 0, 0, 0, 0, 0, 0, 0};
    });
    EXPECT_EQ(types_of(a), types_of(b));
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
      if (a[i].type != "IDAT") {
        EXPECT_EQ(a[i].body, b[i].body) << a[i].type << " chunk " << i;
      }
    }
    EXPECT_EQ(idat(a), idat(b));  // OIIO may split IDAT differently; the stream is the same

    const std::string ours_path = save("ours.png", ours);
    const std::string theirs_path = save("theirs.png", theirs);
    const ImageFileInfo ia = read_image_info(ours_path);
    const ImageFileInfo ib = read_image_info(theirs_path);
    EXPECT_EQ(ia.width, ib.width);
    EXPECT_EQ(ia.height, ib.height);
    EXPECT_EQ(ia.channel_names, ib.channel_names);
    EXPECT_EQ(ia.type, ib.type);
    EXPECT_EQ(ia.metadata, ib.metadata);
    EXPECT_EQ(read_image(ours_path).pixels, read_image(theirs_path).pixels);
    return ours;
  }

  fs::path m_dir;
};

TEST_F(PngEncoderTest, EightAndSixteenBitRgbAndRgbaMatchOiiosWriter) {
  for (const PixelType type : {PixelType::uint8, PixelType::uint16}) {
    for (const int channels : {3, 4}) {
      SCOPED_TRACE(std::to_string(channels) + " channels, " + to_string(type));
      TestBlock t = test_block(channels, type);
      const Bytes png = compare_with_oiio(t.block);
      const std::vector<Chunk> cs = chunks(png);
      ASSERT_FALSE(cs.empty());
      const Chunk& ihdr = cs.front();
      ASSERT_EQ(ihdr.type, "IHDR");
      EXPECT_EQ(be32(&ihdr.body[0]), 37u);
      EXPECT_EQ(be32(&ihdr.body[4]), 23u);
      EXPECT_EQ(ihdr.body[8], type == PixelType::uint8 ? 8 : 16);  // bit depth
      EXPECT_EQ(ihdr.body[9], channels == 4 ? 6 : 2);              // RGBA, RGB
      // Pixel (0, 0)'s first sample read back: 16-bit samples are stored big-endian.
      const FloatImage back = read_image(save("back.png", png));
      const double expected = type == PixelType::uint8 ? t.u8[0] / 255.0 : t.u16[0] / 65535.0;
      EXPECT_NEAR(back.pixels[0], expected, 1e-7);
      EXPECT_EQ(std::lround(back.pixels[7] * (type == PixelType::uint8 ? 255.0 : 65535.0)),
                type == PixelType::uint8 ? long(t.u8[7]) : long(t.u16[7]));
    }
  }
}

TEST_F(PngEncoderTest, EveryLevelAndTheUpFilterGiveOiiosBytes) {
  TestBlock t = test_block(3, PixelType::uint8);
  for (const int level : {0, 1, 6, 9}) {
    for (const int filter : {-1, 0x20}) {
      SCOPED_TRACE("level " + std::to_string(level) + " filter " + std::to_string(filter));
      t.block.png_level = level;
      t.block.png_filter = filter;
      compare_with_oiio(t.block);
    }
  }
}

TEST_F(PngEncoderTest, ColourSpaceNamesOiioMarksGetTheSameChunks) {
  TestBlock t = test_block(3, PixelType::uint8);
  for (const std::string name :
       {"sRGB", "srgb", "Linear", "ACEScg", "sRGB - Display", "Gamma 2.2 Rec.709 - Texture",
        "gamma1.8", "Gamma", "GammaCorrected", "Gamma 99", "Gamma 0.5"}) {
    SCOPED_TRACE(name);
    t.block.attributes[3].second = name;
    const std::vector<std::string> types = types_of(chunks(compare_with_oiio(t.block)));
    const bool srgb = name == "sRGB" || name == "srgb";
    const bool linear = name == "Linear" || strncasecmp(name.c_str(), "gamma", 5) == 0;
    EXPECT_EQ(std::count(types.begin(), types.end(), "sRGB"), srgb ? 1 : 0);
    EXPECT_EQ(std::count(types.begin(), types.end(), "cHRM"), srgb ? 1 : 0);
    EXPECT_EQ(std::count(types.begin(), types.end(), "gAMA"), srgb || linear ? 1 : 0);
  }
}

TEST_F(PngEncoderTest, TextChunksHoldTheAttributesInOrder) {
  TestBlock t = test_block(3, PixelType::uint8);
  std::vector<std::string> text;
  for (const Chunk& c : chunks(compare_with_oiio(t.block))) {
    if (c.type == "tEXt") text.emplace_back(c.body.begin(), c.body.end());
  }
  using namespace std::string_literals;
  EXPECT_EQ(text,
            (std::vector<std::string>{
                "Software\0glint test"s, "glint:scene\0scenes/caf\xc3\xa9 \"one\".glint"s,
                "glint:params\0shininess=32 spot=1e-05"s, "oiio:ColorSpace\0sRGB - Display"s}));
}

// A PNG file from its chunks (CRCs computed), for the reader's cases.
Bytes chunk(const std::string& type, const Bytes& body) {
  const size_t n = body.size();
  Bytes c(12 + n);
  for (size_t i = 0; i < 4; ++i) {
    c[i] = uint8_t(n >> (24 - 8 * i));
    c[4 + i] = uint8_t(type[i]);
  }
  std::copy(body.begin(), body.end(), c.begin() + 8);
  const uLong crc = crc32(0, c.data() + 4, uInt(4 + n));
  for (size_t i = 0; i < 4; ++i) c[8 + n + i] = uint8_t(crc >> (24 - 8 * i));
  return c;
}

Bytes text_body(const std::string& key, const std::string& value) {
  Bytes b(key.begin(), key.end());
  b.push_back(0);
  b.insert(b.end(), value.begin(), value.end());
  return b;
}

Bytes be(uint32_t v) {
  return {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)};
}

// A 4x2 PNG of `colour_type` (2 RGB, 6 RGBA, 0 grey, 3 palette) at `depth`, with `extra`
// chunks before the pixels and `late` after them.
Bytes hand_png(int colour_type, int depth, const Bytes& extra, const Bytes& late = {}) {
  const int channels = colour_type == 2 ? 3 : colour_type == 6 ? 4 : 1;
  const size_t row = 1 + size_t(4 * channels * depth / 8);
  Bytes raw(row * 2, 7);
  raw[0] = raw[row] = 0;  // filter none
  Bytes z(compressBound(uLong(raw.size())));
  uLongf n = uLongf(z.size());
  compress(z.data(), &n, raw.data(), uLong(raw.size()));
  z.resize(n);
  Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Bytes ihdr = be(4);
  for (uint8_t v : be(2)) ihdr.push_back(v);
  for (uint8_t v : {uint8_t(depth), uint8_t(colour_type), uint8_t(0), uint8_t(0), uint8_t(0)}) {
    ihdr.push_back(v);
  }
  for (const Bytes& part : {chunk("IHDR", ihdr), extra})
    png.insert(png.end(), part.begin(), part.end());
  if (colour_type == 3) {
    const Bytes plte = chunk("PLTE", Bytes{7, 7, 7, 1, 2, 3});
    png.insert(png.end(), plte.begin(), plte.end());
  }
  for (const Bytes& part : {chunk("IDAT", z), late, chunk("IEND", {})}) {
    png.insert(png.end(), part.begin(), part.end());
  }
  return png;
}

Bytes join(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

class PngReaderTest : public PngEncoderTest {
 protected:
  // OIIO's header of the file (the module, no unpacking), as read_png_info reports it.
  ImageFileInfo oiio_info(const std::string& path) {
    ImageFileInfo info;
    std::string why;
    EXPECT_TRUE(module().read_info(path, info, why)) << why;
    return info;
  }

  void expect_same_as_oiio(const std::string& name, const Bytes& png) {
    SCOPED_TRACE(name);
    const std::string path = save(name, png);
    const std::optional<ImageFileInfo> ours = read_png_info(path);
    ASSERT_TRUE(ours.has_value());
    const ImageFileInfo theirs = oiio_info(path);
    EXPECT_EQ(ours->width, theirs.width);
    EXPECT_EQ(ours->height, theirs.height);
    EXPECT_EQ(ours->channel_names, theirs.channel_names);
    EXPECT_EQ(ours->type, theirs.type);
    EXPECT_EQ(ours->metadata, theirs.metadata);
  }

  // A file the reader leaves to OIIO; read_image_info still answers (when OIIO can), through
  // the module. (What OIIO says of files it cannot read is image_reader_test's; OIIO keeps that
  // message in its thread-local storage, which the ASan stage's LeakSanitizer cannot scan.)
  void expect_left_to_oiio(const std::string& name, const Bytes& png, bool oiio_reads = true) {
    SCOPED_TRACE(name);
    const std::string path = save(name, png);
    EXPECT_FALSE(read_png_info(path).has_value());
    if (!oiio_reads) return;
    const ImageFileInfo theirs = oiio_info(path);
    const ImageFileInfo info = read_image_info(path);
    EXPECT_EQ(info.channel_names, theirs.channel_names);
    EXPECT_EQ(info.width, 4);
  }
};

TEST_F(PngReaderTest, GlintsFilesReadAsOiioReadsThem) {
  for (const PixelType type : {PixelType::uint8, PixelType::uint16}) {
    for (const int channels : {3, 4}) {
      for (const char* colour : {"sRGB - Display", "sRGB", "Linear", "ACEScg"}) {
        TestBlock t = test_block(channels, type);
        t.block.attributes[3].second = colour;
        Bytes png;
        ASSERT_EQ(encode_png(t.block, png), "");
        expect_same_as_oiio(std::to_string(channels) + to_string(type) + colour + ".png", png);
      }
    }
  }
}

TEST_F(PngReaderTest, TextRulesAreOiios) {
  // No colour-space text: OIIO's default; a repeated key: the last value, in the first place;
  // text after the pixels: not read; an empty value.
  expect_same_as_oiio("plain.png", hand_png(2, 8, {}));
  expect_same_as_oiio("repeat.png", hand_png(2, 8,
                                             join({chunk("tEXt", text_body("a key", "one")),
                                                   chunk("tEXt", text_body("glint:input_hash", "")),
                                                   chunk("tEXt", text_body("a key", "two"))}),
                                             chunk("tEXt", text_body("late", "after the pixels"))));
  expect_same_as_oiio("linear.png", hand_png(6, 16, chunk("gAMA", be(100000))));
  expect_same_as_oiio("srgb.png",
                      hand_png(2, 8, join({chunk("gAMA", be(45455)), chunk("sRGB", Bytes{0})})));
  // Compressed text (an empty one and "hello") reads as OIIO reads it too.
  const Bytes hello = {0x78, 0x9c, 0xcb, 0x48, 0xcd, 0xc9, 0xc9,
                       0x07, 0x00, 0x06, 0x2c, 0x02, 0x15};
  expect_same_as_oiio(
      "ztxt.png",
      hand_png(2, 8,
               join({chunk("zTXt", join({text_body("k", ""), {0}, {0x78, 0x9c, 3, 0, 0, 0, 0, 1}})),
                     chunk("zTXt", join({text_body("z", ""), {0}, hello}))})));
  expect_same_as_oiio("colour_text.png",
                      hand_png(2, 8,
                               join({chunk("gAMA", be(100000)),
                                     chunk("tEXt", text_body("oiio:ColorSpace", "X"))})));
  // What glint reads back through read_image_info: glint:colorspace replaces OIIO's name.
  const std::string path =
      save("named.png", hand_png(2, 8,
                                 join({chunk("tEXt", text_body("glint:colorspace", "ACEScg")),
                                       chunk("tEXt", text_body("glint:input_hash", "ab"))})));
  const ImageFileInfo info = read_image_info(path);
  EXPECT_EQ(info.metadata,
            (std::vector<std::pair<std::string, std::string>>{{"glint:colorspace", "ACEScg"},
                                                              {"glint:input_hash", "ab"},
                                                              {"oiio:ColorSpace", "ACEScg"}}));
}

TEST_F(PngReaderTest, WhatOiioInterpretsIsLeftToOiio) {
  expect_left_to_oiio("grey.png", hand_png(0, 8, {}));
  expect_left_to_oiio("palette.png", hand_png(3, 8, {}));
  expect_left_to_oiio("gamma22.png", hand_png(2, 8, chunk("gAMA", be(45455))));
  expect_left_to_oiio("trns.png", hand_png(2, 8, chunk("tRNS", Bytes{0, 7, 0, 7, 0, 7})));
  expect_left_to_oiio("time.png", hand_png(2, 8, chunk("tIME", Bytes{7, 234, 12, 15, 1, 2, 3})));
  expect_left_to_oiio("phys.png", hand_png(2, 8, chunk("pHYs", join({be(2835), be(2835), {1}}))));
  expect_left_to_oiio("description.png",
                      hand_png(2, 8, chunk("tEXt", text_body("Description", "renamed by OIIO"))));
  expect_left_to_oiio("title.png", hand_png(2, 8, chunk("tEXt", text_body("title", "renamed"))));
  expect_left_to_oiio(
      "gamma_text.png",
      hand_png(2, 8,
               join({chunk("gAMA", be(100000)), chunk("tEXt", text_body("oiio:gamma", "2"))})));
  expect_left_to_oiio(
      "case.png",
      hand_png(2, 8,
               join({chunk("tEXt", text_body("Key", "a")), chunk("tEXt", text_body("key", "b"))})));
  // Damage: a bad CRC in an ancillary chunk (libpng warns), a file cut short, not a PNG.
  Bytes bad_crc = hand_png(2, 8, chunk("tEXt", text_body("k", "v")));
  bad_crc[8 + 25 + 12] ^= 1;  // inside the tEXt body, after IHDR's 25 bytes
  expect_left_to_oiio("bad_crc.png", bad_crc);
  const Bytes whole = hand_png(2, 8, {});
  expect_left_to_oiio("short.png", Bytes(whole.begin(), whole.begin() + 20), false);
  expect_left_to_oiio("not.png", Bytes{'G', 'I', 'F', '8', '9', 'a', 0, 0, 0, 0}, false);
  EXPECT_FALSE(read_png_info((m_dir / "missing.png").string()).has_value());
  // A FIFO or a folder is not opened for reading (a FIFO would block), just declined.
  ASSERT_EQ(::mkfifo((m_dir / "fifo.png").c_str(), 0600), 0);
  EXPECT_FALSE(read_png_info((m_dir / "fifo.png").string()).has_value());
  fs::create_directory(m_dir / "dir.png");
  EXPECT_FALSE(read_png_info((m_dir / "dir.png").string()).has_value());
}

TEST(PngEncoder, WhatPngCannotStoreIsRefused) {
  TestBlock t = test_block(3, PixelType::uint8);
  Bytes out{1, 2, 3};
  PixelBlock two = t.block;
  two.channel_names = {"R", "G"};
  EXPECT_EQ(encode_png(two, out), "PNG stores RGB or RGBA only");
  PixelBlock floats = t.block;
  floats.file_type = floats.data_type = PixelType::float32;
  EXPECT_EQ(encode_png(floats, out), "PNG stores 8- or 16-bit integers only");
  PixelBlock mixed = t.block;
  mixed.file_type = PixelType::uint16;  // data still uint8
  EXPECT_EQ(encode_png(mixed, out), "PNG stores 8- or 16-bit integers only");
}

// libpng's own errors come back as the reason, and nothing is left in `bytes`.
TEST(PngEncoder, ALibpngErrorIsTheReasonAndLeavesNoBytes) {
  TestBlock t = test_block(3, PixelType::uint8);
  t.block.attributes = {{"   ", "a keyword of spaces only"}};
  Bytes out{1, 2, 3};
  EXPECT_EQ(encode_png(t.block, out), "PNG write error: tEXt: invalid keyword");
  EXPECT_TRUE(out.empty());
  t.block.attributes = {};
  t.block.png_level = 10;
  EXPECT_NE(encode_png(t.block, out), "");  // zlib refuses the level
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace glint::io
