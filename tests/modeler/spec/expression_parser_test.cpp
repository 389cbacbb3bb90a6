// The spec expression language: exact numbers, units, precedence, functions, errors.
#include "furuta/modeler/expression_parser.hpp"

#include <gtest/gtest.h>

namespace furuta::detail {
namespace {

class ExpressionParserTest : public ::testing::Test {
 protected:
  ExpressionParserTest() {
    symbols.add("m1", m1);
    symbols.add("a0", a0);
  }

  GiNaC::ex parse(const std::string& text) const { return parse_expression(text, symbols).value; }

  ExprError error_of(const std::string& text) const {
    try {
      parse_expression(text, symbols);
    } catch (const ExprError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for '" << text << "'";
    return ExprError{};
  }

  static bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

  GiNaC::symbol m1{"m1"}, a0{"a0"};
  ExprSymbols symbols;
};

TEST_F(ExpressionParserTest, DecimalsAreExactRationals) {
  const GiNaC::ex kt = parse("0.03757");
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(kt));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(kt).is_rational());
  EXPECT_TRUE(kt.is_equal(GiNaC::numeric(3757, 100000)));
  EXPECT_TRUE(parse("1e-6").is_equal(GiNaC::numeric(1, 1000000)));
  EXPECT_TRUE(parse("2.5E3").is_equal(GiNaC::numeric(2500)));
  EXPECT_TRUE(parse(".5").is_equal(GiNaC::numeric(1, 2)));
  EXPECT_TRUE(parse("12e+2").is_equal(GiNaC::numeric(1200)));
  EXPECT_TRUE(parse("123456789012345678901234567890")
                  .is_equal(GiNaC::numeric("123456789012345678901234567890")));
}

TEST_F(ExpressionParserTest, AngleUnits) {
  EXPECT_TRUE(parse("-90deg").is_equal(-GiNaC::Pi / 2));
  EXPECT_TRUE(parse("90 deg").is_equal(GiNaC::Pi / 2));
  EXPECT_TRUE(parse("1.5rad").is_equal(GiNaC::numeric(3, 2)));
  EXPECT_TRUE(parse("(45 + 45)deg").is_equal(GiNaC::Pi / 2));
  EXPECT_TRUE(parse("sin(30deg)").is_equal(GiNaC::numeric(1, 2)));
}

TEST_F(ExpressionParserTest, PrecedenceAndAssociativity) {
  EXPECT_TRUE(parse("1 + 2*3").is_equal(7));
  EXPECT_TRUE(parse("2^3^2").is_equal(512));   // right-associative
  EXPECT_TRUE(parse("2**3**2").is_equal(512)); // ** is ^
  EXPECT_TRUE(parse("-2^2").is_equal(-4));     // -(2^2)
  EXPECT_TRUE(parse("2^-1").is_equal(GiNaC::numeric(1, 2)));
  EXPECT_TRUE(parse("8/4/2").is_equal(1));     // left-associative
  EXPECT_TRUE(parse("10 - 4 - 3").is_equal(3));
  EXPECT_TRUE(parse("--3").is_equal(3));
  EXPECT_TRUE(same(parse("m1*(2*a0)^2/12"), m1 * a0 * a0 / 3));
}

TEST_F(ExpressionParserTest, FunctionsConstantsAndParameters) {
  EXPECT_TRUE(parse("pi").is_equal(GiNaC::Pi));
  EXPECT_TRUE(parse("cos(pi)").is_equal(-1));
  EXPECT_TRUE(parse("sqrt(4)").is_equal(2));
  EXPECT_TRUE(parse("exp(0) + log(1)").is_equal(1));
  EXPECT_TRUE(parse("tan(a0)").is_equal(GiNaC::tan(a0)));
  const ParsedExpr p = parse_expression("a0 - m1 + a0", symbols);
  EXPECT_EQ(p.used, (std::set<std::string>{"a0", "m1"}));
  EXPECT_TRUE(same(p.value, 2 * a0 - m1));
}

TEST_F(ExpressionParserTest, UnknownUnit) {
  const ExprError e = error_of("90dgr");
  EXPECT_EQ(e.offset, 2u);
  EXPECT_EQ(e.expected, "an angle unit (deg or rad)");
  EXPECT_EQ(e.found, "'dgr'");
  EXPECT_EQ(error_of("3 kg").found, "'kg'");
  EXPECT_EQ(error_of("90grad").found, "'grad'");
  // A parameter right after a number: implicit multiplication is not supported.
  const ExprError implicit = error_of("2 a0");
  EXPECT_EQ(implicit.offset, 2u);
  EXPECT_NE(implicit.expected.find("'*'"), std::string::npos);
}

TEST_F(ExpressionParserTest, UnknownSymbol) {
  const ExprError e = error_of("m1 + m3");
  EXPECT_EQ(e.offset, 5u);
  EXPECT_EQ(e.found, "unknown symbol 'm3'");
  EXPECT_EQ(e.expected.rfind("a parameter (m1, a0)", 0), 0u) << e.expected;
  EXPECT_NE(e.expected.find("did you mean 'm1'?"), std::string::npos);
}

TEST_F(ExpressionParserTest, SyntaxErrorsPointAtTheProblem) {
  EXPECT_EQ(error_of("a0 +* 2").offset, 4u);
  EXPECT_EQ(error_of("(a0 + 1").offset, 7u);
  EXPECT_EQ(error_of("(a0 + 1").expected, "')'");
  const ExprError extra = error_of("a0 + 1)");
  EXPECT_EQ(extra.offset, 6u);
  EXPECT_EQ(extra.found, "')'");
  EXPECT_EQ(error_of("").found, "nothing");
  EXPECT_EQ(error_of("sin 3").offset, 4u);
  EXPECT_EQ(error_of("1 +").found, "the end of the expression");
  EXPECT_EQ(error_of("deg").found, "'deg' alone");
  EXPECT_EQ(error_of("a0 $ 2").offset, 3u);
}

// Generated code has constant powers only: a parameter in an exponent is an error at the
// exponent (it used to pass the parser and crash code generation).
TEST_F(ExpressionParserTest, ParameterInAnExponentIsAnError) {
  const ExprError e = error_of("2^a0");
  EXPECT_EQ(e.offset, 2u);
  EXPECT_EQ(e.found, "'a0'");
  EXPECT_NE(e.expected.find("number"), std::string::npos);
  EXPECT_EQ(error_of("a0 ^ (m1 + 1)").offset, 5u);  // at the exponent, past the spaces
  EXPECT_EQ(error_of("a0**m1").offset, 4u);
  EXPECT_TRUE(same(parse("a0^(1/2)"), GiNaC::sqrt(a0)));  // constant powers still work
  EXPECT_TRUE(same(parse("m1^2^2"), GiNaC::pow(m1, 4)));
}

TEST_F(ExpressionParserTest, UndefinedOperations) {
  const ExprError div = error_of("1/(2 - 2)");
  EXPECT_EQ(div.offset, 1u);
  EXPECT_NE(div.found.find("undefined"), std::string::npos);
  EXPECT_EQ(error_of("log(0)").offset, 0u);
  EXPECT_EQ(error_of("10^100000").offset, 2u);
  EXPECT_EQ(error_of("1e999999").offset, 0u);
}

TEST(Names, IdentifiersReservedAndSuggestions) {
  EXPECT_TRUE(is_identifier("m_1"));
  EXPECT_TRUE(is_identifier("_x"));
  EXPECT_FALSE(is_identifier("1m"));
  EXPECT_FALSE(is_identifier("a-b"));
  EXPECT_FALSE(is_identifier(""));
  for (const char* name : {"pi", "sin", "cos", "tan", "sqrt", "exp", "log", "deg", "rad"})
    EXPECT_TRUE(is_reserved_name(name)) << name;
  EXPECT_FALSE(is_reserved_name("g"));
  EXPECT_EQ(edit_distance("mas", "mass"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_match("mas", {"mass", "com", "inertia"}), "mass");
  EXPECT_EQ(closest_match("intertia", {"mass", "com", "inertia"}), "inertia");
  EXPECT_EQ(closest_match("zzz", {"mass", "com", "inertia"}), "");
}

}  // namespace
}  // namespace furuta::detail
