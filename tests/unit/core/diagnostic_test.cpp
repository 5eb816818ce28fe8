#include "glint/core/diagnostic.h"

#include <gtest/gtest.h>

#include "glint/core/source_manager.h"

namespace glint {
namespace {

TEST(Diagnostic, FormatsLikeACompiler) {
  SourceManager sm;
  std::string text;
  for (int i = 1; i < 12; ++i) text += "\n";
  text += "  material chrom\n";
  uint32_t f = sm.add("scenes/a.glint", text);
  Diagnostic d{Severity::error, FileLoc{f, 12, 12, 5}, "unknown material \"chrom\"",
               "did you mean \"chrome\"?"};
  EXPECT_EQ(format_diagnostic(d, sm),
            "scenes/a.glint:12:12: error: unknown material \"chrom\"\n"
            "   12 |   material chrom\n"
            "      |            ^~~~~\n"
            "hint: did you mean \"chrome\"?\n");
}

TEST(Diagnostic, IncludeChainNotes) {
  SourceManager sm;
  uint32_t main = sm.add("scenes/main.glint", "glint 1\n\ninclude \"lib.glint\"\n");
  uint32_t lib = sm.add("scenes/lib.glint", "glint 1\nfoo\n", FileLoc{main, 3, 1, 7});
  Diagnostic d{Severity::error, FileLoc{lib, 2, 1, 3}, "unknown key \"foo\" at top level", ""};
  EXPECT_EQ(format_diagnostic(d, sm),
            "scenes/lib.glint:2:1: error: unknown key \"foo\" at top level\n"
            "    2 | foo\n"
            "      | ^~~\n"
            "scenes/main.glint:3:1: note: included from here\n");
}

TEST(Diagnostic, TabsExpandAndCaretLinesUp) {
  SourceManager sm;
  uint32_t f = sm.add("t.glint", "\tfov\t45\n");
  Diagnostic d{Severity::error, FileLoc{f, 1, 6, 2}, "angle", ""};
  // Byte column 6 is "45": the tab before it expands to column 16.
  EXPECT_EQ(format_diagnostic(d, sm),
            "t.glint:1:6: error: angle\n"
            "    1 |         fov     45\n"
            "      |                 ^~\n");
}

TEST(Diagnostic, NonAsciiAndInvalidBytesKeepTheCaretInPlace) {
  SourceManager sm;
  uint32_t f = sm.add("u.glint", "\"\xC3\xA9\" \xFF x");
  Diagnostic d{Severity::error, FileLoc{f, 1, 8, 1}, "here", ""};
  EXPECT_EQ(format_diagnostic(d, sm),
            "u.glint:1:8: error: here\n"
            "    1 | \"\xC3\xA9\" \\xFF x\n"
            "      |          ^\n");
  // The caret under an escaped byte spans its escape.
  Diagnostic at_byte{Severity::error, FileLoc{f, 1, 6, 1}, "byte", ""};
  EXPECT_EQ(format_diagnostic(at_byte, sm),
            "u.glint:1:6: error: byte\n"
            "    1 | \"\xC3\xA9\" \\xFF x\n"
            "      |     ^~~~\n");
}

TEST(Diagnostic, EchoedLinesShowControlsAndInvalidUtf8Escaped) {
  SourceManager sm;
  // ESC, a C1 CSI (U+009B), a right-to-left override, a surrogate, a code point above
  // U+10FFFF and a 3-byte overlong: none reaches the terminal as it is.
  uint32_t f = sm.add("e.glint",
                      "a\x1b[31m \xC2\x9B \xE2\x80\xAE \xED\xA0\x80 \xF4\x90\x80\x80 "
                      "\xE0\x80\xAF z");
  Diagnostic d{Severity::error, FileLoc{f, 1, 1, 1}, "m", ""};
  EXPECT_EQ(format_diagnostic(d, sm),
            "e.glint:1:1: error: m\n"
            "    1 | a\\x1B[31m \\u{9B} \\u{202E} \\xED\\xA0\\x80 \\xF4\\x90\\x80\\x80 "
            "\\xE0\\x80\\xAF z\n"
            "      | ^\n");
}

TEST(Diagnostic, MessagesAndHintsAreEscaped) {
  SourceManager sm;
  Diagnostic d{Severity::error, kNoLoc, "unknown key \"a\x1b]0;pwned\x07\nb\xFF\"",
               "did you mean \"\xE2\x80\xAE\"?"};
  EXPECT_EQ(format_diagnostic(d, sm),
            "error: unknown key \"a\\x1B]0;pwned\\x07\\x0Ab\\xFF\"\n"
            "hint: did you mean \"\\u{202E}\"?\n");
}

TEST(Diagnostic, LongMessagesAreCutWithAnEllipsis) {
  Diagnostics diags;
  diags.error(kNoLoc, "unknown key \"" + std::string(1000000, 'k') + "\"", std::string(600, 'h'));
  diags.warning(kNoLoc, std::string(513, 'w'));
  diags.note(kNoLoc, std::string(512, 'n'));
  ASSERT_EQ(diags.items().size(), 3u);
  EXPECT_EQ(diags.items()[0].message, "unknown key \"" + std::string(499, 'k') + "\u2026");
  EXPECT_EQ(diags.items()[0].hint, std::string(512, 'h') + "\u2026");
  EXPECT_EQ(diags.items()[1].message, std::string(512, 'w') + "\u2026");
  EXPECT_EQ(diags.items()[2].message, std::string(512, 'n'));  // at the limit: kept whole
  // A cut never splits a character: a 2-byte é across byte 512 goes whole.
  diags.error(kNoLoc, std::string(511, 'a') + "\xC3\xA9" + "tail");
  EXPECT_EQ(diags.items()[3].message, std::string(511, 'a') + "\u2026");
}

TEST(Diagnostic, LongLinesAreCutAroundTheCaret) {
  SourceManager sm;
  uint32_t f = sm.add("l.glint", std::string(200, 'a') + "XY" + std::string(200, 'b'));
  Diagnostic d{Severity::error, FileLoc{f, 1, 201, 2}, "here", ""};
  EXPECT_EQ(format_diagnostic(d, sm),
            "l.glint:1:201: error: here\n"
            "    1 | ..." +
                std::string(40, 'a') + "XY" + std::string(58, 'b') +
                "...\n"
                "      | " +
                std::string(43, ' ') + "^~\n");
}

TEST(Diagnostic, NoLocationAndWarnings) {
  SourceManager sm;
  Diagnostic d{Severity::warning, kNoLoc, "something", "do this"};
  EXPECT_EQ(format_diagnostic(d, sm), "warning: something\nhint: do this\n");
}

TEST(Diagnostic, CapCountsButDropsAndPrintsTotal) {
  SourceManager sm;
  uint32_t f = sm.add("c.glint", "x\n");
  Diagnostics diags;
  for (size_t i = 0; i < Diagnostics::kMaxErrors + 5; ++i) {
    diags.error(FileLoc{f, 1, 1, 1}, "e");
    diags.note(FileLoc{f, 1, 1, 1}, "n");
  }
  EXPECT_EQ(diags.error_count(), Diagnostics::kMaxErrors + 5);
  EXPECT_TRUE(diags.at_cap());
  EXPECT_EQ(diags.items().size(), 2 * Diagnostics::kMaxErrors);
  std::string text = format_diagnostics(diags, sm);
  const std::string tail = "55 errors generated.\n";
  ASSERT_GE(text.size(), tail.size());
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
}

TEST(Diagnostic, AppendKeepsCounts) {
  Diagnostics a, b;
  a.error(kNoLoc, "a1");
  b.error(kNoLoc, "b1");
  b.note(kNoLoc, "b1 note");
  b.warning(kNoLoc, "w");
  a.append(b);
  EXPECT_EQ(a.error_count(), 2u);
  ASSERT_EQ(a.items().size(), 4u);
  EXPECT_EQ(a.items()[2].message, "b1 note");
  EXPECT_EQ(a.items()[2].severity, Severity::note);
}

TEST(ClosestMatch, FindsNearWordsOnly) {
  std::vector<std::string> words{"chrome", "plastic", "rubber"};
  EXPECT_EQ(closest_match("chrom", words), "chrome");
  EXPECT_EQ(closest_match("palstic", words), "plastic");  // transposition
  EXPECT_EQ(closest_match("xyz", words), "");
  EXPECT_EQ(closest_match("chrome", words), "");  // exact: nothing to suggest
  EXPECT_EQ(closest_match("", words), "");
  EXPECT_EQ(closest_match("difuse", {"diffuse", "specular"}), "diffuse");
  EXPECT_EQ(closest_match("fov", {"far", "near"}), "");  // 2 edits on 3 letters is too far
}

}  // namespace
}  // namespace glint
