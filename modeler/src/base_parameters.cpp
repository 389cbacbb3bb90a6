// The base parameters of a regressor (see base_parameters.hpp for the method).
#include "furuta/modeler/base_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "furuta/modeler/poly.hpp"

namespace furuta {
namespace {

using GiNaC::ex;

using SymbolSet = std::set<ex, GiNaC::ex_is_less>;

void collect_symbols(const ex& e, SymbolSet& out) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) out.insert(*it);
}

double number(const ex& e) {
  const ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::logic_error("base parameters: not a number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// Every exponent vector of `vars` variables with total degree d.
void monomials(int vars, int d, std::vector<int>& current, std::vector<std::vector<int>>& out) {
  if (static_cast<int>(current.size()) == vars - 1) {
    current.push_back(d);
    out.push_back(current);
    current.pop_back();
    return;
  }
  for (int e = d; e >= 0; --e) {
    current.push_back(e);
    monomials(vars, d - e, current, out);
    current.pop_back();
  }
}

double monomial_value(const std::vector<int>& exps, const std::vector<double>& x) {
  double v = 1;
  for (size_t i = 0; i < exps.size(); ++i) v *= std::pow(x[i], exps[i]);
  return v;
}

int rank_of(const Eigen::MatrixXd& A, double tolerance) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(tolerance);
  return static_cast<int>(qr.rank());
}

}  // namespace

Eigen::MatrixXd stacked_regressor(const RegressorEvaluator& E, int n, int samples,
                                  unsigned seed) {
  if (samples < 1) throw std::invalid_argument("stacked_regressor: samples must be positive");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), unit(-0.99, 0.99);
  Eigen::MatrixXd A;
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n), sigma(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      qdd[i] = rate(rng);
      sigma[i] = unit(rng);
    }
    const Eigen::MatrixXd Y = E.evaluate(q, qd, qdd, sigma);
    if (s == 0) A.resize(static_cast<Eigen::Index>(n) * samples, Y.cols());
    A.middleRows(static_cast<Eigen::Index>(s) * n, n) = Y;
  }
  return A;
}

bool rational_approximation(double x, long max_denominator, double tolerance, long& num,
                            long& den) {
  // Continued fraction convergents h/k of x.
  long h0 = 0, h1 = 1, k0 = 1, k1 = 0;
  double r = x;
  for (int it = 0; it < 64; ++it) {
    const double a = std::floor(r);
    if (std::abs(a) > 1e15) break;
    const long ai = static_cast<long>(a);
    const long h2 = ai * h1 + h0, k2 = ai * k1 + k0;
    if (k2 > max_denominator) break;
    h0 = h1, h1 = h2, k0 = k1, k1 = k2;
    if (std::abs(static_cast<double>(h1) / k1 - x) <= tolerance * std::max(1.0, std::abs(x))) {
      num = h1;
      den = k1;
      return true;
    }
    const double f = r - a;
    if (f < 1e-300) break;
    r = 1 / f;
  }
  return false;
}

std::string BaseParameters::combination(const Regressor& R, int b) const {
  std::string s;
  const BaseParameter& B = base[b];
  for (size_t t = 0; t < B.terms.size(); ++t) {
    const BaseParameterTerm& T = B.terms[t];
    const std::string& name = R.parameters[T.column].name;
    s += t == 0 ? (T.negative ? "-" : "") : (T.negative ? " - " : " + ");
    if (T.text == "1") s += name;
    else if (T.sum) s += "(" + T.text + ")*" + name;
    else s += T.text + "*" + name;
  }
  return s;
}

Eigen::MatrixXd base_regressor(const Eigen::MatrixXd& Y, const BaseParameters& b) {
  Eigen::MatrixXd Yb(Y.rows(), static_cast<Eigen::Index>(b.base.size()));
  for (size_t j = 0; j < b.base.size(); ++j) Yb.col(static_cast<Eigen::Index>(j)) = Y.col(b.base[j].column);
  return Yb;
}

BaseParameters find_base_parameters(const Regressor& R, const BaseParameterOptions& o) {
  const int n = R.n, p = R.p;
  BaseParameters out;
  out.samples = o.samples > 0 ? o.samples : 2 * p + 10;
  const int N = out.samples;

  std::vector<bool> zero(p, true);
  for (int k = 0; k < p; ++k)
    for (int i = 0; i < n; ++i) zero[k] = zero[k] && R.Y[i][k].is_zero();
  for (int k = 0; k < p; ++k)
    if (zero[k]) out.absent.push_back(k);

  // The geometry symbols, in the spec's parameter order.
  SymbolSet used;
  for (const DhRow& row : R.spec.rows) {
    collect_symbols(row.a.value, used);
    collect_symbols(row.d.value, used);
  }
  collect_symbols(R.spec.gravity.value, used);
  std::vector<ex> geo;
  for (const Parameter& P : R.spec.parameters)
    if (used.count(P.symbol)) {
      geo.push_back(P.symbol);
      out.geometry.push_back(P.name);
    }
  const GiNaC::exmap spec_values = R.spec.parameter_values();
  std::vector<double> geo0;
  for (const ex& s : geo) geo0.push_back(number(s.subs(spec_values)));
  auto values_with = [&](const std::vector<double>& g) {
    GiNaC::exmap v = spec_values;
    for (size_t i = 0; i < geo.size(); ++i) v[geo[i]] = GiNaC::numeric(g[i]);
    return v;
  };

  // 1. Numerical rank of the stacked, column-scaled regressor at the spec's geometry.
  std::vector<int> nonzero;
  for (int k = 0; k < p; ++k)
    if (!zero[k]) nonzero.push_back(k);
  const RegressorEvaluator E0(R, spec_values);
  const Eigen::MatrixXd A0 = stacked_regressor(E0, n, N, o.seed);
  Eigen::VectorXd norms(p);
  for (int k = 0; k < p; ++k) norms[k] = A0.col(k).norm();
  Eigen::MatrixXd A0s(A0.rows(), static_cast<Eigen::Index>(nonzero.size()));
  for (size_t c = 0; c < nonzero.size(); ++c)
    A0s.col(static_cast<Eigen::Index>(c)) = A0.col(nonzero[c]) / norms[nonzero[c]];
  out.rank = rank_of(A0s, o.rank_tolerance);

  // 2. Greedy choice in the preference order.
  std::vector<int> order;
  for (int k = 0; k < p; ++k) {
    const RegressorParameter& P = R.parameters[k];
    if (P.joint >= 0 || P.kind != RegressorParameterKind::kMass) continue;
    for (int e = 4; e < 10; ++e) order.push_back(k + e);
    for (int e = 1; e < 4; ++e) order.push_back(k + e);
    order.push_back(k);
  }
  for (int k = 0; k < p; ++k)
    if (R.parameters[k].joint >= 0) order.push_back(k);
  std::vector<int> S;
  Eigen::MatrixXd chosen(A0.rows(), 0);
  for (int k : order) {
    if (zero[k]) continue;
    Eigen::MatrixXd trial(A0.rows(), chosen.cols() + 1);
    trial << chosen, A0.col(k) / norms[k];
    if (rank_of(trial, o.rank_tolerance) == trial.cols()) {
      chosen = trial;
      S.push_back(k);
    }
  }
  if (static_cast<int>(S.size()) != out.rank)
    throw std::runtime_error("find_base_parameters: " + std::to_string(S.size()) +
                             " independent columns chosen, numerical rank " +
                             std::to_string(out.rank));
  std::sort(S.begin(), S.end());
  std::vector<int> D;
  for (int k : nonzero)
    if (!std::binary_search(S.begin(), S.end(), k)) D.push_back(k);
  const int ns = static_cast<int>(S.size()), nd = static_cast<int>(D.size());

  // 3. β (ns × nd) at a geometry, by least squares on scaled columns; residual checked.
  bool consistent = true;
  auto beta_at = [&](const std::vector<double>& g, unsigned seed) {
    const RegressorEvaluator E(R, values_with(g));
    const Eigen::MatrixXd A = stacked_regressor(E, n, N, seed);
    Eigen::MatrixXd AS(A.rows(), ns), AD(A.rows(), nd);
    Eigen::VectorXd sS(ns), sD(nd);
    for (int j = 0; j < ns; ++j) sS[j] = A.col(S[j]).norm(), AS.col(j) = A.col(S[j]) / sS[j];
    for (int k = 0; k < nd; ++k) {
      sD[k] = A.col(D[k]).norm();
      AD.col(k) = sD[k] > 0 ? Eigen::VectorXd(A.col(D[k]) / sD[k]) : Eigen::VectorXd(A.col(D[k]));
    }
    const Eigen::MatrixXd scaled = AS.colPivHouseholderQr().solve(AD);
    if ((AS * scaled - AD).cwiseAbs().maxCoeff() > 1e-8) consistent = false;
    Eigen::MatrixXd beta(ns, nd);
    for (int j = 0; j < ns; ++j)
      for (int k = 0; k < nd; ++k) {
        const double b = scaled(j, k);
        beta(j, k) = std::abs(b) < 1e-10 ? 0.0 : b * sD[k] / sS[j];
      }
    return beta;
  };
  const Eigen::MatrixXd beta0 = beta_at(geo0, o.seed + 1);
  std::vector<double> geo2(geo0);
  for (double& v : geo2) v *= 2;
  const Eigen::MatrixXd beta2 = beta_at(geo2, o.seed + 2);

  // 4. The monomials to fit: of the degree read off the scaling when β is homogeneous,
  //    otherwise (numbers in the DH table that do not scale) every monomial of degree ≤ 2.
  //    Then a fit at random geometries, rational coefficients, checks at other geometries.
  std::vector<std::vector<int>> upto2;
  for (int d = 0; d <= 2 && !geo.empty(); ++d) {
    std::vector<int> cur;
    monomials(static_cast<int>(geo.size()), d, cur, upto2);
  }
  if (geo.empty()) upto2.push_back({});
  std::vector<std::vector<std::vector<std::vector<int>>>> basis(
      ns, std::vector<std::vector<std::vector<int>>>(nd));
  std::vector<std::vector<bool>> is_zero(ns, std::vector<bool>(nd, false));
  size_t max_monomials = 1;
  for (int j = 0; j < ns; ++j)
    for (int k = 0; k < nd; ++k) {
      if (beta0(j, k) == 0 && beta2(j, k) == 0) {
        is_zero[j][k] = true;
        continue;
      }
      std::vector<std::vector<int>>& mons = basis[j][k];
      const double r = beta0(j, k) != 0 ? beta2(j, k) / beta0(j, k) : 0;
      const double d = r > 0 ? std::log2(r) : -1;
      const long di = std::lround(d);
      if (r > 0 && std::abs(d - di) < 1e-9 && di >= 0 && di <= 4) {
        std::vector<int> cur;
        if (geo.empty()) mons.push_back({});
        else monomials(static_cast<int>(geo.size()), static_cast<int>(di), cur, mons);
      } else {
        mons = upto2;
      }
      max_monomials = std::max(max_monomials, mons.size());
    }
  const int fit_samples = static_cast<int>(max_monomials) + 2, check_samples = 2;
  std::mt19937 rng(o.seed + 3);
  std::uniform_real_distribution<double> factor(0.5, 1.5);
  std::vector<std::vector<double>> geos;
  std::vector<Eigen::MatrixXd> betas;
  for (int s = 0; s < fit_samples + check_samples && consistent && !geo.empty(); ++s) {
    std::vector<double> g(geo0);
    for (double& v : g) v = (v == 0 ? 0.2 : v) * factor(rng);
    geos.push_back(g);
    betas.push_back(beta_at(g, o.seed + 10 + static_cast<unsigned>(s)));
  }
  if (geo.empty()) {  // nothing to vary: β is the number it is at the spec's geometry
    for (int s = 0; s < fit_samples + check_samples; ++s) {
      geos.push_back({});
      betas.push_back(beta0);
    }
  }

  constexpr double kRational = 1e-10;  // relative; a spurious p/q (q ≤ 10⁴) is off by ~1/q²
  auto agrees = [](double a, double b) {
    return std::abs(a - b) <= kRational * std::max(1.0, std::abs(b));
  };
  std::vector<std::vector<ex>> beta_ex(ns, std::vector<ex>(nd, 0));
  std::vector<std::vector<bool>> exact(ns, std::vector<bool>(nd, false));
  for (int j = 0; j < ns; ++j)
    for (int k = 0; k < nd; ++k) {
      if (is_zero[j][k]) {
        bool zero_everywhere = true;
        for (const Eigen::MatrixXd& b : betas) zero_everywhere = zero_everywhere && b(j, k) == 0;
        exact[j][k] = zero_everywhere && consistent;
        continue;
      }
      const std::vector<std::vector<int>>& mons = basis[j][k];
      bool ok = consistent;
      ex poly = 0;
      const int M = static_cast<int>(mons.size());
      std::vector<std::pair<long, long>> rc(M, {0, 1});
      if (ok) {
        Eigen::MatrixXd Phi(fit_samples, M);
        Eigen::VectorXd rhs(fit_samples);
        for (int s = 0; s < fit_samples; ++s) {
          for (int m = 0; m < M; ++m) Phi(s, m) = monomial_value(mons[m], geos[s]);
          rhs[s] = betas[s](j, k);
        }
        const Eigen::VectorXd c = Phi.colPivHouseholderQr().solve(rhs);
        for (int m = 0; m < M && ok; ++m)
          if (std::abs(c[m]) > kRational)
            ok = rational_approximation(c[m], 10000, kRational, rc[m].first, rc[m].second);
      }
      if (ok) {
        auto eval = [&](const std::vector<double>& g) {
          double v = 0;
          for (int m = 0; m < M; ++m)
            v += static_cast<double>(rc[m].first) / rc[m].second * monomial_value(mons[m], g);
          return v;
        };
        for (int s = 0; s < fit_samples + check_samples; ++s)
          ok = ok && agrees(eval(geos[s]), betas[s](j, k));
        ok = ok && agrees(eval(geo0), beta0(j, k)) && agrees(eval(geo2), beta2(j, k));
      }
      if (ok)
        for (int m = 0; m < M; ++m) {
          if (rc[m].first == 0) continue;
          ex mono = GiNaC::numeric(rc[m].first, rc[m].second);
          for (size_t i = 0; i < geo.size(); ++i) mono *= GiNaC::pow(geo[i], mons[m][i]);
          poly += mono;
        }
      exact[j][k] = ok;
      beta_ex[j][k] = ok ? poly : ex(beta0(j, k));
    }

  // 5. Assemble, with texts in the fixed order of a table of the spec's parameters.
  VarTable table;
  for (size_t i = 0; i < R.spec.parameters.size(); ++i) {
    Var v;
    v.kind = VarKind::kParameter;
    v.index = static_cast<int>(i);
    v.symbol = R.spec.parameters[i].symbol;
    v.text = R.spec.parameters[i].name;
    table.add(v);
  }
  auto term = [&](int column, const ex& beta, double value) {
    BaseParameterTerm T{column, beta, value};
    const Poly p = to_poly(beta, table);
    T.sum = p.terms.size() > 1;
    T.negative = p.terms.size() == 1 && p.terms[0].coef < 0;
    T.text = to_text(T.negative ? to_poly(-beta, table) : p, table);
    return T;
  };
  const std::vector<ex> pi_ex = regressor_parameter_expressions(R);
  const Eigen::VectorXd pi = regressor_parameter_values(R);
  for (int j = 0; j < ns; ++j) {
    BaseParameter B;
    B.column = S[j];
    B.terms.push_back(term(S[j], 1, 1));
    ex expr = pi_ex[S[j]];
    double value = pi[S[j]];
    for (int k = 0; k < nd; ++k) {
      if (beta_ex[j][k].is_zero()) continue;
      const double bv = exact[j][k] ? number(beta_ex[j][k].subs(spec_values)) : beta0(j, k);
      B.terms.push_back(term(D[k], beta_ex[j][k], bv));
      B.exact = B.exact && exact[j][k];
      expr += beta_ex[j][k] * pi_ex[D[k]];
      value += bv * pi[D[k]];
    }
    B.expression = expr.expand();
    B.expression_text = to_text(to_poly(B.expression, table), table);
    // Exact β: the value from the exact expression (rational parameters stay exact, so a
    // base parameter that vanishes for the spec prints as 0, not as rounding noise).
    B.value = B.exact ? number(B.expression.subs(spec_values)) : value;
    out.base.push_back(B);
  }
  return out;
}

}  // namespace furuta
