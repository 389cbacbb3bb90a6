#include "slp_builder.hpp"

#include <algorithm>
#include <stdexcept>

namespace furuta {

using GiNaC::ex;

SlpBuilder::SlpBuilder(const SymbolicModel& model, const CodegenOptions& options, Slp& slp)
    : model_(model), options_(options), slp_(slp), table_(make_var_table(model)) {
  if (options_.bake_parameters) values_ = exact_parameter_values(model.spec);
}

int SlpBuilder::build(const ex& e) {
  const ex x = options_.bake_parameters ? e.subs(values_) : e;
  const bool choose = options_.basis == CodegenOptions::Basis::kAuto;
  Poly p = options_.basis == CodegenOptions::Basis::kJoint
               ? to_poly(model_.basis.to_joint_basis(x), table_)
               : best_basis_poly(x, model_, table_, choose);
  return build_poly(p);
}

// Level 1: each distinct state monomial gets a coefficient polynomial in the parameters,
// evaluated by Horner's scheme over the parameters (numbers as leaves). Level 2: Horner's
// scheme over the state variables with those coefficient nodes as leaves.
int SlpBuilder::build_poly(const Poly& p) {
  std::vector<std::pair<std::vector<Factor>, std::vector<Term>>> groups;
  for (const Term& t : p.terms) {
    std::vector<Factor> state, rest;
    for (const Factor& f : t.factors) (is_state_kind(table_[f.var].kind) ? state : rest).push_back(f);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& g) { return g.first == state; });
    if (it == groups.end()) {
      groups.push_back({state, {}});
      it = groups.end() - 1;
    }
    it->second.push_back(Term{t.coef, rest});
  }
  std::vector<HTerm> state_terms;
  for (auto& [state, coef_terms] : groups)
    state_terms.push_back(HTerm{state, coefficient(coef_terms)});
  return horner(state_terms);
}

// c · P with P primitive (integer coefficients without common factor, positive leading
// term), so that ±2(I2 + m2 l1²) and I2 + m2 l1² share the node of I2 + m2 l1².
int SlpBuilder::coefficient(const std::vector<Term>& terms) {
  GiNaC::numeric content = terms.front().coef;
  bool rational = true;
  for (const Term& t : terms) rational = rational && t.coef.is_rational();
  if (rational) {
    GiNaC::numeric num = 0, den = 1;
    for (const Term& t : terms) {
      num = GiNaC::gcd(num, t.coef.numer());
      den = GiNaC::lcm(den, t.coef.denom());
    }
    content = terms.front().coef < 0 ? -num / den : num / den;
  }
  std::vector<HTerm> primitive;
  for (const Term& t : terms)
    primitive.push_back(HTerm{t.factors, slp_.constant((t.coef / content).to_double())});
  // Nodes are created in a fixed order (never two in one call's arguments, whose order of
  // evaluation C++ leaves to the compiler): the same spec gives the same bytes everywhere.
  const int rest = horner(primitive);
  return slp_.mul(slp_.constant(content.to_double()), rest);
}

int SlpBuilder::horner(std::vector<HTerm> terms) {
  if (terms.empty()) return slp_.constant(0);
  // The variable present in most terms (ties: the first in the table's order).
  std::map<int, int> count;
  for (const HTerm& t : terms)
    for (const Factor& f : t.factors)
      if (f.exp > 0) ++count[f.var];
  int best = -1, best_count = 0;
  for (const auto& [var, c] : count) {
    if (c < 2) continue;
    if (best < 0 || c > best_count || (c == best_count && table_.less(var, best)))
      best = var, best_count = c;
  }
  if (best < 0) {
    int sum = slp_.constant(0);
    for (const HTerm& t : terms) {
      // A copy: monomial() and constant() add nodes, which may move the node storage.
      const SlpNode c = slp_.node(t.coef);
      if (c.op == Op::kConst && c.value < 0) {
        const int m = monomial(t.factors);
        sum = slp_.sub(sum, slp_.mul(slp_.constant(-c.value), m));
      } else {
        sum = slp_.add(sum, slp_.mul(t.coef, monomial(t.factors)));
      }
    }
    return sum;
  }
  std::vector<HTerm> with, without;
  for (HTerm& t : terms) {
    auto it = std::find_if(t.factors.begin(), t.factors.end(),
                           [&](const Factor& f) { return f.var == best && f.exp > 0; });
    if (it == t.factors.end()) {
      without.push_back(std::move(t));
      continue;
    }
    if (--it->exp == 0) t.factors.erase(it);
    with.push_back(std::move(t));
  }
  const int rest = horner(std::move(with));
  const int inner = slp_.mul(var_node(best), rest);
  if (without.empty()) return inner;
  return slp_.add(horner(std::move(without)), inner);
}

int SlpBuilder::monomial(const std::vector<Factor>& factors) {
  int m = slp_.constant(1);
  for (const Factor& f : factors) m = slp_.mul(m, power(f.var, f.exp));
  return m;
}

int SlpBuilder::power(int var, int exp) {
  if (exp == 1) return var_node(var);
  auto key = std::make_pair(var, exp);
  auto it = powers_.find(key);
  if (it != powers_.end()) return it->second;
  int node;
  if (exp < 0) {
    const int p = power(var, -exp);
    node = slp_.div(slp_.constant(1), p);
  } else if (exp % 2 == 0) {
    const int half = power(var, exp / 2);
    node = slp_.mul(half, half);
  } else {
    const int v = var_node(var);
    node = slp_.mul(power(var, exp - 1), v);
  }
  powers_[key] = node;
  return node;
}

int SlpBuilder::angle_node(const ex& angle) {
  const ex a = options_.bake_parameters ? angle.subs(values_) : angle;
  return build_poly(to_poly(a, table_));
}

int SlpBuilder::trig_pair(bool cumulative, int index, bool want_sin) {
  const TrigAngle& a =
      cumulative ? model_.basis.cumulative()[index] : model_.basis.joint_angles()[index];
  if (!cumulative || a.prev < 0) {
    // sin/cos of q_k + offset, one call each (the compiler pairs them into sincos).
    const int k = a.joints.back();
    const int offset = angle_node(a.offset);
    const int arg = slp_.add(q(k), offset);
    return want_sin ? slp_.sin(arg) : slp_.cos(arg);
  }
  // ψ = ψ_prev + gap + φ_k by the addition formulas.
  int s = trig_pair(true, a.prev, true), c = trig_pair(true, a.prev, false);
  if (!a.gap.is_zero()) {
    const int sg = angle_node(GiNaC::sin(a.gap)), cg = angle_node(GiNaC::cos(a.gap));
    const int csg = slp_.mul(c, sg), scg = slp_.mul(s, cg);
    const int s2 = slp_.add(scg, csg);
    const int ssg = slp_.mul(s, sg), ccg = slp_.mul(c, cg);
    const int c2 = slp_.sub(ccg, ssg);
    s = s2, c = c2;
  }
  const int k = a.joints.back();
  const int sk = trig_pair(false, k, true), ck = trig_pair(false, k, false);
  if (want_sin) {
    const int csk = slp_.mul(c, sk), sck = slp_.mul(s, ck);
    return slp_.add(sck, csk);
  }
  const int ssk = slp_.mul(s, sk), cck = slp_.mul(c, ck);
  return slp_.sub(cck, ssk);
}

int SlpBuilder::var_node(int var) {
  auto it = var_nodes_.find(var);
  if (it != var_nodes_.end()) return it->second;
  const Var& v = table_[var];
  int node = -1;
  switch (v.kind) {
    case VarKind::kParameter: {
      const Parameter& par = model_.spec.parameters[v.index];
      if (options_.bake_parameters)
        node = build_poly(to_poly(par.symbol.subs(values_), table_));
      else if (par.derived)
        node = build_poly(to_poly(par.value.value, table_));
      else
        node = slp_.input({SlpInput::Kind::kParameter, v.index, par.name});
      break;
    }
    case VarKind::kAtom: {
      const int arg = build_poly(v.args.at(0));
      const Op op = call_op(v.function);
      node = slp_.call(op, arg, op == Op::kPow ? v.exponent.to_double() : 0.0);
      break;
    }
    case VarKind::kConstantSin:
    case VarKind::kConstantCos: {
      const GiNaC::ex angle = model_.basis.constants()[v.index].offset;
      node = angle_node(v.kind == VarKind::kConstantSin ? GiNaC::sin(angle) : GiNaC::cos(angle));
      break;
    }
    case VarKind::kSin: node = trig_pair(true, v.index, true); break;
    case VarKind::kCos: node = trig_pair(true, v.index, false); break;
    case VarKind::kJointSin: node = trig_pair(false, v.index, true); break;
    case VarKind::kJointCos: node = trig_pair(false, v.index, false); break;
    case VarKind::kVelocity: node = qd(v.index); break;
    case VarKind::kInput: node = u(v.index); break;
    case VarKind::kSmoothSign: {
      const int arg = build_poly(v.args.at(0));
      node = slp_.call(Op::kTanh, arg);
      break;
    }
    case VarKind::kTemp: throw std::logic_error("SlpBuilder: temporary variable in a Poly");
  }
  var_nodes_[var] = node;
  return node;
}

}  // namespace furuta
