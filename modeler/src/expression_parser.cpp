// The spec expression language: a small recursive-descent parser producing exact GiNaC
// expressions (see expression_parser.hpp for the grammar).
#include "furuta/modeler/expression_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>

namespace furuta::detail {
namespace {

const char* const kFunctions[] = {"sin", "cos", "tan", "sqrt", "exp", "log"};

// Saturating size arithmetic for the bounds below (a bound never wraps around).
constexpr std::size_t kHuge = std::numeric_limits<std::size_t>::max() / 4;
std::size_t sum(std::size_t a, std::size_t b) { return std::min(kHuge, a + b); }
std::size_t times(std::size_t a, std::size_t b) {
  return a == 0 || b == 0 ? 0 : a > kHuge / b ? kHuge : a * b;
}

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

bool is_function(const std::string& name) {
  return std::find(std::begin(kFunctions), std::end(kFunctions), name) != std::end(kFunctions);
}

GiNaC::ex apply_function(const std::string& name, const GiNaC::ex& x) {
  if (name == "sin") return GiNaC::sin(x);
  if (name == "cos") return GiNaC::cos(x);
  if (name == "tan") return GiNaC::tan(x);
  if (name == "sqrt") return GiNaC::sqrt(x);
  if (name == "exp") return GiNaC::exp(x);
  return GiNaC::log(x);
}

// A parsed subexpression with bounds on what exact arithmetic on it can cost:
//  - digits: an upper bound on the decimal digits (numerator + denominator) of any number in
//    it or produced from it by GiNaC's automatic evaluation. Literals count their own; for
//    + - * / the bounds add (p/q + r/s = (ps + rq)/(qs)); a power multiplies its base's bound
//    by the exponent's magnitude rounded up.
//  - degree: an upper bound on the total degree in the parameters after GiNaC merges powers
//    ((x^a)^b = x^(ab), x^a x^b = x^(a+b)): a parameter 1, a number 0, + - the larger, * /
//    the sum, a power the base's degree times the exponent's magnitude rounded up.
struct Value {
  GiNaC::ex ex;
  std::size_t digits = 0;
  std::size_t degree = 0;
};

class Parser {
 public:
  Parser(const std::string& text, const ExprSymbols& symbols) : s_(text), symbols_(symbols) {}

  ParsedExpr parse() {
    if (s_.size() > kMaxExpressionLength) {
      fail_at(kMaxExpressionLength,
              "an expression of at most " + std::to_string(kMaxExpressionLength) +
                  " characters (the limit on expression length)",
              std::to_string(s_.size()) + " characters");
    }
    skip_space();
    if (at_end()) fail("an expression", "nothing");
    GiNaC::ex value = expr().ex;
    skip_space();
    if (!at_end()) {
      fail(s_[pos_] == ')' ? "the end of the expression (unbalanced ')')"
                           : "an operator or the end of the expression",
           describe_here());
    }
    return ParsedExpr{value, std::move(used_)};
  }

 private:
  [[noreturn]] void fail(std::string expected, std::string found) const { fail_at(pos_, expected, found); }
  [[noreturn]] static void fail_at(std::size_t at, std::string expected, std::string found) {
    throw ExprError{at, std::move(expected), std::move(found)};
  }

  bool at_end() const { return pos_ >= s_.size(); }
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < s_.size() ? s_[pos_ + ahead] : '\0'; }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  std::string describe_here() const {
    if (at_end()) return "the end of the expression";
    if (is_ident_start(s_[pos_])) return "'" + read_ident_at(pos_) + "'";
    return std::string("'") + s_[pos_] + "'";
  }
  std::string read_ident_at(std::size_t at) const {
    std::size_t end = at;
    while (end < s_.size() && is_ident_char(s_[end])) ++end;
    return s_.substr(at, end - at);
  }

  // Runs a GiNaC operation; its exceptions (division by zero, log(0), ...) become errors at
  // the operator's position.
  // The bounds of an operation's result are checked before GiNaC computes it.
  Value guarded(std::size_t at, std::size_t digits, std::size_t degree,
                const std::function<GiNaC::ex()>& op) const {
    if (digits > kMaxNumberDigits) {
      fail_at(at,
              "numbers of at most " + std::to_string(kMaxNumberDigits) +
                  " digits (the limit on exact numbers)",
              "an operation whose result may have up to " +
                  (digits >= kHuge ? std::string("more") : std::to_string(digits)) + " digits");
    }
    if (degree > static_cast<std::size_t>(kMaxPower)) {
      fail_at(at,
              "a power of the parameters of at most " + std::to_string(kMaxPower) +
                  " in total (the limit on exponents, powers of powers multiplied)",
              "a power of up to " + (degree >= kHuge ? std::string("more") : std::to_string(degree)));
    }
    try {
      return Value{op(), digits, degree};
    } catch (const std::exception& e) {
      fail_at(at, "an expression with a defined value", std::string("an undefined operation (") + e.what() + ")");
    }
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxExpressionDepth) {
        p_.fail("an expression nested at most " + std::to_string(kMaxExpressionDepth) +
                    " levels deep (the limit on nesting: parentheses, function calls, signs, "
                    "exponents)",
                "a deeper level");
      }
    }
    ~DepthGuard() { --p_.depth_; }
    Parser& p_;
  };

  Value expr() {
    Value value = term();
    for (;;) {
      skip_space();
      const char c = peek();
      if (c != '+' && c != '-') return value;
      const std::size_t at = pos_++;
      const Value rhs = term();
      value = guarded(at, sum(sum(value.digits, rhs.digits), 1),
                      std::max(value.degree, rhs.degree),
                      [&] { return c == '+' ? value.ex + rhs.ex : value.ex - rhs.ex; });
    }
  }

  Value term() {
    Value value = unary();
    for (;;) {
      skip_space();
      const char c = peek();
      if ((c != '*' && c != '/') || (c == '*' && peek(1) == '*')) return value;
      const std::size_t at = pos_++;
      const Value rhs = unary();
      value = guarded(at, sum(value.digits, rhs.digits), sum(value.degree, rhs.degree),
                      [&] { return c == '*' ? value.ex * rhs.ex : value.ex / rhs.ex; });
    }
  }

  Value unary() {
    DepthGuard guard(*this);
    skip_space();
    const char c = peek();
    if (c == '-' || c == '+') {
      const std::size_t at = pos_++;
      const Value operand = unary();
      return c == '-' ? guarded(at, operand.digits, operand.degree, [&] { return -operand.ex; })
                      : operand;
    }
    return power();
  }

  Value power() {
    const Value base = postfix();
    skip_space();
    std::size_t width = peek() == '^' ? 1 : (peek() == '*' && peek(1) == '*') ? 2 : 0;
    if (width == 0) return base;
    const std::size_t at = pos_;
    pos_ += width;
    skip_space();
    const std::size_t exponent_at = pos_;
    const Value parsed_exponent = unary();  // right-associative, allows 2^-1
    const GiNaC::ex& exponent = parsed_exponent.ex;
    // Generated code raises to constant powers only (pow(x, c)): an exponent must not
    // depend on a parameter.
    if (!GiNaC::is_a<GiNaC::numeric>(exponent.evalf())) {
      const std::string text = s_.substr(exponent_at, pos_ - exponent_at);
      fail_at(exponent_at, "an exponent that is a number (a parameter may be raised to a power, "
              "not be one)", "'" + text + "'");
    }
    if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
        GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent)) > kMaxPower) {
      fail_at(at, "an exponent of at most " + std::to_string(kMaxPower) + " in magnitude",
              "a larger exponent");
    }
    // |exponent| rounded up multiplies the bounds (a symbolic exponent such as sqrt(2) stays
    // unevaluated: its own digits add).
    std::size_t factor = 1;
    std::size_t digits = sum(base.digits, parsed_exponent.digits);
    if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
      const double magnitude = std::abs(GiNaC::ex_to<GiNaC::numeric>(exponent).to_double());
      factor = static_cast<std::size_t>(std::ceil(magnitude));
      digits = times(base.digits, factor);
    }
    return guarded(at, digits, times(base.degree, factor),
                   [&] { return GiNaC::pow(base.ex, exponent); });
  }

  Value postfix() {
    skip_space();
    if (at_end()) fail("a number, a parameter or '('", "the end of the expression");
    const char c = peek();
    if (is_digit(c) || (c == '.' && is_digit(peek(1)))) return with_unit(number());
    if (c == '(') {
      ++pos_;
      const Value inner = expr();
      skip_space();
      if (peek() != ')') fail("')'", describe_here());
      ++pos_;
      return with_unit(inner);
    }
    if (is_ident_start(c)) return name();
    fail("a number, a parameter or '('", describe_here());
  }

  // An exact rational from the decimal literal at pos_.
  Value number() {
    const std::size_t start = pos_;
    // Count the digits before reading them (the mantissa is built digit by digit).
    std::size_t digits = 0;
    for (std::size_t k = start; k < s_.size() && (is_digit(s_[k]) || s_[k] == '.'); ++k)
      if (is_digit(s_[k])) ++digits;
    if (digits > kMaxLiteralDigits) {
      fail_at(start,
              "a number of at most " + std::to_string(kMaxLiteralDigits) +
                  " digits (the limit on literals)",
              "a number of " + std::to_string(digits) + " digits");
    }
    GiNaC::numeric mantissa = 0;
    long scale = 0;  // value = mantissa * 10^(exponent - scale)
    while (is_digit(peek())) mantissa = mantissa * 10 + (s_[pos_++] - '0');
    if (peek() == '.') {
      ++pos_;
      while (is_digit(peek())) {
        mantissa = mantissa * 10 + (s_[pos_++] - '0');
        ++scale;
      }
    }
    long exponent = 0;
    const char e = peek();
    const char sign = peek(1);
    if ((e == 'e' || e == 'E') &&
        (is_digit(sign) || ((sign == '+' || sign == '-') && is_digit(peek(2))))) {
      ++pos_;
      bool negative = false;
      if (peek() == '+' || peek() == '-') negative = s_[pos_++] == '-';
      while (is_digit(peek())) {
        exponent = exponent * 10 + (s_[pos_++] - '0');
        if (exponent > kMaxDecimalExponent) {
          fail_at(start, "a number of plausible magnitude (decimal exponent at most " +
                             std::to_string(kMaxDecimalExponent) + ")",
                  "'" + s_.substr(start, pos_ - start) + "...'");
        }
      }
      if (negative) exponent = -exponent;
    }
    const long power10 = exponent - scale;
    const GiNaC::numeric ten(10);
    const GiNaC::numeric value =
        power10 >= 0 ? mantissa * ten.power(power10) : mantissa / ten.power(-power10);
    return Value{value, number_digits(value), 0};
  }

  // An optional angle unit after a number or a parenthesised group.
  Value with_unit(const Value& value) {
    const std::size_t save = pos_;
    skip_space();
    if (!is_ident_start(peek())) {
      pos_ = save;
      return value;
    }
    const std::size_t at = pos_;
    const std::string unit = read_ident_at(at);
    if (unit == "deg") {
      pos_ += unit.size();
      return Value{value.ex * GiNaC::Pi / 180, sum(value.digits, 3), value.degree};
    }
    if (unit == "rad") {
      pos_ += unit.size();
      return value;
    }
    if (symbols_.table.count(unit) != 0 || is_function(unit) || unit == "pi") {
      fail_at(at, "an operator or an angle unit (deg or rad); write '*' to multiply",
              "'" + unit + "'");
    }
    fail_at(at, "an angle unit (deg or rad)", "'" + unit + "'");
  }

  Value name() {
    const std::size_t at = pos_;
    const std::string id = read_ident_at(at);
    pos_ += id.size();
    if (is_function(id)) {
      skip_space();
      if (peek() != '(') fail("'(' after the function " + id, describe_here());
      ++pos_;
      const Value arg = expr();
      skip_space();
      if (peek() != ')') fail("')' closing " + id + "(", describe_here());
      ++pos_;
      // sqrt is a power 1/2; the others evaluate exactly only at trivial points (exp(0) = 1).
      return guarded(at, arg.digits, arg.degree, [&] { return apply_function(id, arg.ex); });
    }
    if (id == "pi") return Value{GiNaC::Pi, 0, 0};
    if (id == "deg" || id == "rad") {
      fail_at(at, "a number before the unit " + id + " (e.g. 90" + id + ")", "'" + id + "' alone");
    }
    auto it = symbols_.table.find(id);
    if (it == symbols_.table.end()) fail_at(at, expected_parameter(id), "unknown symbol '" + id + "'");
    used_.insert(id);
    return Value{it->second, 0, 1};
  }

  std::string expected_parameter(const std::string& id) const {
    const auto& names = symbols_.names;
    if (names.empty()) return "a number (the spec declares no parameters)";
    std::string list;
    const std::size_t shown = std::min<std::size_t>(names.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + names[i];
    if (shown < names.size()) list += ", …";
    std::string text = "a parameter (" + list + ")";
    const std::string hint = closest_match(id, names);
    if (!hint.empty()) text += "; did you mean '" + hint + "'?";
    return text;
  }

  const std::string& s_;
  const ExprSymbols& symbols_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::set<std::string> used_;
};

}  // namespace

std::size_t number_digits(const GiNaC::numeric& x) {
  if (!x.is_rational()) return x.is_real() ? 20 : 40;
  // Bits to decimal digits: log10(2) < 0.30103; one more digit for each of the two parts.
  const auto decimal = [](const GiNaC::numeric& n) {
    const long bits = n.is_zero() ? 0 : n.int_length();
    return static_cast<std::size_t>(static_cast<double>(bits) * 0.30103) + 1;
  };
  return decimal(x.numer()) + decimal(x.denom());
}

ParsedExpr parse_expression(const std::string& text, const ExprSymbols& symbols) {
  return Parser(text, symbols).parse();
}

bool is_reserved_name(const std::string& name) {
  return is_function(name) || name == "pi" || name == "deg" || name == "rad";
}

bool is_identifier(const std::string& text) {
  if (text.empty() || !is_ident_start(text[0])) return false;
  return std::all_of(text.begin(), text.end(), is_ident_char);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
      diagonal = up;
    }
  }
  return row[b.size()];
}

namespace {

// The Levenshtein distance when it is at most `limit`, else limit + 1. Only the diagonal band
// |i - j| <= limit of the table is computed: O((limit + 1) · |a|) time, O(|b|) memory.
std::size_t bounded_edit_distance(const std::string& a, const std::string& b, std::size_t limit) {
  const std::size_t out = limit + 1;
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > limit) return out;
  std::vector<std::size_t> prev(b.size() + 2, out), cur(b.size() + 2, out);
  for (std::size_t j = 0; j <= std::min(b.size(), limit); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    const std::size_t lo = i > limit ? i - limit : 0;
    const std::size_t hi = std::min(b.size(), i + limit);
    if (lo == 0) cur[0] = std::min(i, out);
    else cur[lo - 1] = out;
    for (std::size_t j = std::max<std::size_t>(lo, 1); j <= hi; ++j) {
      const std::size_t substitute = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitute, out});
    }
    cur[hi + 1] = out;  // read as prev[hi + 1] by the next row
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    // Only distances up to 2 can be suggested: the banded distance gives them exactly (and
    // 3 for anything farther) in time linear in the word's length.
    const std::size_t d = bounded_edit_distance(word, c, 2);
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // Plausible typo: at most 2 edits, and fewer edits than either word has characters.
  const std::size_t shorter = std::min(word.size(), best.size());
  return !best.empty() && best_distance <= 2 && best_distance < shorter ? best : "";
}

}  // namespace furuta::detail
