// The one expression language of scene files: the height expressions of heightfields,
// y = f(x, z) written as text (`0.3*sin(3*x)*cos(2*z)`), parsed once into postfix code and
// evaluated per grid vertex; and the arithmetic in values (`2*$base`, `2^($k+1)`), whose
// `$NAME` operands are resolved while parsing, so that the code is a constant. Errors come
// back as byte offsets into the text; the builder turns them into FileLocs. Does not know
// scene files, locations, parameters or grids (the caller resolves `$NAME`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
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

// The value of a `$NAME` operand, as the caller resolved it.
struct ExpressionParam {
  double value = 0.0;
  bool integer = false;  // written as an integer (or computed from integers only)
};

// What an expression may name besides numbers, pi and the functions.
struct ExpressionNames {
  // For messages: "height expression", "expression".
  std::string_view what = "height expression";
  // The variables x and z (heightfields); without them the expression is a constant.
  bool xz = true;
  // `$NAME` operands: the value of NAME, written at bytes [offset, offset + length) of the
  // text, or nullopt when the caller reported why there is none. Unset: `$` is an error.
  std::function<std::optional<ExpressionParam>(std::string_view name, size_t offset, size_t length)>
      param;
  // Names of the parameters, for the hint at a bare identifier that is one (`s` -> `$s`).
  std::vector<std::string> param_names;
};

// Grammar (SPEC.md 8 and 9):
//   expr    = term { ("+" | "-") term }
//   term    = unary { ("*" | "/") unary }
//   unary   = ("-" | "+") unary | power
//   power   = primary [ "^" unary ]            (right-associative: 2^3^2 = 2^9)
//   primary = number | "x" | "z" | "pi" | "$" name | function "(" expr { "," expr } ")"
//           | "(" expr ")"
class Expression {
 public:
  // Parses `text` as a height expression in x and z. Returns nullopt and appends to `errors`
  // when it is not a valid expression: name errors (unknown function or variable, wrong
  // argument count) are all reported; the first syntax error ends the parse.
  static std::optional<Expression> parse(std::string_view text,
                                         std::vector<ExpressionError>& errors);
  // The same with the names of `names`; nullopt also when `names.param` returned nullopt.
  static std::optional<Expression> parse(std::string_view text,
                                         std::vector<ExpressionError>& errors,
                                         const ExpressionNames& names);

  // True when every number in the text is written as an integer and every `$NAME` is one:
  // a whole result then counts as an integer (`subdiv 2^$k`).
  bool integer_operands() const { return m_integer; }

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
  bool m_integer = true;
};

}  // namespace glint::scene
