// Private: the expression language of spec files, parsed into exact GiNaC expressions.
//
// Grammar (recursive descent, usual precedence, ^ right-associative and binding tighter
// than unary minus, so -a^2 = -(a^2)):
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := postfix (('^' | '**') unary)?
//   postfix := number [unit] | '(' expr ')' [unit] | NAME '(' expr ')' | NAME
//   unit    := 'deg' | 'rad'          (after a number or a parenthesised group, spaces allowed)
// Numbers (123, 0.03757, 1e-6, .5) become exact rationals; deg multiplies by Pi/180.
// Functions: sin cos tan sqrt exp log; constant: pi. Other names must be parameters.
//
// Cost: an expression is read in one pass, each character once; the recursion is at most
// kMaxExpressionDepth levels deep. Exact arithmetic on numbers is bounded by kMaxNumberDigits:
// every operation carries an upper bound on the decimal digits (numerator and denominator
// together) of the numbers it can produce, and an operation whose bound passes the limit is
// refused before GiNaC computes it (docs/spec-format.md, "Limits").
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace furuta::detail {

/// The longest expression text, in characters (the examples' longest is under 20).
inline constexpr std::size_t kMaxExpressionLength = 1000;
/// The deepest nesting: each '(' , function call, unary sign and exponent opens a level.
inline constexpr int kMaxExpressionDepth = 100;
/// The most digits a number literal may have before its exponent (123.456 has 6).
inline constexpr std::size_t kMaxLiteralDigits = 100;
/// The largest decimal exponent of a literal in magnitude (1e400; a double ends near 1e308).
inline constexpr long kMaxDecimalExponent = 400;
/// The largest numeric exponent of a power in magnitude, including powers of powers
/// ((x^2)^1000 is x^2000).
inline constexpr long kMaxPower = 1024;
/// The most decimal digits (numerator and denominator together) of an exact number that an
/// expression may produce, including intermediate results (10^1000 has 1001, 0.03757^1024
/// about 10,240).
inline constexpr std::size_t kMaxNumberDigits = 30000;

/// Upper bound on the decimal digits of an exact number: those of its numerator plus those
/// of its denominator (a floating-point number counts as 20). Linear in the number's size.
std::size_t number_digits(const GiNaC::numeric& x);

/// A syntax or symbol error at a byte offset of the expression text.
struct ExprError {
  std::size_t offset = 0;  ///< 0-based offset into the parsed text
  std::string expected;
  std::string found;
};

/// The names an expression may use: parameters, in declaration order (for messages).
struct ExprSymbols {
  std::vector<std::string> names;
  std::map<std::string, GiNaC::ex> table;

  void add(const std::string& name, const GiNaC::ex& value) {
    names.push_back(name);
    table.emplace(name, value);
  }
};

struct ParsedExpr {
  GiNaC::ex value;
  std::set<std::string> used;  ///< parameter names referenced
};

/// Parses `text`; throws ExprError on a syntax error, an unknown name, an unknown unit or an
/// undefined operation on numbers (division by zero, log(0), ...).
ParsedExpr parse_expression(const std::string& text, const ExprSymbols& symbols);

/// Names reserved by the expression language (functions, constants, units).
bool is_reserved_name(const std::string& name);

/// True for [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(const std::string& text);

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace furuta::detail
