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
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace furuta::detail {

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
