// The inertial-parameter regressor (see regressor.hpp for the math and the parameter order).
#include "furuta/modeler/regressor.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "kinematics.hpp"

namespace furuta {
namespace {

using GiNaC::ex;
using GiNaC::matrix;

constexpr const char* kInertialNames[10] = {"m", "mcx", "mcy", "mcz", "Ixx",
                                            "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};

double to_double(const ex& e) {
  const ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v))
    throw std::invalid_argument("regressor: not a number after substitution: " +
                                [&] { std::ostringstream s; s << e; return s.str(); }());
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace

Regressor derive_regressor(const ModelSpec& spec) {
  Regressor R(spec);
  const TrigBasis& B = R.basis;
  R.n = B.num_joints();
  if (R.n == 0) throw std::invalid_argument("derive_regressor: the chain has no revolute joint");
  const int n = R.n;
  for (int k = 0; k < n; ++k) {
    R.qd.push_back(GiNaC::symbol("qd" + std::to_string(k)));
    R.qdd.push_back(GiNaC::symbol("qdd" + std::to_string(k)));
    R.sigma.push_back(GiNaC::symbol("sigma" + std::to_string(k)));
  }
  const std::vector<int> jr = spec.joint_rows();
  const Kinematics kin = forward_kinematics(spec, B);
  const ex gravity = spec.gravity.value;

  // d/dt of an expression of q and q̇.
  auto ddt = [&](const ex& e) {
    ex d = 0;
    for (int j = 0; j < n; ++j) d += B.diff_q(e, j) * R.qd[j] + e.diff(R.qd[j]) * R.qdd[j];
    return B.reduce(d);
  };

  std::vector<std::vector<ex>> columns;  // [k][i]
  for (size_t r = 0; r < spec.rows.size(); ++r) {
    if (!spec.rows[r].body) continue;
    const int row = static_cast<int>(r);
    const matrix& F = kin.frames[row + 1];
    const Vec3 o = {F(0, 3), F(1, 3), F(2, 3)};
    // World velocity of the origin, then v_o and ω in the body frame (Rᵀ ·).
    Vec3 vw = {0, 0, 0}, w = {0, 0, 0};
    for (int k = 0; k < n; ++k) {
      if (kin.joint_row[k] > row) break;  // joints after the body do not move it
      for (unsigned i = 0; i < 3; ++i) vw[i] += B.diff_q(o[i], k) * R.qd[k];
      for (unsigned i = 0; i < 3; ++i) {
        ex a = 0;
        for (unsigned j = 0; j < 3; ++j) a += F(j, i) * kin.joint_axis[k][j];
        w[i] += B.reduce(a) * R.qd[k];
      }
    }
    Vec3 v;
    for (unsigned i = 0; i < 3; ++i) {
      ex a = 0;
      for (unsigned j = 0; j < 3; ++j) a += F(j, i) * vw[j];
      v[i] = B.reduce(a);
      w[i] = B.reduce(w[i]);
    }
    const Vec3 vxw = {v[1] * w[2] - v[2] * w[1], v[2] * w[0] - v[0] * w[2],
                      v[0] * w[1] - v[1] * w[0]};
    const ex phi[10] = {(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / 2,
                        vxw[0], vxw[1], vxw[2],
                        w[0] * w[0] / 2, w[0] * w[1], w[0] * w[2],
                        w[1] * w[1] / 2, w[1] * w[2], w[2] * w[2] / 2};
    const ex psi[4] = {gravity * o[2], gravity * F(2, 0), gravity * F(2, 1), gravity * F(2, 2)};
    for (int k = 0; k < 10; ++k) {
      const ex f = B.reduce(phi[k]);
      const ex u = k < 4 ? B.reduce(psi[k]) : ex(0);
      std::vector<ex> col(n);
      for (int i = 0; i < n; ++i)
        col[i] = B.reduce(ddt(f.diff(R.qd[i])) - B.diff_q(f, i) + B.diff_q(u, i));
      columns.push_back(col);
      RegressorParameter P;
      P.name = std::string(kInertialNames[k]) + "_" + spec.rows[r].name;
      P.kind = static_cast<RegressorParameterKind>(k);
      P.row = row;
      R.parameters.push_back(P);
    }
  }
  for (int j = 0; j < n; ++j) {
    const std::string& name = spec.rows[jr[j]].name;
    const std::pair<const char*, RegressorParameterKind> kinds[3] = {
        {"b_", RegressorParameterKind::kViscous},
        {"fc_", RegressorParameterKind::kCoulomb},
        {"tau0_", RegressorParameterKind::kOffset}};
    const ex entry[3] = {R.qd[j], R.sigma[j], -1};
    for (int f = 0; f < 3; ++f) {
      std::vector<ex> col(n, 0);
      col[j] = entry[f];
      columns.push_back(col);
      R.parameters.push_back({kinds[f].first + name, kinds[f].second, jr[j], j});
    }
  }
  R.p = static_cast<int>(columns.size());
  R.Y.assign(n, std::vector<ex>(R.p));
  for (int k = 0; k < R.p; ++k)
    for (int i = 0; i < n; ++i) R.Y[i][k] = columns[k][i];
  return R;
}

std::vector<ex> regressor_parameter_expressions(const Regressor& R) {
  std::vector<ex> pi;
  for (const RegressorParameter& P : R.parameters) {
    const DhRow& row = R.spec.rows[P.row];
    if (P.joint >= 0) {
      pi.push_back(P.kind == RegressorParameterKind::kViscous   ? row.friction.value
                   : P.kind == RegressorParameterKind::kCoulomb ? row.coulomb.value
                                                                : row.offset.value);
      continue;
    }
    const Body& b = *row.body;
    const ex m = b.mass.value;
    const ex c[3] = {b.com[0].value, b.com[1].value, b.com[2].value};
    const ex c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    auto inertia_O = [&](int i, int j) {
      return b.inertia[i][j].value + m * ((i == j ? c2 : ex(0)) - c[i] * c[j]);
    };
    ex value;
    switch (P.kind) {
      case RegressorParameterKind::kMass: value = m; break;
      case RegressorParameterKind::kFirstMomentX: value = m * c[0]; break;
      case RegressorParameterKind::kFirstMomentY: value = m * c[1]; break;
      case RegressorParameterKind::kFirstMomentZ: value = m * c[2]; break;
      case RegressorParameterKind::kInertiaXX: value = inertia_O(0, 0); break;
      case RegressorParameterKind::kInertiaXY: value = inertia_O(0, 1); break;
      case RegressorParameterKind::kInertiaXZ: value = inertia_O(0, 2); break;
      case RegressorParameterKind::kInertiaYY: value = inertia_O(1, 1); break;
      case RegressorParameterKind::kInertiaYZ: value = inertia_O(1, 2); break;
      case RegressorParameterKind::kInertiaZZ: value = inertia_O(2, 2); break;
      default: value = 0; break;
    }
    pi.push_back(value.expand());
  }
  return pi;
}

Eigen::VectorXd regressor_parameter_values(const Regressor& R) {
  const GiNaC::exmap values = R.spec.parameter_values();
  const std::vector<ex> pi = regressor_parameter_expressions(R);
  Eigen::VectorXd v(R.p);
  for (int k = 0; k < R.p; ++k) v[k] = to_double(pi[k].subs(values));
  return v;
}

RegressorEvaluator::RegressorEvaluator(const Regressor& R)
    : RegressorEvaluator(R, R.spec.parameter_values()) {}

RegressorEvaluator::RegressorEvaluator(const Regressor& R, const GiNaC::exmap& parameters)
    : n_(R.n), p_(R.p) {
  std::map<ex, int, GiNaC::ex_is_less> index;
  int next = 0;
  for (const auto* set : {&R.basis.cumulative(), &R.basis.constants()})
    for (const TrigAngle& a : *set) {
      angles_.push_back({a.joints, to_double(a.offset.subs(parameters))});
      index[a.s] = next++;
      index[a.c] = next++;
    }
  qd0_ = next;
  for (int k = 0; k < n_; ++k) index[R.qd[k]] = next++;
  qdd0_ = next;
  for (int k = 0; k < n_; ++k) index[R.qdd[k]] = next++;
  sigma0_ = next;
  for (int k = 0; k < n_; ++k) index[R.sigma[k]] = next++;
  num_vars_ = next;

  auto factor = [&](const ex& f, Term& t) {
    ex base = f;
    int exponent = 1;
    if (GiNaC::is_a<GiNaC::power>(f)) {
      base = f.op(0);
      if (!f.op(1).info(GiNaC::info_flags::posint))
        throw std::logic_error("RegressorEvaluator: non-polynomial factor");
      exponent = GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int();
    }
    const auto it = index.find(base);
    if (it == index.end()) {
      t.coef *= to_double(GiNaC::pow(base, exponent));  // a leftover constant (e.g. sqrt(2))
      return;
    }
    t.factors.push_back({it->second, exponent});
  };
  auto compile = [&](const ex& e) {
    std::vector<Term> terms;
    const ex x = e.subs(parameters).expand();
    auto term = [&](const ex& m) {
      Term t{1.0, {}};
      if (GiNaC::is_a<GiNaC::mul>(m)) {
        for (size_t i = 0; i < m.nops(); ++i) {
          if (GiNaC::is_a<GiNaC::numeric>(m.op(i))) t.coef *= to_double(m.op(i));
          else factor(m.op(i), t);
        }
      } else if (GiNaC::is_a<GiNaC::numeric>(m)) {
        t.coef = to_double(m);
      } else {
        factor(m, t);
      }
      terms.push_back(t);
    };
    if (GiNaC::is_a<GiNaC::add>(x))
      for (size_t i = 0; i < x.nops(); ++i) term(x.op(i));
    else if (!x.is_zero())
      term(x);
    return terms;
  };
  for (int i = 0; i < n_; ++i)
    for (int k = 0; k < p_; ++k) entries_.push_back(compile(R.Y[i][k]));
}

Eigen::MatrixXd RegressorEvaluator::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::VectorXd& qdd,
                                             const Eigen::VectorXd& sigma) const {
  if (q.size() != n_ || qd.size() != n_ || qdd.size() != n_ || sigma.size() != n_)
    throw std::invalid_argument("RegressorEvaluator::evaluate: wrong argument size: expected " +
                                std::to_string(n_));
  std::vector<double> x(num_vars_);
  for (size_t a = 0; a < angles_.size(); ++a) {
    double v = angles_[a].offset;
    for (int j : angles_[a].joints) v += q[j];
    x[2 * a] = std::sin(v);
    x[2 * a + 1] = std::cos(v);
  }
  for (int k = 0; k < n_; ++k) {
    x[qd0_ + k] = qd[k];
    x[qdd0_ + k] = qdd[k];
    x[sigma0_ + k] = sigma[k];
  }
  Eigen::MatrixXd Y(n_, p_);
  for (int i = 0; i < n_; ++i)
    for (int k = 0; k < p_; ++k) {
      double s = 0;
      for (const Term& t : entries_[i * p_ + k]) {
        double m = t.coef;
        for (const auto& [var, e] : t.factors)
          for (int r = 0; r < e; ++r) m *= x[var];
        s += m;
      }
      Y(i, k) = s;
    }
  return Y;
}

}  // namespace furuta
