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
            "    1 | \"\xC3\xA9\" ? x\n"
            "      |       ^\n");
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
