#include "furuta/modeler/poly.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace furuta {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// Graded lexicographic order of monomials under the table's variable order.
bool mono_less(const std::vector<Factor>& a, const std::vector<Factor>& b, const VarTable& v) {
  int da = 0, db = 0;
  for (const Factor& f : a) da += f.exp;
  for (const Factor& f : b) db += f.exp;
  if (da != db) return da < db;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (a[i].var != b[i].var) return v.less(a[i].var, b[i].var);
    if (a[i].exp != b[i].exp) return a[i].exp > b[i].exp;
  }
  return a.size() < b.size();
}

void normalize(Poly& p, const VarTable& v) {
  for (Term& t : p.terms)
    std::sort(t.factors.begin(), t.factors.end(),
              [&](const Factor& x, const Factor& y) { return v.less(x.var, y.var); });
  std::sort(p.terms.begin(), p.terms.end(),
            [&](const Term& x, const Term& y) { return mono_less(x.factors, y.factors, v); });
  std::vector<Term> merged;
  for (Term& t : p.terms) {
    if (!merged.empty() && merged.back().factors == t.factors)
      merged.back().coef += t.coef;
    else
      merged.push_back(std::move(t));
  }
  merged.erase(std::remove_if(merged.begin(), merged.end(),
                              [](const Term& t) { return t.coef.is_zero(); }),
               merged.end());
  p.terms = std::move(merged);
}

bool has_symbols(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_symbols(e.op(i))) return true;
  return false;
}

Poly single_var(int id, int exp) {
  Poly p;
  p.terms.push_back(Term{numeric(1), {Factor{id, exp}}});
  return p;
}

Poly poly_pow(const Poly& base, int n, const VarTable& v) {
  Poly r = poly_constant(1);
  for (int i = 0; i < n; ++i) r = poly_mul(r, base, v);
  return r;
}

Poly convert(const ex& e, VarTable& v);

// Atoms hold parameters only: a state variable inside a function or a fractional power
// would leave the polynomial ring.
void require_no_state(const std::vector<Poly>& args, const VarTable& v) {
  for (const Poly& a : args)
    for (const Term& t : a.terms)
      for (const Factor& f : t.factors)
        if (is_state_kind(v[f.var].kind))
          throw std::invalid_argument("to_poly: state variable inside a function or root");
}

// True when p has a state variable and every state variable in it is a velocity.
bool has_velocity_only_state(const Poly& p, const VarTable& v) {
  bool velocity = false;
  for (const Term& t : p.terms)
    for (const Factor& f : t.factors) {
      const VarKind k = v[f.var].kind;
      if (k == VarKind::kVelocity) velocity = true;
      else if (is_state_kind(k)) return false;
    }
  return velocity;
}

Poly convert_power(const ex& e, VarTable& v) {
  const ex base = e.op(0), expo = e.op(1);
  if (GiNaC::is_a<numeric>(expo) && GiNaC::ex_to<numeric>(expo).is_integer()) {
    const int n = GiNaC::ex_to<numeric>(expo).to_int();
    if (n >= 0) return poly_pow(convert(base, v), n, v);
    if (GiNaC::is_a<GiNaC::symbol>(base)) {
      const int id = v.find(base);
      if (id < 0) throw std::invalid_argument("to_poly: unknown symbol in negative power");
      if (is_state_kind(v[id].kind))
        throw std::invalid_argument("to_poly: negative power of a state variable");
      return single_var(id, n);
    }
  }
  std::vector<Poly> args = {convert(base, v)};
  require_no_state(args, v);
  return single_var(v.atom("pow", std::move(args), GiNaC::ex_to<numeric>(expo.evalf())), 1);
}

Poly convert(const ex& e, VarTable& v) {
  if (GiNaC::is_a<numeric>(e)) {
    const numeric n = GiNaC::ex_to<numeric>(e);
    if (!n.is_real()) throw std::invalid_argument("to_poly: complex number");
    return poly_constant(n);
  }
  if (!has_symbols(e)) {
    const ex f = e.evalf();
    if (!GiNaC::is_a<numeric>(f)) throw std::invalid_argument("to_poly: non-numeric constant");
    return poly_constant(GiNaC::ex_to<numeric>(f));
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const int id = v.find(e);
    if (id < 0) {
      std::ostringstream os;
      os << "to_poly: unregistered symbol " << e;
      throw std::invalid_argument(os.str());
    }
    return single_var(id, 1);
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    Poly r;
    for (size_t i = 0; i < e.nops(); ++i) {
      Poly t = convert(e.op(i), v);
      r.terms.insert(r.terms.end(), t.terms.begin(), t.terms.end());
    }
    normalize(r, v);
    return r;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    Poly r = poly_constant(1);
    for (size_t i = 0; i < e.nops(); ++i) r = poly_mul(r, convert(e.op(i), v), v);
    return r;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return convert_power(e, v);
  if (GiNaC::is_a<GiNaC::function>(e)) {
    std::vector<Poly> args;
    for (size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i), v));
    const std::string& name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "tanh" && args.size() == 1 && has_velocity_only_state(args[0], v))
      return single_var(v.smooth_sign(std::move(args[0])), 1);
    require_no_state(args, v);
    return single_var(v.atom(GiNaC::ex_to<GiNaC::function>(e).get_name(), args, 0), 1);
  }
  std::ostringstream os;
  os << "to_poly: unsupported expression " << e;
  throw std::invalid_argument(os.str());
}

// ---- printing ---------------------------------------------------------------------------

std::string number_text(const numeric& n, bool latex) {
  std::ostringstream os;
  if (n.is_rational() && !n.is_integer() && latex) {
    os << "\\frac{" << n.numer() << "}{" << n.denom() << "}";
  } else if (n.is_rational()) {
    os << n;
  } else {
    os.precision(17);
    os << n.to_double();
  }
  return os.str();
}

std::string factor_text(const Var& var, int exp, bool latex) {
  if (!latex) {
    std::string s = var.text;
    if (exp != 1) s += exp < 0 ? "^(" + std::to_string(exp) + ")" : "^" + std::to_string(exp);
    return s;
  }
  if (!var.latex_fn.empty()) {  // \sin^{2}\theta_{2}
    std::string s = var.latex_fn;
    if (exp != 1) s += "^{" + std::to_string(exp) + "}";
    const bool bracket = var.kind == VarKind::kSmoothSign ||  // \tanh(100 \dot{\theta}_{2})
                         var.latex.find('+') != std::string::npos ||
                         var.latex.find('-') != std::string::npos;
    return s + (bracket ? "(" + var.latex + ")"
                    : " " + var.latex);
  }
  std::string base = var.latex;
  if (exp == 1) return base;
  if (base.find('^') != std::string::npos || base.find(' ') != std::string::npos)
    base = "\\left(" + base + "\\right)";
  return base + "^{" + std::to_string(exp) + "}";
}

std::string monomial_text(const std::vector<Factor>& fs, const VarTable& v, bool latex) {
  std::string s;
  for (const Factor& f : fs) {
    if (!s.empty()) s += latex ? " " : "*";
    s += factor_text(v[f.var], f.exp, latex);
  }
  return s;
}

// "coef*mono" with the sign left to the caller (coef given as absolute value).
std::string scaled_text(const numeric& abs_coef, const std::string& mono, bool latex) {
  if (mono.empty()) return number_text(abs_coef, latex);
  if (abs_coef == 1) return mono;
  return number_text(abs_coef, latex) + (latex ? " " : "*") + mono;
}

std::string join_signed(const std::vector<std::pair<bool, std::string>>& parts) {
  if (parts.empty()) return "0";
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool neg = parts[i].first;
    if (i == 0)
      s += (neg ? "-" : "") + parts[i].second;
    else
      s += (neg ? " - " : " + ") + parts[i].second;
  }
  return s;
}

std::string plain_poly_text(const Poly& p, const VarTable& v, bool latex) {
  std::vector<std::pair<bool, std::string>> parts;
  for (const Term& t : p.terms)
    parts.push_back({t.coef < 0, scaled_text(abs(t.coef), monomial_text(t.factors, v, latex),
                                             latex)});
  return join_signed(parts);
}

// Splits the coefficient polynomial c into sign · content · gcd-monomial · rest.
struct Factored {
  bool negative = false;
  numeric content = 1;
  std::vector<Factor> common;
  Poly rest;
};

Factored factor_out(const Poly& c, const VarTable& v) {
  Factored f;
  f.negative = c.terms.front().coef < 0;
  bool all_rational = true;
  for (const Term& t : c.terms) all_rational = all_rational && t.coef.is_rational();
  if (all_rational) {
    numeric num = 0, den = 1;
    for (const Term& t : c.terms) {
      num = GiNaC::gcd(num, t.coef.numer());
      den = GiNaC::lcm(den, t.coef.denom());
    }
    f.content = num / den;
  }
  // Common variables with the minimal positive exponent.
  f.common = c.terms.front().factors;
  for (const Term& t : c.terms) {
    std::vector<Factor> next;
    for (const Factor& a : f.common)
      for (const Factor& b : t.factors)
        if (a.var == b.var && a.exp > 0 && b.exp > 0) next.push_back({a.var, std::min(a.exp, b.exp)});
    f.common = next;
  }
  const numeric scale = f.negative ? -f.content : f.content;
  for (const Term& t : c.terms) {
    Term r{t.coef / scale, {}};
    for (const Factor& fa : t.factors) {
      int e = fa.exp;
      for (const Factor& cm : f.common)
        if (cm.var == fa.var) e -= cm.exp;
      if (e != 0) r.factors.push_back({fa.var, e});
    }
    f.rest.terms.push_back(r);
  }
  normalize(f.rest, v);
  return f;
}

std::string grouped_text(const Poly& p, const VarTable& v, VarPredicate is_group, bool latex) {
  // Group terms by their state part, keeping the groups in monomial order.
  std::vector<std::pair<std::vector<Factor>, Poly>> groups;
  for (const Term& t : p.terms) {
    Term coef{t.coef, {}};
    std::vector<Factor> state;
    for (const Factor& f : t.factors) (is_group(v[f.var].kind) ? state : coef.factors).push_back(f);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& g) { return g.first == state; });
    if (it == groups.end()) {
      groups.push_back({state, Poly{}});
      it = groups.end() - 1;
    }
    it->second.terms.push_back(coef);
  }
  for (auto& g : groups) normalize(g.second, v);
  std::stable_sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
    return mono_less(a.first, b.first, v);
  });
  std::vector<std::pair<bool, std::string>> parts;
  const std::string mul = latex ? " " : "*";
  for (const auto& [state, coef] : groups) {
    if (coef.is_zero()) continue;
    const std::string state_text = monomial_text(state, v, latex);
    if (state.empty()) {  // the constant group prints term by term
      for (const Term& t : coef.terms)
        parts.push_back({t.coef < 0, scaled_text(abs(t.coef), monomial_text(t.factors, v, latex),
                                                 latex)});
      continue;
    }
    const Factored f = factor_out(coef, v);
    std::string s = monomial_text(f.common, v, latex);
    if (f.rest.terms.size() > 1 || !f.rest.terms.front().factors.empty() ||
        f.rest.terms.front().coef != 1) {
      const std::string inner = plain_poly_text(f.rest, v, latex);
      const std::string wrapped =
          f.rest.terms.size() > 1 ? (latex ? "\\left(" + inner + "\\right)" : "(" + inner + ")")
                                  : inner;
      s = s.empty() ? wrapped : s + mul + wrapped;
    }
    s = s.empty() ? state_text : s + mul + state_text;
    parts.push_back({f.negative, scaled_text(f.content, s, latex)});
  }
  return join_signed(parts);
}

}  // namespace

bool is_state_kind(VarKind k) {
  return k == VarKind::kSin || k == VarKind::kCos || k == VarKind::kJointSin ||
         k == VarKind::kJointCos || k == VarKind::kVelocity || k == VarKind::kInput ||
         k == VarKind::kSmoothSign;
}

int VarTable::add(const Var& v) {
  const int id = size();
  vars_.push_back(v);
  if (GiNaC::is_a<GiNaC::symbol>(v.symbol)) by_symbol_[v.symbol] = id;
  return id;
}

int VarTable::find(const ex& symbol) const {
  auto it = by_symbol_.find(symbol);
  return it == by_symbol_.end() ? -1 : it->second;
}

bool VarTable::less(int a, int b) const {
  const Var &x = vars_[a], &y = vars_[b];
  if (x.kind != y.kind) return static_cast<int>(x.kind) < static_cast<int>(y.kind);
  if (x.kind == VarKind::kAtom || x.kind == VarKind::kSmoothSign) return x.key < y.key;
  if (x.index != y.index) return x.index < y.index;
  return a < b;
}

int VarTable::atom(const std::string& function, std::vector<Poly> args, const numeric& exponent) {
  std::string key = function + "(";
  for (size_t i = 0; i < args.size(); ++i)
    key += (i ? "," : "") + plain_poly_text(args[i], *this, false);
  if (function == "pow") key += "," + number_text(exponent, false);
  key += ")";
  auto it = by_key_.find(key);
  if (it != by_key_.end()) return it->second;
  Var v;
  v.kind = VarKind::kAtom;
  v.index = static_cast<int>(by_key_.size());
  v.key = key;
  v.text = key;
  v.latex = "\\mathrm{" + key + "}";
  v.function = function;
  v.args = std::move(args);
  v.exponent = exponent;
  v.symbol = GiNaC::symbol(key);
  const int id = size();
  vars_.push_back(v);
  by_key_[key] = id;
  return id;
}

int VarTable::smooth_sign(Poly arg) {
  const std::string key = "tanh(" + plain_poly_text(arg, *this, false) + ")";
  auto it = by_key_.find(key);
  if (it != by_key_.end()) return it->second;
  Var v;
  v.kind = VarKind::kSmoothSign;
  v.index = static_cast<int>(by_key_.size());
  v.key = key;
  v.text = key;
  v.latex_fn = "\\tanh";
  v.latex = to_latex(arg, *this);
  v.function = "tanh";
  v.args = {std::move(arg)};
  v.symbol = GiNaC::symbol(key);
  const int id = size();
  vars_.push_back(v);
  by_key_[key] = id;
  return id;
}

Poly poly_constant(const numeric& c) {
  Poly p;
  if (!c.is_zero()) p.terms.push_back(Term{c, {}});
  return p;
}

Poly poly_add(const Poly& a, const Poly& b, const VarTable& v) {
  Poly r = a;
  r.terms.insert(r.terms.end(), b.terms.begin(), b.terms.end());
  normalize(r, v);
  return r;
}

Poly poly_mul(const Poly& a, const Poly& b, const VarTable& v) {
  Poly r;
  r.terms.reserve(a.terms.size() * b.terms.size());
  for (const Term& x : a.terms)
    for (const Term& y : b.terms) {
      Term t{x.coef * y.coef, x.factors};
      for (const Factor& f : y.factors) {
        auto it = std::find_if(t.factors.begin(), t.factors.end(),
                               [&](const Factor& g) { return g.var == f.var; });
        if (it == t.factors.end())
          t.factors.push_back(f);
        else
          it->exp += f.exp;
      }
      t.factors.erase(std::remove_if(t.factors.begin(), t.factors.end(),
                                     [](const Factor& g) { return g.exp == 0; }),
                      t.factors.end());
      r.terms.push_back(std::move(t));
    }
  normalize(r, v);
  return r;
}

Poly to_poly(const ex& e, VarTable& table) { return convert(e.expand(), table); }

std::string to_text(const Poly& p, const VarTable& v, VarPredicate is_group) {
  return is_group ? grouped_text(p, v, is_group, false) : plain_poly_text(p, v, false);
}

std::string to_latex(const Poly& p, const VarTable& v, VarPredicate is_group) {
  return is_group ? grouped_text(p, v, is_group, true) : plain_poly_text(p, v, true);
}

int poly_cost(const Poly& p) {
  int cost = 0;
  for (const Term& t : p.terms) {
    cost += 1;  // the addition
    for (const Factor& f : t.factors) cost += std::abs(f.exp);
  }
  return cost;
}

}  // namespace furuta
