// glint format: the canonical layout of every value kind, comments and blank lines where they
// were, idempotence and meaning (the same syntax tree, the same built scene) over every scene
// of examples/ and tests/spec/.
#include "glint/parse/format.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"
#include "glint/scene/build.h"

namespace glint::parse {
namespace {

namespace fs = std::filesystem;

// format_source of `text`; the diagnostics when it fails.
std::string format_text(const std::string& text, const std::string& name = "t.glint") {
  SourceManager sm;
  Diagnostics diags;
  const uint32_t f = sm.add(name, text);
  std::optional<std::string> out = format_source(f, sm, diags);
  if (!out) return "FAILED\n" + format_diagnostics(diags, sm);
  return *out;
}

TEST(Format, OneEntryPerLineTwoSpacesPerLevel) {
  EXPECT_EQ(
      format_text("glint 1\n"
                  "image { size 800 600  samples 4  background [0.05 0.05 0.08] }\n"
                  "object o { icosphere 3 material { diffuse 1 back { diffuse [1 0 0] } } }\n"),
      "glint 1\n"
      "image {\n"
      "  size 800 600\n"
      "  samples 4\n"
      "  background [0.05 0.05 0.08]\n"
      "}\n"
      "object o {\n"
      "  icosphere 3\n"
      "  material {\n"
      "    diffuse 1\n"
      "    back {\n"
      "      diffuse [1 0 0]\n"
      "    }\n"
      "  }\n"
      "}\n");
}

TEST(Format, EveryValueKind) {
  EXPECT_EQ(format_text("glint 1\n"
                        "param  a=2\n"
                        "param b = [ 1.50  -0.0 1e3  2.5e-7 ]\n"
                        "param c = \"say \\\"hi\\\"\\t\\\\ \\n\"\n"
                        "param d = 1.0\n"
                        "param e = 123456789012345678901234\n"
                        "light k spot { position [0 $a (1 + $a)] cutoff 45.0deg exponent 2^$a "
                        "direction [0 -1 0] }\n"
                        "object o { cube 1 rotate ($a*30)deg [0 1 0] rotate 0.50rad [1 0 0] "
                        "lights [k \"k\"] material{diffuse 0.5} }\n"
                        "repeat  i  0 .. $a-1 { object r { cube 1 } }\n"
                        "object n { cube 1 material { back {} } }\n"),
            "glint 1\n"
            "param a = 2\n"
            "param b = [1.5 -0.0 1000.0 2.5e-07]\n"
            "param c = \"say \\\"hi\\\"\\t\\\\ \\n\"\n"
            "param d = 1.0\n"
            "param e = 123456789012345685803008\n"
            "light k spot {\n"
            "  position [0 $a (1 + $a)]\n"
            "  cutoff 45deg\n"
            "  exponent 2^$a\n"
            "  direction [0 -1 0]\n"
            "}\n"
            "object o {\n"
            "  cube 1\n"
            "  rotate ($a*30)deg [0 1 0]\n"
            "  rotate 0.5rad [1 0 0]\n"
            "  lights [k \"k\"]\n"
            "  material {\n"
            "    diffuse 0.5\n"
            "  }\n"
            "}\n"
            "repeat i 0..$a-1 {\n"
            "  object r {\n"
            "    cube 1\n"
            "  }\n"
            "}\n"
            "object n {\n"
            "  cube 1\n"
            "  material {\n"
            "    back {}\n"
            "  }\n"
            "}\n");
}

TEST(Format, NumbersReadBackToTheSameDouble) {
  for (double x : {0.1, 1.0 / 3.0, 2.5e-300, 1.7976931348623157e308, -123.456, 6.02214076e23}) {
    const std::string text = number_text(x, false);
    SourceManager sm;
    Diagnostics diags;
    const uint32_t f = sm.add("n", "x=" + text);
    std::optional<ast::Value> v = parse_value(f, 2, sm, diags);
    ASSERT_TRUE(v) << text;
    EXPECT_EQ(v->number, x) << text;
    EXPECT_FALSE(v->is_integer) << text;
  }
  // An integer too large for a double's 53 bits: its exact value, which reads back the same.
  EXPECT_EQ(number_text(123456789012345678901234.0, true), "123456789012345685803008");
  EXPECT_EQ(123456789012345685803008.0, 123456789012345678901234.0);
  EXPECT_EQ(number_text(42, true), "42");
  EXPECT_EQ(number_text(42, false), "42.0");
  EXPECT_EQ(number_text(30, false, ast::Unit::deg), "30deg");
  EXPECT_EQ(number_text(1e21, false), "1e+21");
}

TEST(Format, CommentsStayOnTheirLineOrAtTheEndOfTheirLine) {
  EXPECT_EQ(format_text("// header\n"
                        "glint 1   // version\n"
                        "/* block\n"
                        "   comment */\n"
                        "image { // the image\n"
                        "    size 8 6  // small\n"
                        "  // before samples\n"
                        "samples 4 /* a */ /* b */\n"
                        "  // last in block\n"
                        "} // image done\n"
                        "object o { cube 1 // cube\n"
                        "  scale /* inside */ 2 }\n"
                        "// trailing file comment\n"),
            "// header\n"
            "glint 1 // version\n"
            "/* block\n"
            "   comment */\n"
            "image { // the image\n"
            "  size 8 6 // small\n"
            "  // before samples\n"
            "  samples 4 /* a */ /* b */\n"
            "  // last in block\n"
            "} // image done\n"
            "object o {\n"
            "  cube 1 // cube\n"
            "  /* inside */\n"
            "  scale 2\n"
            "}\n"
            "// trailing file comment\n");
}

TEST(Format, AnEmptyBlockIsOneLineUnlessACommentIsInside) {
  EXPECT_EQ(format_text("glint 1\n// about the lines\nlines {\n}\nobject o { cube 1  material { "
                        "back { // none yet\n } } }\n"),
            "glint 1\n"
            "// about the lines\n"
            "lines {}\n"
            "object o {\n"
            "  cube 1\n"
            "  material {\n"
            "    back { // none yet\n"
            "    }\n"
            "  }\n"
            "}\n");
}

TEST(Format, AtMostOneBlankLineBetweenEntriesNoneInsideBlockEdges) {
  EXPECT_EQ(format_text("glint 1\n\n\n"
                        "param a = 1\n"
                        "param b = 2\n"
                        "\n  \t\n"
                        "// about o\n"
                        "\n"
                        "object o {\n\n"
                        "  cube $a\n\n\n"
                        "  scale $b\n\n"
                        "}\n\n\n"),
            "glint 1\n\n"
            "param a = 1\n"
            "param b = 2\n\n"
            "// about o\n\n"
            "object o {\n"
            "  cube $a\n\n"
            "  scale $b\n"
            "}\n");
}

TEST(Format, IncludesStayIncludeLines) {
  EXPECT_EQ(format_text("glint 1\ninclude   \"no/such/file.glint\"  object o { cube 1 }\n"),
            "glint 1\n"
            "include \"no/such/file.glint\"\n"
            "object o {\n"
            "  cube 1\n"
            "}\n");
}

TEST(Format, SyntaxErrorsAreReportedNotFormatted) {
  EXPECT_EQ(format_text("glint 1\nobject o { cube 1 \n"),
            "FAILED\n"
            "t.glint:2:10: error: unterminated object block: missing '}'\n"
            "    2 | object o { cube 1 \n"
            "      |          ^\n"
            "hint: the block opened here is not closed before the end of the file\n");
}

TEST(Format, RepeatRangeAfterANonIntegerKeepsItsSpaces) {
  // `1.5..2` would not lex; a non-integer bound is a builder error, but still formats.
  EXPECT_EQ(format_text("glint 1\nrepeat i 1.5 .. 2 { object o { cube 1 } }\n"),
            "glint 1\n"
            "repeat i 1.5 .. 2 {\n"
            "  object o {\n"
            "    cube 1\n"
            "  }\n"
            "}\n");
}

TEST(Format, AnUnclosedExpressionKeepsTheLineBreakThatEndsIt) {
  // `(64 + 1` runs to the end of its line (the builder reports it): joining `48` onto that
  // line would make it part of the expression.
  const std::string once =
      format_text("glint 1\nimage { size (64 + 1\n 48 }\nambient [(1 + 2\n3 4]\n");
  EXPECT_EQ(once,
            "glint 1\n"
            "image {\n"
            "  size (64 + 1\n"
            "    48\n"
            "}\n"
            "ambient [(1 + 2\n"
            "3 4]\n");
  EXPECT_EQ(format_text(once), once);
}

TEST(Lexer, CollectsCommentsWithoutChangingTheTokens) {
  SourceManager sm;
  const uint32_t f = sm.add("t", "glint 1 // v  \n/* a\n b */ image { }\n");
  Diagnostics d1, d2;
  std::vector<Comment> comments;
  const std::vector<Token> plain = lex(f, sm, d1);
  const std::vector<Token> with = lex(f, sm, d2, 0, &comments);
  ASSERT_EQ(plain.size(), with.size());
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].kind, with[i].kind);
    EXPECT_EQ(plain[i].loc.line, with[i].loc.line);
    EXPECT_EQ(plain[i].loc.column, with[i].loc.column);
  }
  ASSERT_EQ(comments.size(), 2u);
  EXPECT_EQ(comments[0].text, "// v");
  EXPECT_TRUE(comments[0].after_code);
  EXPECT_EQ(comments[0].loc.line, 1u);
  EXPECT_EQ(comments[0].loc.column, 9u);
  EXPECT_EQ(comments[0].loc.length, 4u);
  EXPECT_EQ(comments[1].text, "/* a\n b */");
  EXPECT_FALSE(comments[1].after_code);
  EXPECT_EQ(comments[1].loc.line, 2u);
  EXPECT_EQ(comments[1].end_line, 3u);
}

// --- Over every scene of examples/ and tests/spec/ ---

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> out;
  for (const char* dir : {"examples", "tests/spec"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(GLINT_SOURCE_DIR) / dir)) {
      if (e.path().extension() == ".glint") out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The two values mean the same: locations and spellings aside.
void expect_same(const ast::Value& a, const ast::Value& b, const std::string& where) {
  ASSERT_EQ(a.kind, b.kind) << where;
  EXPECT_EQ(a.unit, b.unit) << where;
  if (a.kind == ast::ValueKind::number) {
    EXPECT_EQ(a.number, b.number) << where;
    EXPECT_EQ(a.is_integer, b.is_integer) << where;
  } else {
    EXPECT_EQ(a.text, b.text) << where;
  }
  ASSERT_EQ(a.elements.size(), b.elements.size()) << where;
  for (size_t i = 0; i < a.elements.size(); ++i) expect_same(a.elements[i], b.elements[i], where);
}

void expect_same(const ast::Block& a, const ast::Block& b, const std::string& where) {
  ASSERT_EQ(a.entries.size(), b.entries.size()) << where;
  for (size_t i = 0; i < a.entries.size(); ++i) {
    const ast::Entry& x = a.entries[i];
    const ast::Entry& y = b.entries[i];
    const std::string at = where + " / " + x.key;
    ASSERT_EQ(x.key, y.key) << at;
    ASSERT_EQ(x.values.size(), y.values.size()) << at;
    for (size_t j = 0; j < x.values.size(); ++j) expect_same(x.values[j], y.values[j], at);
    ASSERT_EQ(bool(x.block), bool(y.block)) << at;
    if (x.block) expect_same(*x.block, *y.block, at);
  }
}

TEST(Format, EveryExampleAndSpecSceneIsIdempotentAndMeansTheSame) {
  const std::vector<fs::path> files = corpus();
  ASSERT_GE(files.size(), 40u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    const std::string original = slurp(path);
    const std::string once = format_text(original, path.string());
    ASSERT_NE(once.substr(0, 6), "FAILED") << once;
    EXPECT_EQ(format_text(once, path.string()), once);
    // The same document, includes expanded (the formatted text stands where the file is),
    // and both build without errors.
    SourceManager sm;
    Diagnostics diags;
    const ast::Document a = parse_document(sm.add(path.string(), original), sm, diags);
    const ast::Document b = parse_document(sm.add(path.string(), once), sm, diags);
    ASSERT_FALSE(diags.has_errors()) << format_diagnostics(diags, sm);
    expect_same(a.root, b.root, path.filename().string());
    // A file only included by others may use parameters it does not define.
    if (path.parent_path().filename() == "include") continue;
    EXPECT_TRUE(scene::build(a, {}, sm, diags).has_value()) << format_diagnostics(diags, sm);
    EXPECT_TRUE(scene::build(b, {}, sm, diags).has_value()) << format_diagnostics(diags, sm);
  }
}

}  // namespace
}  // namespace glint::parse
