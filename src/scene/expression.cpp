#include "glint/scene/expression.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "glint/core/diagnostic.h"
#include "glint/core/utf8.h"

namespace glint::scene {

namespace {

using Op = Expression::Op;
using Instr = Expression::Instr;

constexpr double kPi = 3.14159265358979323846;

struct Function {
  std::string_view name;
  int arity;
  Op op;
};

constexpr std::array kFunctions{
    Function{"sin", 1, Op::sin},     Function{"cos", 1, Op::cos},   Function{"tan", 1, Op::tan},
    Function{"asin", 1, Op::asin},   Function{"acos", 1, Op::acos}, Function{"atan", 1, Op::atan},
    Function{"atan2", 2, Op::atan2}, Function{"sqrt", 1, Op::sqrt}, Function{"exp", 1, Op::exp},
    Function{"log", 1, Op::log},     Function{"abs", 1, Op::abs},   Function{"floor", 1, Op::floor},
    Function{"ceil", 1, Op::ceil},   Function{"min", 2, Op::min},   Function{"max", 2, Op::max},
    Function{"pow", 2, Op::pow},
};

const Function* find_function(std::string_view name) {
  for (const Function& f : kFunctions) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || is_digit(c);
}

// A piece of the expression for a message: in double quotes, or in single quotes when it is
// a double quote itself.
std::string quote(std::string_view s) {
  return s == "\"" ? std::string("'\"'") : fmt::format("\"{}\"", s);
}

// fmin/fmax return the other argument for a NaN; a height must not hide log(-1) that way.
double propagate_nan(double a, double b, double result) {
  return std::isnan(a) || std::isnan(b) ? std::nan("") : result;
}

// Thrown inside the parser only, to unwind from the first syntax error; never escapes parse().
struct SyntaxError {};

class Parser {
 public:
  Parser(std::string_view text, std::vector<ExpressionError>& errors, const ExpressionNames& names)
      : m_text(text), m_errors(errors), m_names(names), m_what(names.what) {}

  // False when an error was reported.
  bool run(std::vector<Instr>& code, bool& integer) {
    try {
      skip_space();
      if (m_pos == m_text.size()) {
        syntax_error(m_pos, 1, fmt::format("empty {}", m_what),
                     m_names.xz ? "write a formula in x and z, e.g. \"0.2*sin(3*x)\""
                                : "write a number or a formula, e.g. (2*$base)");
      }
      expr(0);
      skip_space();
      if (m_pos < m_text.size()) {
        if (m_text[m_pos] == ')') {
          syntax_error(m_pos, 1,
                       "unbalanced parentheses: \")\" has no matching \"(\" in height "
                       "expression");
        }
        syntax_error(m_pos, token_length(m_pos),
                     fmt::format("unexpected {} after a complete {}", describe_at(m_pos), m_what),
                     "is an operator (+ - * / ^) missing?");
      }
    } catch (const SyntaxError&) {
      return false;
    }
    code = std::move(m_code);
    integer = m_integer;
    return !m_failed;
  }

 private:
  void error(size_t offset, size_t length, std::string message, std::string hint = {}) {
    m_errors.push_back({offset, std::max<size_t>(length, 1), std::move(message), std::move(hint)});
    m_failed = true;
  }
  [[noreturn]] void syntax_error(size_t offset, size_t length, std::string message,
                                 std::string hint = {}) {
    error(offset, length, std::move(message), std::move(hint));
    throw SyntaxError{};
  }

  void skip_space() {
    while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t')) ++m_pos;
  }

  // The extent of the token starting at `at`, for carets and messages.
  size_t token_length(size_t at) const {
    size_t end = at;
    if (is_ident_start(m_text[at])) {
      while (end < m_text.size() && is_ident_char(m_text[end])) ++end;
    } else if (is_digit(m_text[at]) || m_text[at] == '.') {
      while (end < m_text.size() && (is_ident_char(m_text[end]) || m_text[end] == '.')) ++end;
    } else if (static_cast<unsigned char>(m_text[at]) >= 0x80) {
      end += std::max<size_t>(utf8_length(m_text, at), 1);  // a whole sequence, or one bad byte
    } else {
      ++end;
    }
    return end - at;
  }

  void emit(Op op, double value = 0.0) {
    m_code.push_back({op, value});
    switch (op) {
      case Op::constant:
      case Op::var_x:
      case Op::var_z:
        ++m_stack;
        break;
      case Op::add:
      case Op::sub:
      case Op::mul:
      case Op::div:
      case Op::pow:
      case Op::atan2:
      case Op::min:
      case Op::max:
        --m_stack;
        break;
      default:
        break;  // unary: one in, one out
    }
    // The bound in expression.h guarantees this; a parser change that broke it would
    // otherwise overrun the evaluator's fixed stack.
    if (m_stack > kMaxExpressionStack) {
      syntax_error(m_pos, 1, fmt::format("internal: {} needs too deep a stack", m_what));
    }
  }

  bool accept(char c) {
    skip_space();
    if (m_pos < m_text.size() && m_text[m_pos] == c) {
      ++m_pos;
      return true;
    }
    return false;
  }

  void expr(int depth) {
    term(depth);
    while (true) {
      if (accept('+')) {
        term(depth);
        emit(Op::add);
      } else if (accept('-')) {
        term(depth);
        emit(Op::sub);
      } else {
        return;
      }
    }
  }

  void term(int depth) {
    unary(depth);
    while (true) {
      if (accept('*')) {
        unary(depth);
        emit(Op::mul);
      } else if (accept('/')) {
        unary(depth);
        emit(Op::div);
      } else {
        return;
      }
    }
  }

  // Every recursion of the grammar passes through here, so this is where depth is counted.
  void unary(int depth) {
    skip_space();
    if (depth + 1 > kMaxExpressionDepth) {
      syntax_error(m_pos, 1,
                   fmt::format("{} nested more than {} deep", m_what, kMaxExpressionDepth));
    }
    if (accept('-')) {
      unary(depth + 1);
      emit(Op::neg);
      return;
    }
    if (accept('+')) {
      unary(depth + 1);
      return;
    }
    primary(depth + 1);
    if (accept('^')) {
      unary(depth + 1);
      emit(Op::pow);
    }
  }

  // After an operator, `(` or `,`: something that starts an operand must follow.
  [[noreturn]] void missing_operand() {
    const size_t at = m_pos;
    if (at >= m_text.size()) {
      syntax_error(at, 1,
                   fmt::format("{} ends early: a number, variable or \"(\" must follow", m_what),
                   m_pos > 0 ? fmt::format("complete the expression after \"{}\"",
                                           m_text.substr(last_non_space(at), 1))
                             : std::string());
    }
    const char c = m_text[at];
    if (c == ')') {
      syntax_error(at, 1,
                   fmt::format("expected a number, variable or \"(\" before \")\" in {}", m_what));
    }
    syntax_error(at, token_length(at), fmt::format("unexpected {} in {}", describe_at(at), m_what),
                 c == '+' || c == '*' || c == '/' || c == '^' || c == ','
                     ? "an operand is missing before it"
                     : "");
  }

  // The token at `at` for a message: quoted when printable.
  std::string describe_at(size_t at) const {
    const char c = m_text[at];
    if (c < 0x21 || c > 0x7e) return "non-ASCII or control character";
    return quote(m_text.substr(at, token_length(at)));
  }

  size_t last_non_space(size_t at) const {
    while (at > 0 && (m_text[at - 1] == ' ' || m_text[at - 1] == '\t')) --at;
    return at > 0 ? at - 1 : 0;
  }

  void primary(int depth) {
    skip_space();
    if (m_pos >= m_text.size()) missing_operand();
    const char c = m_text[m_pos];
    if (is_digit(c) || (c == '.' && m_pos + 1 < m_text.size() && is_digit(m_text[m_pos + 1]))) {
      number();
    } else if (is_ident_start(c)) {
      identifier(depth);
    } else if (c == '$' && m_names.param) {
      param();
    } else if (c == '(') {
      const size_t open = m_pos++;
      expr(depth);
      if (!accept(')')) close_expected(open, 1, "\"(\"");
    } else {
      missing_operand();
    }
  }

  // [open, open + length) is the unclosed group's "(" or call's `name(`; `what` quotes it.
  [[noreturn]] void close_expected(size_t open, size_t length, const std::string& what) {
    skip_space();
    if (m_pos >= m_text.size()) {
      syntax_error(open, length,
                   fmt::format("unbalanced parentheses: {} is never closed in {}", what, m_what),
                   "add \")\"");
    }
    syntax_error(m_pos, token_length(m_pos),
                 fmt::format("expected \")\" in {}, found \"{}\"", m_what,
                             m_text.substr(m_pos, token_length(m_pos))),
                 "is an operator (+ - * / ^) missing?");
  }

  void number() {
    const size_t start = m_pos;
    size_t p = m_pos;
    while (p < m_text.size() && is_digit(m_text[p])) ++p;
    if (p < m_text.size() && m_text[p] == '.') {
      ++p;
      m_integer = false;
      while (p < m_text.size() && is_digit(m_text[p])) ++p;
    }
    if (p < m_text.size() && (m_text[p] == 'e' || m_text[p] == 'E')) {
      m_integer = false;
      size_t q = p + 1;
      if (q < m_text.size() && (m_text[q] == '+' || m_text[q] == '-')) ++q;
      if (q < m_text.size() && is_digit(m_text[q])) {
        while (q < m_text.size() && is_digit(m_text[q])) ++q;
        p = q;
      } else {
        syntax_error(start, token_length(start),
                     fmt::format("malformed number \"{}\" in {}",
                                 m_text.substr(start, token_length(start)), m_what),
                     "an exponent needs digits: 2e3, 1.5e-2");
      }
    }
    // `2x` or `1.2.3`: a letter, digit or dot glued to a number.
    if (p < m_text.size() && (is_ident_char(m_text[p]) || m_text[p] == '.')) {
      const bool implicit = is_ident_start(m_text[p]);
      syntax_error(start, token_length(start),
                   fmt::format("malformed number \"{}\" in {}",
                               m_text.substr(start, token_length(start)), m_what),
                   implicit
                       ? fmt::format("write {}*{} to multiply", m_text.substr(start, p - start),
                                     m_text.substr(p, token_length(p)))
                       : "");
    }
    double value = 0.0;
    auto [end, ec] = std::from_chars(m_text.data() + start, m_text.data() + p, value);
    if (ec != std::errc() || end != m_text.data() + p || !std::isfinite(value)) {
      syntax_error(start, p - start,
                   fmt::format("number \"{}\" is out of range in {}",
                               m_text.substr(start, p - start), m_what));
    }
    m_pos = p;
    emit(Op::constant, value);
  }

  void identifier(int depth) {
    const size_t start = m_pos;
    while (m_pos < m_text.size() && is_ident_char(m_text[m_pos])) ++m_pos;
    const std::string name(m_text.substr(start, m_pos - start));
    const size_t after_name = m_pos;
    skip_space();
    const bool call = m_pos < m_text.size() && m_text[m_pos] == '(';
    m_pos = after_name;
    if (!call) {
      if (name == "x" && m_names.xz) {
        emit(Op::var_x);
      } else if (name == "z" && m_names.xz) {
        emit(Op::var_z);
      } else if (name == "pi") {
        m_integer = false;
        emit(Op::constant, kPi);
      } else if (find_function(name)) {
        error(start, name.size(),
              fmt::format("function \"{}\" needs its arguments in parentheses", name),
              fmt::format("write {}(...)", name));
        emit(Op::constant, 0.0);
      } else {
        std::string hint;
        if (!m_names.xz) {
          const auto& params = m_names.param_names;
          const bool is_param = std::find(params.begin(), params.end(), name) != params.end();
          std::string best = suggest(name, Expression::function_names());
          hint = is_param        ? fmt::format("did you mean \"${}\"?", name)
                 : !best.empty() ? fmt::format("did you mean \"{}(...)\"?", best)
                                 : "write parameters as $NAME; the only named constant is pi";
          error(start, name.size(), fmt::format("unknown name \"{}\" in {}", name, m_what), hint);
          emit(Op::constant, 0.0);
          return;
        }
        if (name == "y") {
          hint = "heightfields are y = f(x, z)";
        } else if (name == "X" || name == "Z") {
          hint = fmt::format("did you mean \"{}\"?", char(name[0] - 'A' + 'a'));
        } else if (name == "e") {
          hint = "write exp(1) for e";
        } else if (std::string best = name.size() > 1 ? suggest(name, {"x", "z", "pi"}) : "";
                   !best.empty()) {
          hint = fmt::format("did you mean \"{}\"?", best);
        } else if (std::string fn = suggest(name, Expression::function_names()); !fn.empty()) {
          hint = fmt::format("did you mean \"{}(...)\"?", fn);
        } else {
          hint = "the variables are x and z, both in [-1, 1]; the constant is pi";
        }
        error(start, name.size(), fmt::format("unknown variable \"{}\" in {}", name, m_what), hint);
        emit(Op::constant, 0.0);  // keep parsing, to report the rest of the errors
      }
      return;
    }
    const Function* fn = find_function(name);
    if (!fn) {
      std::string best = suggest(name, Expression::function_names());
      std::string hint = !best.empty() ? fmt::format("did you mean \"{}\"?", best)
                         : name == "x" || name == "z" || name == "pi"
                             ? fmt::format(
                                   "\"{}\" is not a function; write {}*(...) to "
                                   "multiply",
                                   name, name)
                             : "the functions are: sin cos tan asin acos atan atan2 sqrt exp "
                               "log abs floor ceil min max pow";
      error(start, name.size(), fmt::format("unknown function \"{}\" in {}", name, m_what), hint);
    }
    accept('(');
    const size_t open = m_pos - 1;
    int args = 0;
    const int keep = fn ? fn->arity : 0;
    skip_space();
    if (m_pos < m_text.size() && m_text[m_pos] == ')') {
      ++m_pos;
    } else {
      while (true) {
        expr(depth);
        ++args;
        // Arguments beyond the function's count are not kept on the stack (the code is
        // discarded after the error anyway), so `max(1, 2, ..., 1000)` cannot overrun it.
        if (args > keep) forget_operand();
        if (accept(',')) continue;
        if (accept(')')) break;
        close_expected(start, open - start + 1, "\"" + name + "(\"");
      }
    }
    if (!fn) {
      emit(Op::constant, 0.0);
      return;
    }
    if (args != fn->arity) {
      error(
          start, m_pos - start,
          fmt::format("\"{}\" takes {} argument{}, found {} in {}", name, fn->arity,
                      fn->arity == 1 ? "" : "s", args, m_what),
          fn->arity == 1 ? fmt::format("write {}(a)", name) : fmt::format("write {}(a, b)", name));
      for (int i = 0; i < std::min(args, keep); ++i) forget_operand();
      emit(Op::constant, 0.0);
      return;
    }
    emit(fn->op);
  }

  // `$NAME`, resolved now by the caller: the code holds its value as a constant.
  void param() {
    const size_t start = m_pos++;
    while (m_pos < m_text.size() && is_ident_char(m_text[m_pos])) ++m_pos;
    if (m_pos == start + 1) {
      syntax_error(start, 1, fmt::format("expected a parameter name after '$' in {}", m_what),
                   "write $NAME to use a parameter defined with `param NAME = VALUE`");
    }
    const std::string_view name = m_text.substr(start + 1, m_pos - start - 1);
    std::optional<ExpressionParam> p = m_names.param(name, start, m_pos - start);
    if (!p) {
      m_failed = true;  // the caller reported it
      emit(Op::constant, 0.0);
      return;
    }
    m_integer = m_integer && p->integer;
    emit(Op::constant, p->value);
  }

  // After an error the code is never run, but the parse goes on to find more errors: stop
  // counting an operand so that the stack bound still holds.
  void forget_operand() { --m_stack; }

  std::string_view m_text;
  std::vector<ExpressionError>& m_errors;
  const ExpressionNames& m_names;
  std::string_view m_what;
  std::vector<Instr> m_code;
  size_t m_pos = 0;
  int m_stack = 0;
  bool m_failed = false;
  bool m_integer = true;
};

}  // namespace

std::optional<Expression> Expression::parse(std::string_view text,
                                            std::vector<ExpressionError>& errors) {
  return parse(text, errors, ExpressionNames{});
}

std::optional<Expression> Expression::parse(std::string_view text,
                                            std::vector<ExpressionError>& errors,
                                            const ExpressionNames& names) {
  Expression e;
  if (!Parser(text, errors, names).run(e.m_code, e.m_integer)) return std::nullopt;
  return e;
}

std::vector<std::string> Expression::function_names() {
  std::vector<std::string> names;
  for (const Function& f : kFunctions) names.emplace_back(f.name);
  return names;
}

double Expression::evaluate(double x, double z) const {
  std::array<double, kMaxExpressionStack> stack;
  size_t top = 0;  // values on the stack
  for (const Instr& in : m_code) {
    switch (in.op) {
      case Op::constant:
        stack[top++] = in.value;
        break;
      case Op::var_x:
        stack[top++] = x;
        break;
      case Op::var_z:
        stack[top++] = z;
        break;
      case Op::neg:
        stack[top - 1] = -stack[top - 1];
        break;
#define GLINT_BINARY(OP, EXPR)       \
  case Op::OP: {                     \
    const double b = stack[--top];   \
    const double a = stack[top - 1]; \
    stack[top - 1] = (EXPR);         \
    break;                           \
  }
        GLINT_BINARY(add, a + b)
        GLINT_BINARY(sub, a - b)
        GLINT_BINARY(mul, a * b)
        GLINT_BINARY(div, a / b)
        GLINT_BINARY(pow, std::pow(a, b))
        GLINT_BINARY(atan2, std::atan2(a, b))
        GLINT_BINARY(min, propagate_nan(a, b, std::fmin(a, b)))
        GLINT_BINARY(max, propagate_nan(a, b, std::fmax(a, b)))
#undef GLINT_BINARY
#define GLINT_UNARY(OP, FN)              \
  case Op::OP:                           \
    stack[top - 1] = FN(stack[top - 1]); \
    break;
        GLINT_UNARY(sin, std::sin)
        GLINT_UNARY(cos, std::cos)
        GLINT_UNARY(tan, std::tan)
        GLINT_UNARY(asin, std::asin)
        GLINT_UNARY(acos, std::acos)
        GLINT_UNARY(atan, std::atan)
        GLINT_UNARY(sqrt, std::sqrt)
        GLINT_UNARY(exp, std::exp)
        GLINT_UNARY(log, std::log)
        GLINT_UNARY(abs, std::fabs)
        GLINT_UNARY(floor, std::floor)
        GLINT_UNARY(ceil, std::ceil)
#undef GLINT_UNARY
    }
  }
  return top == 1 ? stack[0] : 0.0;
}

}  // namespace glint::scene
