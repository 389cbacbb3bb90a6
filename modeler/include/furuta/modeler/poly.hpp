// Deterministic sparse polynomials over the modeler's variables.
//
// GiNaC orders the terms of sums and products by hash values that change from run to run,
// so nothing a user sees (printed equations, generated code) is taken from GiNaC's term
// order. Derived expressions are converted to Poly: a sum of terms coef · Π var^exp with
// terms and factors in one fixed order (graded lexicographic over a variable order fixed by
// the spec: parameters, atoms, sines and cosines, velocities, inputs). Exponents are
// integers (negative only for single variables). Non-polynomial parts that hold no state
// (e.g. cos(tilt) for a symbolic DH angle, sqrt(k)) become *atoms*: variables defined by a
// function of polynomials, ordered by their canonical text.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace furuta {

enum class VarKind : int {
  kParameter = 0,     ///< a spec parameter (index = position in the spec)
  kAtom = 1,          ///< a non-polynomial function of parameters
  kConstantSin = 2,   ///< sin of a constant angle (TrigBasis::constants(), index)
  kConstantCos = 3,   ///< cos of a constant angle
  kSin = 4,           ///< sin ψ of a cumulative angle (index = angle)
  kCos = 5,           ///< cos ψ
  kJointSin = 6,      ///< sin φ of a joint angle (index = joint)
  kJointCos = 7,      ///< cos φ
  kVelocity = 8,      ///< q̇_k (index = joint)
  kInput = 9,         ///< u_j (index = input)
  kTemp = 10,         ///< an intermediate of generated code
  /// tanh of a polynomial in the velocities: the smooth sign tanh(q̇_k / v_k) of Coulomb
  /// friction (SymbolicModel::Q). A state variable; its definition is `args[0]`, its order
  /// the canonical text, as for atoms.
  kSmoothSign = 11,
};

struct Poly;

struct Factor {
  int var = 0;
  int exp = 1;
  bool operator==(const Factor& o) const { return var == o.var && exp == o.exp; }
};

struct Term {
  GiNaC::numeric coef;
  std::vector<Factor> factors;  ///< sorted by variable order, no zero exponents
};

/// A polynomial; terms sorted (graded lexicographic), merged, no zero coefficients.
struct Poly {
  std::vector<Term> terms;
  bool is_zero() const { return terms.empty(); }
};

struct Var {
  VarKind kind = VarKind::kParameter;
  int index = 0;
  GiNaC::ex symbol;          ///< the GiNaC symbol standing for it (atoms: none)
  std::string text;          ///< plain-text spelling, e.g. "sin(theta2+theta3)", "m2"
  std::string latex_fn;      ///< sin/cos: "\sin"; others: ""
  std::string latex;         ///< LaTeX spelling (sin/cos: the argument, e.g. "\theta_{2}")
  std::string key;           ///< atoms: canonical text used for ordering
  // Atom definition: function(args...) or pow(args[0], exponent).
  std::string function;
  std::vector<Poly> args;
  GiNaC::numeric exponent;
};

/// The variables that polynomials refer to, and the fixed order among them.
class VarTable {
 public:
  /// Registers a symbol; returns its id.
  int add(const Var& v);
  /// Id of a symbol, or −1.
  int find(const GiNaC::ex& symbol) const;
  const Var& operator[](int id) const { return vars_[id]; }
  int size() const { return static_cast<int>(vars_.size()); }
  /// The fixed variable order: kind, then index (atoms: canonical text).
  bool less(int a, int b) const;
  /// Finds or creates the atom with this definition.
  int atom(const std::string& function, std::vector<Poly> args, const GiNaC::numeric& exponent);
  /// Finds or creates the kSmoothSign variable tanh(arg).
  int smooth_sign(Poly arg);

 private:
  std::vector<Var> vars_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> by_symbol_;
  std::map<std::string, int> by_key_;
};

/// Converts an expression (expanded here) to a Poly. Symbols must be registered; anything
/// non-polynomial free of registered state symbols becomes an atom; tanh of an expression of
/// the velocities (and parameters) becomes a kSmoothSign variable. Throws
/// std::invalid_argument for unregistered symbols or state variables inside another function
/// (or inside tanh together with angles or inputs).
Poly to_poly(const GiNaC::ex& e, VarTable& table);

Poly poly_add(const Poly& a, const Poly& b, const VarTable& table);
Poly poly_mul(const Poly& a, const Poly& b, const VarTable& table);
Poly poly_constant(const GiNaC::numeric& c);

/// Plain text, e.g. "I1+m2*a0^2+(I2+m2*l1^2)*sin(theta2)^2".
/// `is_group_var(var)` selects the variables that terms are grouped by (the state); the
/// other factors form each group's coefficient, printed with its common monomial factor and
/// sign taken out. With no grouping every term prints on its own.
using VarPredicate = bool (*)(VarKind);
std::string to_text(const Poly& p, const VarTable& table, VarPredicate is_group_var = nullptr);
std::string to_latex(const Poly& p, const VarTable& table, VarPredicate is_group_var = nullptr);

/// Rough cost of evaluating p: multiplications plus additions of the expanded form.
int poly_cost(const Poly& p);

/// True for sin/cos/velocity/input/smooth-sign variables (the state part of a term).
bool is_state_kind(VarKind k);

}  // namespace furuta
