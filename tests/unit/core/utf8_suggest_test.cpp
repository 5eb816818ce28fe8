// The one UTF-8 decoder and the one "did you mean" heuristic of core.
#include <gtest/gtest.h>

#include "glint/core/diagnostic.h"
#include "glint/core/utf8.h"

namespace glint {
namespace {

TEST(Utf8, DecodesEachLength) {
  char32_t cp = 0;
  EXPECT_EQ(decode_utf8("a", 0, cp), 1u);
  EXPECT_EQ(cp, U'a');
  EXPECT_EQ(decode_utf8("\xC3\xA9", 0, cp), 2u);  // é
  EXPECT_EQ(cp, U'\u00E9');
  EXPECT_EQ(decode_utf8("\xE2\x82\xAC", 0, cp), 3u);  // €
  EXPECT_EQ(cp, U'\u20AC');
  EXPECT_EQ(decode_utf8("\xF0\x9F\x98\x80", 0, cp), 4u);  // 😀
  EXPECT_EQ(cp, U'\U0001F600');
}

TEST(Utf8, RejectsWhatIsNotUtf8) {
  EXPECT_EQ(utf8_length("\x80", 0), 0u);              // stray continuation byte
  EXPECT_EQ(utf8_length("\xC3", 0), 0u);              // truncated
  EXPECT_EQ(utf8_length("\xC0\xAF", 0), 0u);          // 2-byte overlong
  EXPECT_EQ(utf8_length("\xE0\x80\xAF", 0), 0u);      // 3-byte overlong
  EXPECT_EQ(utf8_length("\xF0\x80\x80\xAF", 0), 0u);  // 4-byte overlong
  EXPECT_EQ(utf8_length("\xED\xA0\x80", 0), 0u);      // surrogate U+D800
  EXPECT_EQ(utf8_length("\xF4\x90\x80\x80", 0), 0u);  // U+110000
  EXPECT_EQ(utf8_length("\xFF", 0), 0u);
}

TEST(Utf8, ValidUtf8ReplacesEachRejectedByte) {
  EXPECT_EQ(valid_utf8("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(valid_utf8(std::string_view("a\0b", 3)), std::string("a\0b", 3));
  EXPECT_EQ(valid_utf8("a\x80z"), "a\xEF\xBF\xBDz");
  EXPECT_EQ(valid_utf8("\xE2\x82z"), "\xEF\xBF\xBD\xEF\xBF\xBDz");  // truncated: one per byte
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
  EXPECT_EQ(valid_utf8("\xFF\xC3\xA9"), "\xEF\xBF\xBD\xC3\xA9");
}

TEST(Suggest, ClosestWithinOneEditPerThreeCharacters) {
  const std::vector<std::string> words{"phong", "blinn_phong", "gouraud"};
  EXPECT_EQ(suggest("phonk", words), "phong");
  EXPECT_EQ(suggest("gourad", words), "gouraud");
  EXPECT_EQ(suggest("zzzzzz", words), "");
  EXPECT_EQ(suggest("phong", words), "");  // exact: nothing to suggest
}

TEST(Suggest, IgnoresCaseAndFindsContainedWords) {
  EXPECT_EQ(suggest("Phong", {"phong", "flat"}), "phong");
  EXPECT_EQ(suggest("aces", {"Standard", "ACES 1.0 - SDR Video", "Raw"}), "ACES 1.0 - SDR Video");
  EXPECT_EQ(suggest("on", {"none"}), "");  // too short to count as contained
}

// The names the colour pipeline suggests from (its own heuristic is to move here).
TEST(Suggest, ColourNames) {
  const std::vector<std::string> displays{"sRGB", "Display P3"};
  const std::vector<std::string> views{"Standard", "ACES 1.0 - SDR Video", "Raw"};
  const std::vector<std::string> spaces{"ACEScg", "sRGB - Texture", "Linear Rec.709 (sRGB)"};
  EXPECT_EQ(suggest("sRBG", displays), "sRGB");
  EXPECT_EQ(suggest("Standart", views), "Standard");
  EXPECT_EQ(suggest("ACEScgg", spaces), "ACEScg");
  EXPECT_EQ(suggest("zzzzzzzzzzzz", spaces), "");
}

}  // namespace
}  // namespace glint
