#include "glint/scene/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace glint::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

double eval(const std::string& text, double x = 0.0, double z = 0.0) {
  std::vector<ExpressionError> errors;
  std::optional<Expression> e = Expression::parse(text, errors);
  EXPECT_TRUE(e) << text << ": " << (errors.empty() ? "" : errors[0].message);
  EXPECT_TRUE(errors.empty()) << text;
  return e ? e->evaluate(x, z) : std::nan("");
}

std::vector<ExpressionError> errors_of(const std::string& text) {
  std::vector<ExpressionError> errors;
  EXPECT_FALSE(Expression::parse(text, errors)) << text;
  return errors;
}

ExpressionError only_error(const std::string& text) {
  std::vector<ExpressionError> errors = errors_of(text);
  EXPECT_EQ(errors.size(), 1u) << text;
  return errors.empty() ? ExpressionError{} : errors[0];
}

TEST(Expression, NumbersAndVariables) {
  EXPECT_DOUBLE_EQ(eval("42"), 42.0);
  EXPECT_DOUBLE_EQ(eval(".5"), 0.5);
  EXPECT_DOUBLE_EQ(eval("3."), 3.0);
  EXPECT_DOUBLE_EQ(eval("2.5e-3"), 2.5e-3);
  EXPECT_DOUBLE_EQ(eval("1E2"), 100.0);
  EXPECT_DOUBLE_EQ(eval("x", 0.25, -0.5), 0.25);
  EXPECT_DOUBLE_EQ(eval("z", 0.25, -0.5), -0.5);
  EXPECT_DOUBLE_EQ(eval("pi"), kPi);
  EXPECT_DOUBLE_EQ(eval("  \t x  ", 0.75), 0.75);
}

TEST(Expression, Precedence) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("8 - 3 - 2"), 3.0);  // left-associative
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1.0);
  EXPECT_DOUBLE_EQ(eval("2^3^2"), 512.0);  // right-associative: 2^(3^2)
  EXPECT_DOUBLE_EQ(eval("(2^3)^2"), 64.0);
  EXPECT_DOUBLE_EQ(eval("2*3^2"), 18.0);
  EXPECT_DOUBLE_EQ(eval("-2^2"), -4.0);  // ^ binds tighter than unary minus
  EXPECT_DOUBLE_EQ(eval("2^-1"), 0.5);
  EXPECT_DOUBLE_EQ(eval("2*-3"), -6.0);
  EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("1 - -1"), 2.0);
  EXPECT_DOUBLE_EQ(eval("-x*z", 2.0, 3.0), -6.0);
}

TEST(Expression, Functions) {
  const double x = 0.3, z = -0.7;
  EXPECT_DOUBLE_EQ(eval("sin(x)", x), std::sin(x));
  EXPECT_DOUBLE_EQ(eval("cos(x)", x), std::cos(x));
  EXPECT_DOUBLE_EQ(eval("tan(x)", x), std::tan(x));
  EXPECT_DOUBLE_EQ(eval("asin(x)", x), std::asin(x));
  EXPECT_DOUBLE_EQ(eval("acos(x)", x), std::acos(x));
  EXPECT_DOUBLE_EQ(eval("atan(x)", x), std::atan(x));
  EXPECT_DOUBLE_EQ(eval("atan2(x, z)", x, z), std::atan2(x, z));
  EXPECT_DOUBLE_EQ(eval("sqrt(x)", x), std::sqrt(x));
  EXPECT_DOUBLE_EQ(eval("exp(x)", x), std::exp(x));
  EXPECT_DOUBLE_EQ(eval("log(x)", x), std::log(x));
  EXPECT_DOUBLE_EQ(eval("abs(z)", x, z), 0.7);
  EXPECT_DOUBLE_EQ(eval("floor(z)", x, z), -1.0);
  EXPECT_DOUBLE_EQ(eval("ceil(z)", x, z), -0.0);
  EXPECT_DOUBLE_EQ(eval("min(x, z)", x, z), z);
  EXPECT_DOUBLE_EQ(eval("max(x, z)", x, z), x);
  EXPECT_DOUBLE_EQ(eval("pow(2, 10)"), 1024.0);
  EXPECT_DOUBLE_EQ(eval("sin(pi/2)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("max(min(x, 0.1), -1) + sin ( 0 )", x), 0.1);
  const std::string hills = "0.3*sin(3*x)*cos(2*z) + 0.05*x*x";
  EXPECT_DOUBLE_EQ(eval(hills, x, z), 0.3 * std::sin(3 * x) * std::cos(2 * z) + 0.05 * x * x);
}

TEST(Expression, NonFiniteValuesAreReturned) {
  EXPECT_TRUE(std::isnan(eval("log(-1)")));
  EXPECT_TRUE(std::isinf(eval("1/0")));
  EXPECT_TRUE(std::isnan(eval("sqrt(x)", -1.0)));
  // fmin/fmax would drop the NaN; the language propagates it.
  EXPECT_TRUE(std::isnan(eval("min(log(-1), 1)")));
  EXPECT_TRUE(std::isnan(eval("max(1, log(-1))")));
}

TEST(Expression, UnknownFunctionSuggestsTheClosest) {
  ExpressionError e = only_error("0.5*sinn(x)");
  EXPECT_EQ(e.message, "unknown function \"sinn\" in height expression");
  EXPECT_EQ(e.hint, "did you mean \"sin\"?");
  EXPECT_EQ(e.offset, 4u);
  EXPECT_EQ(e.length, 4u);
}

TEST(Expression, UnknownVariables) {
  ExpressionError y = only_error("x + y");
  EXPECT_EQ(y.message, "unknown variable \"y\" in height expression");
  EXPECT_EQ(y.hint, "heightfields are y = f(x, z)");
  EXPECT_EQ(y.offset, 4u);
  EXPECT_EQ(only_error("X").hint, "did you mean \"x\"?");
  EXPECT_EQ(only_error("2*e").hint, "write exp(1) for e");
  EXPECT_EQ(only_error("sin").message, "function \"sin\" needs its arguments in parentheses");
}

TEST(Expression, NameErrorsAreAllReported) {
  std::vector<ExpressionError> errors = errors_of("foo(x) + y + cos(1, 2) + max(1)");
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].message, "unknown function \"foo\" in height expression");
  EXPECT_EQ(errors[1].message, "unknown variable \"y\" in height expression");
  EXPECT_EQ(errors[2].message, "\"cos\" takes 1 argument, found 2 in height expression");
  EXPECT_EQ(errors[2].offset, 13u);
  EXPECT_EQ(errors[2].length, 9u);  // cos(1, 2)
  EXPECT_EQ(errors[3].message, "\"max\" takes 2 arguments, found 1 in height expression");
  EXPECT_EQ(only_error("atan2()").message,
            "\"atan2\" takes 2 arguments, found 0 in height expression");
}

TEST(Expression, SyntaxErrors) {
  ExpressionError open = only_error("sin(x");
  EXPECT_EQ(open.message, "unbalanced parentheses: \"sin(\" is never closed in height expression");
  EXPECT_EQ(open.offset, 0u);
  EXPECT_EQ(open.length, 4u);
  ExpressionError group = only_error("2*((x+1)");
  EXPECT_EQ(group.message, "unbalanced parentheses: \"(\" is never closed in height expression");
  EXPECT_EQ(group.offset, 2u);
  ExpressionError close = only_error("(x))");
  EXPECT_EQ(close.message,
            "unbalanced parentheses: \")\" has no matching \"(\" in height expression");
  EXPECT_EQ(close.offset, 3u);
  ExpressionError trailing = only_error("x 2");
  EXPECT_EQ(trailing.message, "unexpected \"2\" after a complete height expression");
  EXPECT_EQ(trailing.offset, 2u);
  ExpressionError end = only_error("x +");
  EXPECT_EQ(end.message, "height expression ends early: a number, variable or \"(\" must follow");
  EXPECT_EQ(end.offset, 3u);
  EXPECT_EQ(only_error("").message, "empty height expression");
  EXPECT_EQ(only_error("x # 2").message, "unexpected \"#\" after a complete height expression");
  EXPECT_EQ(only_error("* x").message, "unexpected \"*\" in height expression");
  ExpressionError glued = only_error("2x");
  EXPECT_EQ(glued.message, "malformed number \"2x\" in height expression");
  EXPECT_EQ(glued.hint, "write 2*x to multiply");
  EXPECT_EQ(only_error("1e").message, "malformed number \"1e\" in height expression");
  EXPECT_EQ(only_error("1e999").message, "number \"1e999\" is out of range in height expression");
  EXPECT_EQ(only_error("min(1 2)").message, "expected \")\" in height expression, found \"2\"");
  EXPECT_EQ(only_error("x + é").message,
            "unexpected non-ASCII or control character in height expression");
  EXPECT_EQ(only_error("x + é").length, 2u);  // the whole UTF-8 sequence
}

TEST(Expression, DepthIsCapped) {
  std::string ok(kMaxExpressionDepth - 1, '(');
  ok += "1" + std::string(kMaxExpressionDepth - 1, ')');
  EXPECT_DOUBLE_EQ(eval(ok), 1.0);
  EXPECT_EQ(only_error("(" + ok + ")").message, "height expression nested more than 64 deep");
  for (const std::string& deep :
       {std::string(100000, '(') + "1", std::string(100000, '-') + "1", [] {
          std::string s = "1";
          for (int i = 0; i < 100000; ++i) s += "^1";
          return s;
        }()}) {
    ExpressionError e = only_error(deep);
    EXPECT_EQ(e.message, "height expression nested more than 64 deep");
  }
  // Long flat chains are not nesting.
  std::string sum = "0";
  for (int i = 0; i < 10000; ++i) sum += "+1";
  EXPECT_DOUBLE_EQ(eval(sum), 10000.0);
  std::string args = "max(1";
  for (int i = 0; i < 10000; ++i) args += ", 1";
  EXPECT_FALSE(errors_of(args + ")").empty());  // an error, not a stack overrun
}

TEST(Expression, StackBoundHoldsAtMaximumDepth) {
  // Every level holds a sum's left side, a product's left side and a first argument.
  std::string s;
  for (int i = 0; i < kMaxExpressionDepth - 1; ++i) s += "1+2*atan2(3, ";
  s += "x";
  for (int i = 0; i < kMaxExpressionDepth - 1; ++i) s += ")";
  std::vector<ExpressionError> errors;
  std::optional<Expression> e = Expression::parse(s, errors);
  ASSERT_TRUE(e) << errors[0].message;
  EXPECT_TRUE(std::isfinite(e->evaluate(0.5, 0.5)));
}

}  // namespace
}  // namespace glint::scene
