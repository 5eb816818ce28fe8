#include "glint/parse/lexer.h"

#include <gtest/gtest.h>

namespace glint::parse {
namespace {

struct Lexed {
  SourceManager sm;
  Diagnostics diags;
  std::vector<Token> tokens;
  uint32_t file = 0;
  std::string errors() const { return format_diagnostics(diags, sm); }
};

std::unique_ptr<Lexed> lex_text(const std::string& text) {
  auto l = std::make_unique<Lexed>();
  l->file = l->sm.add("t.glint", text);
  l->tokens = lex(l->file, l->sm, l->diags);
  return l;
}

TEST(Lexer, Numbers) {
  auto l = lex_text("42 -1.5e3 +2 .5 3. 1E-2 0");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  ASSERT_EQ(l->tokens.size(), 8u);
  double expected[] = {42, -1500, 2, 0.5, 3, 0.01, 0};
  bool integer[] = {true, false, true, false, false, false, true};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(l->tokens[size_t(i)].kind, TokenKind::number);
    EXPECT_DOUBLE_EQ(l->tokens[size_t(i)].number, expected[i]) << i;
    EXPECT_EQ(l->tokens[size_t(i)].is_integer, integer[i]) << i;
  }
  EXPECT_EQ(l->tokens[1].text, "-1.5e3");
  EXPECT_EQ(l->tokens.back().kind, TokenKind::eof);
}

TEST(Lexer, AngleUnits) {
  auto l = lex_text("45deg 0.7rad -90deg");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  EXPECT_EQ(l->tokens[0].unit, ast::Unit::deg);
  EXPECT_DOUBLE_EQ(l->tokens[0].number, 45.0);
  EXPECT_FALSE(l->tokens[0].is_integer);
  EXPECT_EQ(l->tokens[1].unit, ast::Unit::rad);
  EXPECT_DOUBLE_EQ(l->tokens[1].number, 0.7);
  EXPECT_DOUBLE_EQ(l->tokens[2].number, -90.0);
  EXPECT_EQ(l->tokens[2].loc.length, 6u);
}

TEST(Lexer, BadNumbersAndUnits) {
  auto l = lex_text("45cm 1.2.3 2e 1e999 - x");
  EXPECT_EQ(l->errors(),
            "t.glint:1:3: error: unknown unit \"cm\"\n"
            "    1 | 45cm 1.2.3 2e 1e999 - x\n"
            "      |   ^~\n"
            "hint: the only units are angles: deg and rad (e.g. 45deg); separate a number from "
            "a word with a space\n"
            "t.glint:1:6: error: malformed number \"1.2.3\"\n"
            "    1 | 45cm 1.2.3 2e 1e999 - x\n"
            "      |      ^~~~~\n"
            "hint: numbers look like 42, -1.5 or 2.5e-3\n"
            "t.glint:1:12: error: malformed number \"2e\"\n"
            "    1 | 45cm 1.2.3 2e 1e999 - x\n"
            "      |            ^~\n"
            "hint: numbers look like 42, -1.5 or 2.5e-3\n"
            "t.glint:1:15: error: number \"1e999\" is out of range\n"
            "    1 | 45cm 1.2.3 2e 1e999 - x\n"
            "      |               ^~~~~\n"
            "hint: numbers must fit a double\n"
            "t.glint:1:21: error: unexpected '-'\n"
            "    1 | 45cm 1.2.3 2e 1e999 - x\n"
            "      |                     ^\n"
            "hint: numbers look like 42, -1.5 or 2.5e-3\n");
}

TEST(Lexer, StringsWithEscapes) {
  auto l = lex_text(R"("a \"q\" b\\c\nd\te" "")");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  ASSERT_EQ(l->tokens.size(), 3u);
  EXPECT_EQ(l->tokens[0].kind, TokenKind::string);
  EXPECT_EQ(l->tokens[0].text, "a \"q\" b\\c\nd\te");
  EXPECT_EQ(l->tokens[0].loc.length, 20u);
  EXPECT_EQ(l->tokens[1].text, "");
}

TEST(Lexer, StringsRecordWhereTheirEscapesWere) {
  // Decoded: a " q " b \ c NL d TAB e; escapes at decoded offsets 2, 4, 7, 9, 11.
  auto l = lex_text(R"("a \"q\" b\\c\nd\te" "plain")");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  EXPECT_EQ(l->tokens[0].escapes, (std::vector<uint32_t>{2, 4, 7, 9, 11}));
  EXPECT_TRUE(l->tokens[1].escapes.empty());
}

TEST(Lexer, UnterminatedStringAndBadEscape) {
  auto l = lex_text("file \"abc\nfile \"a\\qb\"");
  ASSERT_EQ(l->diags.error_count(), 2u);
  EXPECT_EQ(l->diags.items()[0].message, "unterminated string");
  EXPECT_EQ(l->diags.items()[0].loc.line, 1u);
  EXPECT_EQ(l->diags.items()[0].loc.column, 6u);
  EXPECT_EQ(l->diags.items()[1].message, "unknown escape sequence \"\\q\"");
  EXPECT_EQ(l->diags.items()[1].loc.column, 8u);
  // The tokens stay in step: identifier, string, identifier, string, eof.
  ASSERT_EQ(l->tokens.size(), 5u);
  EXPECT_EQ(l->tokens[2].loc.line, 2u);
}

TEST(Lexer, CommentsAndLocations) {
  auto l = lex_text("// line comment\nimage /* block\n comment */ { size\t800 }\n");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  ASSERT_EQ(l->tokens.size(), 6u);
  EXPECT_EQ(l->tokens[0].text, "image");
  EXPECT_EQ(l->tokens[0].loc.line, 2u);
  EXPECT_EQ(l->tokens[0].loc.column, 1u);
  EXPECT_EQ(l->tokens[0].loc.length, 5u);
  EXPECT_EQ(l->tokens[1].kind, TokenKind::lbrace);
  EXPECT_EQ(l->tokens[1].loc.line, 3u);
  EXPECT_EQ(l->tokens[1].loc.column, 13u);
  EXPECT_EQ(l->tokens[3].loc.column, 20u);  // a tab counts as one byte
  EXPECT_EQ(l->tokens[4].kind, TokenKind::rbrace);
}

TEST(Lexer, UnterminatedComment) {
  auto l = lex_text("image /* never closed\n\n");
  ASSERT_EQ(l->diags.error_count(), 1u);
  EXPECT_EQ(l->diags.items()[0].message, "unterminated comment");
  EXPECT_EQ(l->diags.items()[0].loc.column, 7u);
  EXPECT_EQ(l->diags.items()[0].loc.length, 2u);
}

TEST(Lexer, ParamRefsAndPunctuation) {
  auto l = lex_text("param x = [$a 1] $");
  ASSERT_EQ(l->diags.error_count(), 1u);
  EXPECT_EQ(l->diags.items()[0].message, "expected a parameter name after '$'");
  ASSERT_EQ(l->tokens.size(), 8u);
  EXPECT_EQ(l->tokens[2].kind, TokenKind::equals);
  EXPECT_EQ(l->tokens[3].kind, TokenKind::lbracket);
  EXPECT_EQ(l->tokens[4].kind, TokenKind::param_ref);
  EXPECT_EQ(l->tokens[4].text, "a");
  EXPECT_EQ(l->tokens[4].loc.length, 2u);
  EXPECT_EQ(l->tokens[6].kind, TokenKind::rbracket);
}

TEST(Lexer, BinaryAndNonAsciiBytes) {
  std::string text = "a";
  text += '\0';
  text += " \xFF \xC3\xA9 \x01 \"\xC3\xA9\" // \xFF ok in comments\n";
  auto l = lex_text(text);
  ASSERT_EQ(l->diags.error_count(), 4u);
  EXPECT_EQ(l->diags.items()[0].message, "NUL byte in source");
  EXPECT_EQ(l->diags.items()[1].message, "invalid UTF-8 byte 0xFF");
  EXPECT_EQ(l->diags.items()[2].message, "unexpected character U+00E9");
  EXPECT_EQ(l->diags.items()[3].message, "unexpected control character 0x01");
  ASSERT_EQ(l->tokens.size(), 3u);
  EXPECT_EQ(l->tokens[1].text, "\xC3\xA9");  // UTF-8 in strings is kept
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
  auto l = lex_text("\xEF\xBB\xBFglint 1");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  EXPECT_EQ(l->tokens[0].text, "glint");
  EXPECT_EQ(l->tokens[0].loc.column, 4u);
}

TEST(Lexer, StartsAtAnOffset) {
  SourceManager sm;
  Diagnostics diags;
  uint32_t f = sm.add("<--set>", "shininess=64");
  auto tokens = lex(f, sm, diags, 10);
  ASSERT_EQ(tokens.size(), 2u);
  EXPECT_DOUBLE_EQ(tokens[0].number, 64.0);
  EXPECT_EQ(tokens[0].loc.column, 11u);
}

TEST(Lexer, ExpressionsBareAndParenthesised) {
  auto l = lex_text("2*$base [$i*2.5 0 -1] 2^($i+2) ( 1 + 2 ) -$a $k-1 sqrt(2) ($a*30)deg 1e-3");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();
  const std::vector<std::pair<TokenKind, std::string>> expected{
      {TokenKind::expression, "2*$base"},  {TokenKind::lbracket, ""},
      {TokenKind::expression, "$i*2.5"},   {TokenKind::number, "0"},
      {TokenKind::number, "-1"},           {TokenKind::rbracket, ""},
      {TokenKind::expression, "2^($i+2)"}, {TokenKind::expression, "( 1 + 2 )"},
      {TokenKind::expression, "-$a"},      {TokenKind::expression, "$k-1"},
      {TokenKind::expression, "sqrt(2)"},  {TokenKind::expression, "($a*30)"},
      {TokenKind::number, "1e-3"},         {TokenKind::eof, ""},
  };
  ASSERT_EQ(l->tokens.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(l->tokens[i].kind, expected[i].first) << i;
    if (!expected[i].second.empty()) EXPECT_EQ(l->tokens[i].text, expected[i].second) << i;
  }
  EXPECT_EQ(l->tokens[0].loc.column, 1u);
  EXPECT_EQ(l->tokens[0].loc.length, 7u);
  EXPECT_EQ(l->tokens[11].unit, ast::Unit::deg);  // the unit after `)` is the whole's
  EXPECT_EQ(l->tokens[11].loc.length, 7u);        // without the unit
}

TEST(Lexer, AnExpressionEndsAtTheLineOrABracket) {
  auto l = lex_text("(1 + 2\n[(3*4] 5");
  ASSERT_FALSE(l->diags.has_errors()) << l->errors();  // the builder reports the missing ')'
  ASSERT_EQ(l->tokens.size(), 6u);
  EXPECT_EQ(l->tokens[0].text, "(1 + 2");
  EXPECT_EQ(l->tokens[2].text, "(3*4");
  EXPECT_EQ(l->tokens[3].kind, TokenKind::rbracket);
}

TEST(Lexer, Ranges) {
  auto l = lex_text("0..4 $a..$n-1 1.5..2");
  ASSERT_EQ(l->diags.error_count(), 1u) << l->errors();
  EXPECT_EQ(l->diags.items()[0].message, "malformed number \"1.5..2\"");  // not a range
  ASSERT_EQ(l->tokens.size(), 8u);
  EXPECT_EQ(l->tokens[0].kind, TokenKind::number);
  EXPECT_TRUE(l->tokens[0].is_integer);
  EXPECT_EQ(l->tokens[1].kind, TokenKind::dotdot);
  EXPECT_EQ(l->tokens[1].loc.column, 2u);
  EXPECT_DOUBLE_EQ(l->tokens[2].number, 4.0);
  EXPECT_EQ(l->tokens[3].kind, TokenKind::param_ref);
  EXPECT_EQ(l->tokens[4].kind, TokenKind::dotdot);
  EXPECT_EQ(l->tokens[5].kind, TokenKind::expression);
  EXPECT_EQ(l->tokens[5].text, "$n-1");
  EXPECT_EQ(l->tokens[6].text, "1.5..2");
}

}  // namespace
}  // namespace glint::parse
