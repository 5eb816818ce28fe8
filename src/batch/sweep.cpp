#include "glint/batch/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <utility>

#include "batch/sweep_text.h"

namespace glint::batch {

namespace {

constexpr const char* kValuesHint = "values look like 1,5,10,50 or 1:128:8 or 1:128:log8";
constexpr const char* kNumberHint = "numbers look like 42, -1.5 or 2.5e-3";

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || is_digit(c);
}
bool is_space(char c) {
  return c == ' ' || c == '\t';
}

// `v` rounded to kSweepValueDigits significant digits, as the double that decimal reads as.
double round_to_digits(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", kSweepValueDigits - 1, v);
  return std::strtod(buf, nullptr);
}

struct Number {
  double value = 0.0;
  std::string unit;
};

// Reads `s` as a scene number (the lexer's grammar: sign, digits, fraction, exponent, then
// an optional deg/rad suffix). nullopt when it is not one; `range_error` when it does not fit
// a double.
std::optional<Number> read_number(std::string_view s, bool* range_error) {
  *range_error = false;
  size_t p = 0;
  if (p < s.size() && (s[p] == '-' || s[p] == '+')) ++p;
  size_t digits = 0;
  while (p < s.size() && is_digit(s[p])) ++p, ++digits;
  if (p < s.size() && s[p] == '.') {
    ++p;
    while (p < s.size() && is_digit(s[p])) ++p, ++digits;
  }
  if (digits == 0) return std::nullopt;
  if (p < s.size() && (s[p] == 'e' || s[p] == 'E')) {
    size_t q = p + 1;
    if (q < s.size() && (s[q] == '-' || s[q] == '+')) ++q;
    if (q >= s.size() || !is_digit(s[q])) return std::nullopt;
    p = q;
    while (p < s.size() && is_digit(s[p])) ++p;
  }
  std::string_view number = s.substr(0, p);
  std::string_view unit = s.substr(p);
  if (!unit.empty() && unit != "deg" && unit != "rad") return std::nullopt;
  if (number.front() == '+') number.remove_prefix(1);
  Number n;
  auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), n.value);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(n.value))) {
    *range_error = true;
    return std::nullopt;
  }
  if (ec != std::errc() || ptr != number.data() + number.size()) return std::nullopt;
  n.unit = std::string(unit);
  return n;
}

class ValuesParser {
 public:
  ValuesParser(std::string_view text, const TextLocator& at, Diagnostics& diags)
      : m_text(text), m_at(at), m_diags(diags) {}

  std::optional<std::vector<SweepValue>> parse() {
    size_t errors_before = m_diags.error_count();
    size_t begin = 0;
    int depth = 0;
    bool in_string = false;
    size_t open = 0;  // the '[' or '"' that is open
    for (size_t i = 0; i <= m_text.size(); ++i) {
      if (i == m_text.size()) {
        if (in_string) {
          error(open, 1, "unterminated string: missing '\"'", "close the string before the end");
        } else if (depth > 0) {
          error(open, 1, "unterminated vector: missing ']'", "close the vector before the end");
        } else {
          item(begin, i, true);
        }
        break;
      }
      char c = m_text[i];
      if (in_string) {
        if (c == '\\' && i + 1 < m_text.size()) {
          ++i;
        } else if (c == '"') {
          in_string = false;
        }
        continue;
      }
      if (c == '"') {
        in_string = true;
        open = i;
      } else if (c == '[') {
        if (depth == 0) open = i;
        ++depth;
      } else if (c == ']') {
        if (depth == 0) {
          error(i, 1, "unexpected ']'", "a vector looks like [1 0 0]");
          return std::nullopt;
        }
        --depth;
      } else if (c == ',' && depth == 0) {
        item(begin, i, false);
        begin = i + 1;
      }
    }
    if (m_diags.error_count() > errors_before) return std::nullopt;
    if (m_values.size() > kMaxSweepValues) {
      error(0, m_text.size(),
            fmt::format("{} values, more than the {} one parameter may take", m_values.size(),
                        kMaxSweepValues),
            "sweep fewer values, or split the sweep");
      return std::nullopt;
    }
    return std::move(m_values);
  }

 private:
  FileLoc loc(size_t offset, size_t length) const {
    return m_at(offset, std::max<size_t>(length, 1));
  }
  void error(size_t offset, size_t length, std::string message, std::string hint = {}) {
    m_diags.error(loc(offset, length), std::move(message), std::move(hint));
  }

  // One comma-separated item, [begin, end) with its spaces; `last`: nothing follows it.
  void item(size_t begin, size_t end, bool last) {
    while (begin < end && is_space(m_text[begin])) ++begin;
    while (end > begin && is_space(m_text[end - 1])) --end;
    if (begin == end) {
      if (m_text.find_first_not_of(" \t") == std::string_view::npos) {
        error(0, m_text.size(), "expected values", kValuesHint);
      } else if (last) {
        error(end > 0 ? end - 1 : 0, 1, "expected a value after ','", kValuesHint);
      } else {
        error(begin, 1, "expected a value before ','", kValuesHint);
      }
      return;
    }
    std::string_view s = m_text.substr(begin, end - begin);
    char c = s.front();
    if (c == '[') {
      vector(begin, end);
    } else if (c == '"') {
      string(begin, end);
    } else if (s.find(':') != std::string_view::npos) {
      range(begin, end);
    } else if (is_ident_start(c)) {
      name(begin, end);
    } else {
      SweepValue v;
      if (!number(begin, end, v)) return;
      m_values.push_back(std::move(v));
    }
  }

  // A number item [begin, end) into `v`; false after an error.
  bool number(size_t begin, size_t end, SweepValue& v) {
    std::string_view s = m_text.substr(begin, end - begin);
    bool range_error = false;
    std::optional<Number> n = read_number(s, &range_error);
    if (!n) {
      if (range_error) {
        error(begin, end - begin, fmt::format("number \"{}\" is out of range", s),
              "numbers must fit a double");
      } else {
        error(begin, end - begin, fmt::format("malformed number \"{}\"", s), kNumberHint);
      }
      return false;
    }
    v.kind = SweepValueKind::number;
    v.text = std::string(s);
    v.numbers = {n->value};
    v.unit = n->unit;
    v.loc = loc(begin, end - begin);
    return true;
  }

  void name(size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      if (!is_ident_char(m_text[i])) {
        error(i, 1,
              fmt::format("unexpected '{}' in the name \"{}\"", m_text[i],
                          m_text.substr(begin, end - begin)),
              "a name is letters, digits and '_'; other text goes in quotes: \"a b\"");
        return;
      }
    }
    SweepValue v;
    v.kind = SweepValueKind::name;
    v.text = std::string(m_text.substr(begin, end - begin));
    v.label = v.text;
    v.loc = loc(begin, end - begin);
    m_values.push_back(std::move(v));
  }

  void string(size_t begin, size_t end) {
    // The splitter closed the string; find where, and require nothing after it.
    std::string contents;
    size_t i = begin + 1;
    for (; i < end && m_text[i] != '"'; ++i) {
      if (m_text[i] != '\\') {
        contents += m_text[i];
        continue;
      }
      char e = i + 1 < end ? m_text[i + 1] : '\0';
      switch (e) {
        case '"':
        case '\\':
          contents += e;
          break;
        case 'n':
          contents += '\n';
          break;
        case 't':
          contents += '\t';
          break;
        default:
          error(i, 2, fmt::format("unknown escape \"\\{}\"", e),
                "the escapes are \\\", \\\\, \\n and \\t");
          return;
      }
      ++i;
    }
    if (i + 1 != end) {
      error(i + 1, end - i - 1, "unexpected text after the string", "separate values with ','");
      return;
    }
    SweepValue v;
    v.kind = SweepValueKind::string;
    v.text = std::string(m_text.substr(begin, end - begin));
    v.label = std::move(contents);
    v.loc = loc(begin, end - begin);
    m_values.push_back(std::move(v));
  }

  void vector(size_t begin, size_t end) {
    if (size_t nested = m_text.find('[', begin + 1); nested < end) {
      error(nested, 1, "nested vectors cannot be swept", "a vector looks like [1 0 0]");
      return;
    }
    size_t close = m_text.find(']', begin);  // the splitter balanced the brackets
    if (close + 1 != end) {
      error(close + 1, end - close - 1, "unexpected text after the vector",
            "separate values with ','");
      return;
    }
    SweepValue v;
    v.kind = SweepValueKind::vector;
    v.loc = loc(begin, end - begin);
    size_t i = begin + 1;
    while (i < close) {
      if (is_space(m_text[i])) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < close && !is_space(m_text[j])) ++j;
      SweepValue element;
      if (!number(i, j, element)) return;
      if (!element.unit.empty()) {
        error(i, j - i,
              fmt::format("a vector element cannot have a unit: \"{}\"", m_text.substr(i, j - i)));
        return;
      }
      v.numbers.push_back(element.numbers[0]);
      v.element_texts.push_back(element.text);
      i = j;
    }
    if (v.numbers.empty()) {
      error(begin, end - begin, "empty vector", "a vector looks like [1 0 0]");
      return;
    }
    v.text = "[";
    for (size_t k = 0; k < v.element_texts.size(); ++k) {
      if (k > 0) v.text += ' ';
      v.text += v.element_texts[k];
    }
    v.text += ']';
    m_values.push_back(std::move(v));
  }

  // A:B:N or A:B:logN.
  void range(size_t begin, size_t end) {
    size_t c1 = m_text.find(':', begin);
    size_t c2 = m_text.find(':', c1 + 1);
    if (c2 >= end || m_text.find(':', c2 + 1) < end) {
      error(begin, end - begin,
            fmt::format("malformed range \"{}\"", m_text.substr(begin, end - begin)),
            "a range is FIRST:LAST:COUNT or FIRST:LAST:logCOUNT, e.g. 1:128:8 or 1:128:log8");
      return;
    }
    auto trimmed = [&](size_t b, size_t e) {
      while (b < e && is_space(m_text[b])) ++b;
      while (e > b && is_space(m_text[e - 1])) --e;
      return std::pair{b, e};
    };
    auto [a0, a1] = trimmed(begin, c1);
    auto [b0, b1] = trimmed(c1 + 1, c2);
    auto [n0, n1] = trimmed(c2 + 1, end);
    if (a0 == a1 || b0 == b1 || n0 == n1) {
      size_t at = a0 == a1 ? c1 : b0 == b1 ? c2 : end - 1;
      error(at, 1, "a range needs a first value, a last value and a count",
            "a range is FIRST:LAST:COUNT or FIRST:LAST:logCOUNT, e.g. 1:128:8 or 1:128:log8");
      return;
    }
    SweepValue first, last;
    bool ok = number(a0, a1, first);
    ok = number(b0, b1, last) && ok;
    std::string_view count_text = m_text.substr(n0, n1 - n0);
    bool log = count_text.substr(0, 3) == "log";
    size_t digits_at = n0 + (log ? 3 : 0);
    std::string_view digits = m_text.substr(digits_at, n1 - digits_at);
    size_t count = 0;
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), count);
    bool count_ok = !digits.empty() && ec == std::errc() && ptr == digits.data() + digits.size();
    if (!count_ok) {
      error(n0, n1 - n0, fmt::format("malformed count \"{}\"", count_text),
            "the count is a whole number, or log and a whole number: 8 or log8");
      return;
    }
    if (count < 2) {
      error(digits_at, n1 - digits_at,
            fmt::format("a range needs at least 2 values, not {}", count),
            "list a single value as it is: 32");
      return;
    }
    if (count > kMaxSweepValues) {
      error(
          digits_at, n1 - digits_at,
          fmt::format("{} values, more than the {} one parameter may take", count, kMaxSweepValues),
          "sweep fewer values, or split the sweep");
      return;
    }
    if (!ok) return;
    if (first.unit != last.unit) {
      error(b0, b1 - b0,
            fmt::format("the ends of a range have different units: \"{}\" and \"{}\"", first.text,
                        last.text),
            "write both ends with the same unit, e.g. 10deg:40deg:4");
      return;
    }
    double a = first.numbers[0], b = last.numbers[0];
    if (log && !(a > 0.0 && b > 0.0)) {
      error(a > 0.0 ? b0 : a0, a > 0.0 ? b1 - b0 : a1 - a0,
            "the ends of a log range must be greater than 0", "use a linear range: 0:1:8");
      return;
    }
    FileLoc at = loc(begin, end - begin);
    for (size_t i = 0; i < count; ++i) {
      double t = double(i) / double(count - 1);
      double x = i == 0           ? a
                 : i == count - 1 ? b
                 : log            ? std::exp(std::lerp(std::log(a), std::log(b), t))
                                  : std::lerp(a, b, t);
      if (i != 0 && i != count - 1) x = round_to_digits(x);
      if (!std::isfinite(x)) {
        error(begin, end - begin, "the range's values do not fit a double");
        return;
      }
      SweepValue v;
      v.kind = SweepValueKind::number;
      v.numbers = {x};
      v.unit = first.unit;
      v.text = shortest(x) + first.unit;
      v.loc = at;
      m_values.push_back(std::move(v));
    }
  }

  std::string_view m_text;
  const TextLocator& m_at;
  Diagnostics& m_diags;
  std::vector<SweepValue> m_values;
};

std::string quoted_names(const std::vector<SweepParam>& params) {
  std::string out;
  for (size_t i = 0; i < params.size(); ++i) {
    if (i > 0) out += ", ";
    out += "\"" + params[i].name + "\"";
  }
  return out;
}

}  // namespace

TextLocator locate_from(FileLoc first) {
  return [first](size_t offset, size_t length) {
    return FileLoc{first.file, first.line, first.column + uint32_t(offset),
                   uint32_t(std::max<size_t>(length, 1))};
  };
}

std::optional<std::vector<SweepValue>> parse_sweep_values(std::string_view text,
                                                          const TextLocator& at,
                                                          Diagnostics& diags) {
  return ValuesParser(text, at, diags).parse();
}

std::optional<std::vector<SweepValue>> parse_sweep_values(std::string_view text, FileLoc first,
                                                          Diagnostics& diags) {
  return parse_sweep_values(text, locate_from(first), diags);
}

std::optional<SweepParam> parse_param_flag(const std::string& arg, SourceManager& sources,
                                           Diagnostics& diags) {
  uint32_t file = sources.add("<--param>", arg);
  size_t eq = arg.find('=');
  std::string_view name = std::string_view(arg).substr(0, std::min(eq, arg.size()));
  if (eq == std::string::npos) {
    diags.error(FileLoc{file, 1, 1, uint32_t(std::max<size_t>(arg.size(), 1))},
                "expected NAME=VALUES", "e.g. --param shininess=1:128:log8");
    return std::nullopt;
  }
  bool name_ok = !name.empty() && is_ident_start(name.front());
  for (char c : name) name_ok = name_ok && is_ident_char(c);
  if (!name_ok) {
    diags.error(FileLoc{file, 1, 1, uint32_t(std::max<size_t>(name.size(), 1))},
                name.empty() ? std::string("expected a parameter name before '='")
                             : fmt::format("\"{}\" is not a parameter name", name),
                "a parameter name is letters, digits and '_', e.g. --param shininess=1,8,64");
    return std::nullopt;
  }
  SweepParam param;
  param.name = std::string(name);
  param.loc = FileLoc{file, 1, 1, uint32_t(name.size())};
  std::optional<std::vector<SweepValue>> values = parse_sweep_values(
      std::string_view(arg).substr(eq + 1), FileLoc{file, 1, uint32_t(eq + 2), 1}, diags);
  if (!values) return std::nullopt;
  param.values = std::move(*values);
  return param;
}

std::vector<SweepFrame> sweep_frames(const std::vector<SweepParam>& params, SweepMode mode,
                                     Diagnostics& diags) {
  if (params.empty()) {
    diags.error(kNoLoc, "a sweep needs at least one parameter",
                "add --param NAME=VALUES, e.g. --param shininess=1:128:log8");
    return {};
  }
  bool ok = true;
  for (size_t i = 0; i < params.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (params[j].name == params[i].name) {
        diags.error(params[i].loc, fmt::format("parameter \"{}\" is swept twice", params[i].name),
                    "give all its values in one list: --param NAME=1,2,3");
        diags.note(params[j].loc, "first swept here");
        ok = false;
        break;
      }
    }
  }
  if (mode == SweepMode::zip) {
    for (const SweepParam& p : params) {
      if (p.values.size() != params[0].values.size()) {
        diags.error(p.loc,
                    fmt::format("a zip pairs equal numbers of values, but \"{}\" has {} and "
                                "\"{}\" has {}",
                                params[0].name, params[0].values.size(), p.name, p.values.size()),
                    "give every parameter the same count, or sweep a grid (without --zip)");
        ok = false;
      }
    }
  }
  if (!ok) return {};
  size_t count = mode == SweepMode::zip ? params[0].values.size() : 1;
  if (mode == SweepMode::grid) {
    for (const SweepParam& p : params) {
      if (p.values.size() > kMaxSweepFrames || count * p.values.size() > kMaxSweepFrames) {
        diags.error(kNoLoc,
                    fmt::format("the grid of {} has more than {} frames", quoted_names(params),
                                kMaxSweepFrames),
                    "sweep fewer values, or split the sweep into several");
        return {};
      }
      count *= p.values.size();
    }
  }
  std::vector<SweepFrame> frames(count);
  for (size_t f = 0; f < count; ++f) {
    frames[f].index = f;
    frames[f].choice.resize(params.size());
    size_t rest = f;
    for (size_t k = params.size(); k-- > 0;) {
      if (mode == SweepMode::zip) {
        frames[f].choice[k] = f;
      } else {
        frames[f].choice[k] = rest % params[k].values.size();
        rest /= params[k].values.size();
      }
    }
  }
  return frames;
}

std::optional<std::vector<SweepParam>> sweep_block_params(const SweepBlock& block,
                                                          Diagnostics& diags) {
  std::vector<SweepParam> params;
  bool ok = true;
  for (const SweepBlockParam& p : block.params) {
    const SweepText& text = p.values;
    std::optional<std::vector<SweepValue>> values = parse_sweep_values(
        text.text, [&text](size_t offset, size_t length) { return text.at(offset, length); },
        diags);
    if (!values) {
      ok = false;
      continue;
    }
    params.push_back({p.name, p.loc, std::move(*values)});
  }
  if (!ok) return std::nullopt;
  return params;
}

bool check_sweep_block(const Scene& scene, const std::vector<scene::ParamOverride>& overrides,
                       Diagnostics& diags) {
  if (!scene.sweep) return true;
  const SweepBlock& block = *scene.sweep;
  const size_t errors = diags.error_count();
  std::optional<std::vector<SweepParam>> params = sweep_block_params(block, diags);
  if (!params) return false;
  for (const SweepParam& p : *params) {
    for (const scene::ParamOverride& o : overrides) {
      if (o.name == p.name) {
        diags.error(p.loc, fmt::format("parameter \"{}\" is swept and set with --set", p.name),
                    "drop the --set, or sweep the one value");
      }
    }
  }
  const std::vector<SweepFrame> frames =
      sweep_frames(*params, block.zip ? SweepMode::zip : SweepMode::grid, diags);
  if (frames.empty() || diags.error_count() > errors) return false;
  if (block.file) {
    const SweepText& file = *block.file;
    sweep_output_paths(
        file.text, [&file](size_t offset, size_t length) { return file.at(offset, length); },
        scene.source_path, *params, frames, diags);
  }
  return diags.error_count() == errors;
}

std::vector<scene::ParamOverride> frame_overrides(const std::vector<SweepParam>& params,
                                                  const SweepFrame& frame) {
  std::vector<scene::ParamOverride> out;
  for (size_t k = 0; k < params.size(); ++k) {
    out.push_back({params[k].name, params[k].values[frame.choice[k]].text});
  }
  return out;
}

SweepSheetLabels sweep_sheet_labels(const std::vector<SweepParam>& params, SweepMode mode,
                                    const std::vector<SweepFrame>& frames) {
  SweepSheetLabels labels;
  for (const SweepFrame& f : frames) {
    std::vector<std::string> lines;
    for (size_t k = 0; k < params.size(); ++k) {
      lines.push_back(params[k].name + "=" + params[k].values[f.choice[k]].text);
    }
    labels.cells.push_back(std::move(lines));
  }
  if (mode == SweepMode::grid && params.size() == 2) {
    labels.columns = int(params[1].values.size());
    for (const SweepValue& v : params[1].values) {
      labels.column_headings.push_back(params[1].name + "=" + v.text);
    }
    for (const SweepValue& v : params[0].values) {
      labels.row_headings.push_back(params[0].name + "=" + v.text);
    }
  }
  return labels;
}

}  // namespace glint::batch
