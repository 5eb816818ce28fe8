// The one JSON string escaper (nlohmann's serializer behind glint's UTF-8 decoder): exact
// text for quotes, backslashes, control characters, valid and invalid UTF-8.
#include "glint/batch/json_text.h"

#include <gtest/gtest.h>

#include "glint/batch/batch_run.h"

namespace glint::batch {
namespace {

TEST(JsonString, QuotesAndEscapes) {
  EXPECT_EQ(json_string(""), "\"\"");
  EXPECT_EQ(json_string("out/a,0.png"), "\"out/a,0.png\"");
  EXPECT_EQ(json_string("a \"b\" c\\d"), "\"a \\\"b\\\" c\\\\d\"");
}

TEST(JsonString, ControlCharacters) {
  EXPECT_EQ(json_string("\n\r\t\b\f"), "\"\\n\\r\\t\\b\\f\"");
  EXPECT_EQ(json_string(std::string_view("\x00\x01\x1b\x1f", 4)),
            "\"\\u0000\\u0001\\u001b\\u001f\"");
  EXPECT_EQ(json_string("\x7f "), "\"\x7f \"");  // DEL is not a JSON control character
}

TEST(JsonString, ValidUtf8PassesThrough) {
  EXPECT_EQ(json_string("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"),
            "\"caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\"");
}

// Each byte the decoder rejects is one U+FFFD, as diagnostics show each as one \xHH.
TEST(JsonString, InvalidUtf8BecomesReplacementCharacters) {
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(json_string("a\x80z"), "\"a" + r + "z\"");                      // stray continuation
  EXPECT_EQ(json_string("\xE2\x82z"), "\"" + r + r + "z\"");                // truncated
  EXPECT_EQ(json_string("\xC0\xAF"), "\"" + r + r + "\"");                  // overlong
  EXPECT_EQ(json_string("\xED\xA0\x80"), "\"" + r + r + r + "\"");          // surrogate
  EXPECT_EQ(json_string("\xF4\x90\x80\x80"), "\"" + r + r + r + r + "\"");  // above U+10FFFF
  EXPECT_EQ(json_string("\xFF\xC3\xA9"), "\"" + r + "\xC3\xA9\"");          // resyncs at once
}

TEST(JsonText, RepairsStringsAndKeysAtEveryDepth) {
  nlohmann::ordered_json doc;
  doc["k\xFF"] = nlohmann::ordered_json::array({"v\x80", 1, nullptr});
  doc["nested"] = {{"s", "tab\there"}};
  EXPECT_EQ(json_text(doc),
            "{\"k\xEF\xBF\xBD\":[\"v\xEF\xBF\xBD\",1,null],\"nested\":{\"s\":\"tab\\there\"}}");
  EXPECT_EQ(json_text(doc["nested"], 2), "{\n  \"s\": \"tab\\there\"\n}");
}

// A scene path that is not UTF-8 (any bytes make a Linux file name) is reported, not thrown.
TEST(JsonText, ReportOfAPathThatIsNotUtf8) {
  ReportEntry e{"sc\xE9ne.glint", "failed", {}, {}, 0.25, 0, "x"};
  const std::string report = report_json({e});
  EXPECT_NE(report.find("\"scene\": \"sc\xEF\xBF\xBDne.glint\",\n"), std::string::npos) << report;
}

}  // namespace
}  // namespace glint::batch
