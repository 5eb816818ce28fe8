// The height expressions of heightfields, y = f(x, z) written as text
// (`0.3*sin(3*x)*cos(2*z)`): parsed once into postfix code, then evaluated per grid vertex.
// Errors come back as byte offsets into the text; the builder turns them into FileLocs inside
// the string literal. Does not know scene files, locations or grids.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint::scene {

// Nesting (parentheses, function calls, unary minus, the right side of ^) deeper than this is
// an error: the parser recurses once per level, so hostile text cannot overflow the stack.
inline constexpr int kMaxExpressionDepth = 64;
// Values the evaluator holds at once. Each nesting level keeps at most three pending
// operands (a sum's left side, a product's left side, a function's first argument), the top
// level two more, plus the value being pushed.
inline constexpr int kMaxExpressionStack = 3 * kMaxExpressionDepth + 4;
static_assert(kMaxExpressionStack >= 3 * kMaxExpressionDepth + 3,
              "the evaluator's stack must hold every operand the parser allows");

struct ExpressionError {
  size_t offset = 0;  // byte offset into the text; text.size() means "at the end"
  size_t length = 1;  // bytes the caret underlines
  std::string message;
  std::string hint;
};

// Grammar (SPEC.md 8):
//   expr    = term { ("+" | "-") term }
//   term    = unary { ("*" | "/") unary }
//   unary   = "-" unary | power
//   power   = primary [ "^" unary ]            (right-associative: 2^3^2 = 2^9)
//   primary = number | "x" | "z" | "pi" | function "(" expr { "," expr } ")" | "(" expr ")"
class Expression {
 public:
  // Parses `text`. Returns nullopt and appends to `errors` when it is not a valid expression:
  // name errors (unknown function or variable, wrong argument count) are all reported; the
  // first syntax error ends the parse.
  static std::optional<Expression> parse(std::string_view text,
                                         std::vector<ExpressionError>& errors);

  // The value at (x, z), in double precision; may be NaN or infinite (log(-1), 1/0).
  double evaluate(double x, double z) const;

  // Instructions of the postfix code: the work of one evaluate() call, for budgets.
  size_t node_count() const { return m_code.size(); }

  // The function names the language knows, for hints and documentation.
  static std::vector<std::string> function_names();

  enum class Op : uint8_t {
    constant,
    var_x,
    var_z,
    neg,
    add,
    sub,
    mul,
    div,
    pow,
    sin,
    cos,
    tan,
    asin,
    acos,
    atan,
    sqrt,
    exp,
    log,
    abs,
    floor,
    ceil,
    atan2,
    min,
    max,
  };
  struct Instr {
    Op op = Op::constant;
    double value = 0.0;  // for Op::constant
  };

 private:
  std::vector<Instr> m_code;  // postfix
};

}  // namespace glint::scene
