// Deterministic polynomials: one order whatever GiNaC's, merging, factored printing.
#include "furuta/modeler/poly.hpp"

#include <gtest/gtest.h>

namespace furuta {
namespace {

struct Table {
  GiNaC::symbol m2{"m2"}, a0{"a0"}, l1{"l1"}, m3{"m3"}, a1{"a1"}, s{"s"}, c{"c"}, v{"v"};
  VarTable t;
  Table() {
    int i = 0;
    for (const GiNaC::symbol* p : {&m2, &a0, &l1, &m3, &a1}) {
      Var var;
      var.kind = VarKind::kParameter;
      var.index = i++;
      var.symbol = *p;
      var.text = p->get_name();
      var.latex = p->get_name();
      t.add(var);
    }
    add(VarKind::kSin, s, "sin(theta2)", "\\sin", "\\theta_{2}");
    add(VarKind::kCos, c, "cos(theta2)", "\\cos", "\\theta_{2}");
    add(VarKind::kVelocity, v, "dtheta2", "", "\\dot{\\theta}_{2}");
  }
  void add(VarKind kind, const GiNaC::symbol& sym, const std::string& text,
           const std::string& fn, const std::string& latex) {
    Var var;
    var.kind = kind;
    var.symbol = sym;
    var.text = text;
    var.latex_fn = fn;
    var.latex = latex;
    t.add(var);
  }
};

TEST(Poly, OneOrderWhateverTheConstruction) {
  Table T;
  const GiNaC::ex a = T.a0 * T.m2 * T.c + T.s * T.s * T.m3 - 3 * T.v;
  const GiNaC::ex b = -3 * T.v + T.m3 * pow(T.s, 2) + T.c * T.m2 * T.a0;
  EXPECT_EQ(to_text(to_poly(a, T.t), T.t), to_text(to_poly(b, T.t), T.t));
  EXPECT_EQ(to_text(to_poly(a, T.t), T.t), "-3*dtheta2 + m2*a0*cos(theta2) + m3*sin(theta2)^2");
}

TEST(Poly, MergesAndDropsZeros) {
  Table T;
  const Poly p = to_poly(T.m2 * T.s + T.s * T.m2 - 2 * T.m2 * T.s + T.a0, T.t);
  ASSERT_EQ(p.terms.size(), 1u);
  EXPECT_EQ(to_text(p, T.t), "a0");
  EXPECT_TRUE(to_poly(T.s - T.s, T.t).is_zero());
}

TEST(Poly, GroupedPrintingFactorsTheCoefficient) {
  Table T;
  const GiNaC::ex h12 = -T.a0 * T.m2 * T.l1 * T.c - T.m3 * T.a0 * T.a1 * T.c;
  EXPECT_EQ(to_text(to_poly(h12, T.t), T.t, is_state_kind), "-a0*(m2*l1 + m3*a1)*cos(theta2)");
  const GiNaC::ex e = GiNaC::numeric(1, 2) * T.m2 * pow(T.v, 2) + T.m2 * T.a0;
  EXPECT_EQ(to_text(to_poly(e, T.t), T.t, is_state_kind), "m2*a0 + 1/2*m2*dtheta2^2");
  EXPECT_EQ(to_latex(to_poly(T.m2 * pow(T.s, 2), T.t), T.t, is_state_kind), "m2 \\sin^{2} \\theta_{2}");
}

TEST(Poly, UnknownSymbolsAreRejected) {
  Table T;
  GiNaC::symbol stranger("x");
  EXPECT_THROW(to_poly(T.m2 * stranger, T.t), std::invalid_argument);
  // A state variable may not hide inside a function.
  EXPECT_THROW(to_poly(GiNaC::sqrt(T.s + 1), T.t), std::invalid_argument);
}

TEST(Poly, NonPolynomialParameterPartsBecomeAtoms) {
  Table T;
  const Poly p = to_poly(GiNaC::sqrt(T.m2) * T.s + GiNaC::cos(T.a0), T.t);
  EXPECT_EQ(p.terms.size(), 2u);
  EXPECT_EQ(to_text(p, T.t), "cos(a0) + pow(m2,0.5)*sin(theta2)");
}

// tanh of the velocities (the smooth sign of Coulomb friction) is a state variable of its own;
// tanh of an angle or of a velocity mixed with an angle is not.
TEST(Poly, TanhOfVelocitiesIsASmoothSignVariable) {
  Table T;
  const GiNaC::ex s = GiNaC::tanh(T.v / T.a1);
  const Poly p = to_poly(-T.m2 * s + T.m2 * T.v, T.t);
  ASSERT_EQ(p.terms.size(), 2u);
  int sign_var = -1;
  for (const Term& t : p.terms)
    for (const Factor& f : t.factors)
      if (T.t[f.var].kind == VarKind::kSmoothSign) sign_var = f.var;
  ASSERT_GE(sign_var, 0);
  EXPECT_TRUE(is_state_kind(VarKind::kSmoothSign));
  EXPECT_EQ(T.t[sign_var].text, "tanh(a1^(-1)*dtheta2)");
  EXPECT_EQ(T.t[sign_var].function, "tanh");
  // Its derivative (1 − tanh²)/v is a polynomial in the same variable, found again by key.
  const Poly d = to_poly(s.diff(T.v), T.t);
  EXPECT_EQ(to_text(d, T.t), "a1^(-1) - a1^(-1)*tanh(a1^(-1)*dtheta2)^2");
  EXPECT_THROW(to_poly(GiNaC::tanh(T.s), T.t), std::invalid_argument);
  EXPECT_THROW(to_poly(GiNaC::tanh(T.v + T.s), T.t), std::invalid_argument);
  // tanh of parameters stays an atom.
  EXPECT_EQ(T.t[to_poly(GiNaC::tanh(T.a0), T.t).terms[0].factors[0].var].kind, VarKind::kAtom);
}

}  // namespace
}  // namespace furuta
