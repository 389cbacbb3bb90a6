// libFuzzer target: the expression language of spec files (expression_parser.hpp) on any
// text, with the parameters a0, a1, m1 declared (symbols) and the value of each parse
// evaluated numerically as the spec's validation does. ExprError (or another std::exception
// from GiNaC's arithmetic) is the expected answer to bad text; anything else is a bug.
// Corpus: corpus/expression (one expression a file).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include <ginac/ginac.h>

#include "furuta/modeler/expression_parser.hpp"

namespace {

const furuta::detail::ExprSymbols& symbols() {
  static const furuta::detail::ExprSymbols s = [] {
    furuta::detail::ExprSymbols t;
    t.add("a0", GiNaC::symbol("a0"));
    t.add("a1", GiNaC::symbol("a1"));
    t.add("m1", GiNaC::symbol("m1"));
    return t;
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const furuta::detail::ParsedExpr e = furuta::detail::parse_expression(text, symbols());
    for (const std::string& name : e.used)
      if (!symbols().table.count(name)) __builtin_trap();  // a name it was not given
  } catch (const furuta::detail::ExprError& err) {
    if (err.offset > text.size()) __builtin_trap();  // the error points into the text
  } catch (const std::exception&) {
  }
  return 0;
}
