// The spec expression language: a small recursive-descent parser producing exact GiNaC
// expressions (see expression_parser.hpp for the grammar).
#include "furuta/modeler/expression_parser.hpp"

#include <algorithm>
#include <cctype>
#include <exception>
#include <functional>

namespace furuta::detail {
namespace {

const char* const kFunctions[] = {"sin", "cos", "tan", "sqrt", "exp", "log"};
constexpr int kMaxDepth = 200;             // nesting limit (parentheses, unary signs)
constexpr long kMaxDecimalExponent = 400;  // 1e400 is already far beyond any physical value
constexpr long kMaxPower = 1024;           // numeric exponents beyond this are refused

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

class Parser {
 public:
  Parser(const std::string& text, const ExprSymbols& symbols) : s_(text), symbols_(symbols) {}

  ParsedExpr parse() {
    skip_space();
    if (at_end()) fail("an expression", "nothing");
    GiNaC::ex value = expr();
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
  GiNaC::ex guarded(std::size_t at, const std::function<GiNaC::ex()>& op) const {
    try {
      return op();
    } catch (const std::exception& e) {
      fail_at(at, "an expression with a defined value", std::string("an undefined operation (") + e.what() + ")");
    }
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth) p_.fail("an expression nested less deeply", "too many nested levels");
    }
    ~DepthGuard() { --p_.depth_; }
    Parser& p_;
  };

  GiNaC::ex expr() {
    GiNaC::ex value = term();
    for (;;) {
      skip_space();
      const char c = peek();
      if (c != '+' && c != '-') return value;
      const std::size_t at = pos_++;
      GiNaC::ex rhs = term();
      value = guarded(at, [&] { return c == '+' ? value + rhs : value - rhs; });
    }
  }

  GiNaC::ex term() {
    GiNaC::ex value = unary();
    for (;;) {
      skip_space();
      const char c = peek();
      if ((c != '*' && c != '/') || (c == '*' && peek(1) == '*')) return value;
      const std::size_t at = pos_++;
      GiNaC::ex rhs = unary();
      value = guarded(at, [&] { return c == '*' ? value * rhs : value / rhs; });
    }
  }

  GiNaC::ex unary() {
    DepthGuard guard(*this);
    skip_space();
    const char c = peek();
    if (c == '-' || c == '+') {
      const std::size_t at = pos_++;
      GiNaC::ex operand = unary();
      return c == '-' ? guarded(at, [&] { return -operand; }) : operand;
    }
    return power();
  }

  GiNaC::ex power() {
    GiNaC::ex base = postfix();
    skip_space();
    std::size_t width = peek() == '^' ? 1 : (peek() == '*' && peek(1) == '*') ? 2 : 0;
    if (width == 0) return base;
    const std::size_t at = pos_;
    pos_ += width;
    skip_space();
    const std::size_t exponent_at = pos_;
    GiNaC::ex exponent = unary();  // right-associative, allows 2^-1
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
    return guarded(at, [&] { return GiNaC::pow(base, exponent); });
  }

  GiNaC::ex postfix() {
    skip_space();
    if (at_end()) fail("a number, a parameter or '('", "the end of the expression");
    const char c = peek();
    if (is_digit(c) || (c == '.' && is_digit(peek(1)))) return with_unit(number());
    if (c == '(') {
      ++pos_;
      GiNaC::ex inner = expr();
      skip_space();
      if (peek() != ')') fail("')'", describe_here());
      ++pos_;
      return with_unit(inner);
    }
    if (is_ident_start(c)) return name();
    fail("a number, a parameter or '('", describe_here());
  }

  // An exact rational from the decimal literal at pos_.
  GiNaC::ex number() {
    const std::size_t start = pos_;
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
    return power10 >= 0 ? mantissa * ten.power(power10) : mantissa / ten.power(-power10);
  }

  // An optional angle unit after a number or a parenthesised group.
  GiNaC::ex with_unit(const GiNaC::ex& value) {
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
      return value * GiNaC::Pi / 180;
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

  GiNaC::ex name() {
    const std::size_t at = pos_;
    const std::string id = read_ident_at(at);
    pos_ += id.size();
    if (is_function(id)) {
      skip_space();
      if (peek() != '(') fail("'(' after the function " + id, describe_here());
      ++pos_;
      GiNaC::ex arg = expr();
      skip_space();
      if (peek() != ')') fail("')' closing " + id + "(", describe_here());
      ++pos_;
      return guarded(at, [&] { return apply_function(id, arg); });
    }
    if (id == "pi") return GiNaC::Pi;
    if (id == "deg" || id == "rad") {
      fail_at(at, "a number before the unit " + id + " (e.g. 90" + id + ")", "'" + id + "' alone");
    }
    auto it = symbols_.table.find(id);
    if (it == symbols_.table.end()) fail_at(at, expected_parameter(id), "unknown symbol '" + id + "'");
    used_.insert(id);
    return it->second;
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

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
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
