// Checks on the assembled spec: the chain has something to move and drive, and every
// expression has a physically sensible value with the parameter values (after --set).
#include "spec_builder.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>

namespace furuta::detail {
namespace {

constexpr double kRelativeTolerance = 1e-12;

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

/// "'m1' = 0.5", or just the number when the text is the number itself (or defaulted).
std::string shown(const SpecExpr& e, double value) {
  const std::string n = number(value);
  return e.text.empty() || e.text == n ? n : "'" + e.text + "' = " + n;
}

/// Where to point for an expression: where it was written, else `fallback`.
SourceLocation place(const SpecExpr& e, const SourceLocation& fallback) {
  return e.where.line > 0 ? e.where : fallback;
}

}  // namespace

void SpecBuilder::check_structure() const {
  const SourceLocation& dh_at = dh_key_at;
  const auto joints = spec.joint_rows();
  if (joints.empty()) {
    ctx.fail(dh_at, "dh", "at least one revolute row (type: revolute)", "only fixed rows");
  }
  if (spec.actuated_joints().empty()) {
    ctx.fail(dh_at, "dh", "at least one actuated revolute joint (actuated: true)",
             "no actuated joint among " + revolute_names(false));
  }
}

void SpecBuilder::check_values() const {
  const GiNaC::exmap values = spec.parameter_values();
  for (const Parameter& p : spec.parameters) evaluate_with(p.value, values);

  const double g = evaluate_with(spec.gravity, values);
  if (g < 0) {
    ctx.fail(spec.gravity.where, "gravity", "a magnitude >= 0 (gravity acts along -z0)",
             shown(spec.gravity, g) + override_note({&spec.gravity}));
  }

  const int first_joint = spec.joint_rows().front();
  bool moving_body = false;
  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    const DhRow& row = spec.rows[i];
    for (const SpecExpr* e : {&row.a, &row.d, &row.alpha, &row.theta}) evaluate_with(*e, values);
    const double b = evaluate_with(row.friction, values);
    if (b < 0) {
      ctx.fail(place(row.friction, row.where), row.friction.key,
               "a viscous friction coefficient >= 0", shown(row.friction, b) + override_note({&row.friction}));
    }
    const double fc = evaluate_with(row.coulomb, values);
    if (fc < 0) {
      ctx.fail(place(row.coulomb, row.where), row.coulomb.key, "a Coulomb friction torque >= 0",
               shown(row.coulomb, fc) + override_note({&row.coulomb}));
    }
    const double v = evaluate_with(row.smoothing, values);
    if (!(v > 0)) {
      ctx.fail(place(row.smoothing, row.where), row.smoothing.key,
               "a smoothing velocity > 0 (rad/s, of the smooth sign tanh(qd / v))",
               shown(row.smoothing, v) + override_note({&row.smoothing}));
    }
    evaluate_with(row.offset, values);
    if (!row.body) continue;
    const Body& body = *row.body;
    const double m = evaluate_with(body.mass, values);
    if (m < 0)
      ctx.fail(body.mass.where, body.mass.key, "a mass >= 0", shown(body.mass, m) + override_note({&body.mass}));
    if (m > 0 && static_cast<int>(i) >= first_joint) moving_body = true;
    for (const SpecExpr& c : body.com) evaluate_with(c, values);
    check_inertia(body, values);
  }
  if (!moving_body) {
    ctx.fail(dh_key_at, "dh",
             "a link with positive mass at or after the first revolute row (" +
                 spec.rows[static_cast<std::size_t>(first_joint)].name + ")",
             "no moving link");
  }
  check_mass_matrix(values);

  if (spec.actuator) {
    const Actuator& a = *spec.actuator;
    check_positive(a.torque_limit, values, "a torque limit > 0");
    if (a.motor) {
      check_positive(a.motor->kt, values, "a torque constant > 0");
      check_positive(a.motor->resistance, values, "a resistance > 0");
      check_positive(a.motor->kv, values, "a speed constant > 0");
      check_positive(a.motor->supply_voltage, values, "a supply voltage > 0");
      const double i0 = evaluate_with(a.motor->no_load_current, values);
      if (i0 < 0) {
        ctx.fail(place(a.motor->no_load_current, a.motor->where), a.motor->no_load_current.key,
                 "a no-load current >= 0",
                 shown(a.motor->no_load_current, i0) + override_note({&a.motor->no_load_current}));
      }
    }
  }
}

void SpecBuilder::check_positive(const SpecExpr& e, const GiNaC::exmap& values,
                                 const std::string& expected) const {
  const double x = evaluate_with(e, values);
  if (!(x > 0)) ctx.fail(e.where, e.key, expected, shown(e, x) + override_note({&e}));
}

void SpecBuilder::check_inertia(const Body& body, const GiNaC::exmap& values) const {
  Eigen::Matrix3d I;
  double scale = 0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      I(r, c) = evaluate_with(body.inertia[r][c], values);
      scale = std::max(scale, std::abs(I(r, c)));
    }
  }
  const double tolerance = kRelativeTolerance * scale;
  const SourceLocation at = body.inertia_where.line > 0 ? body.inertia_where : body.where;
  std::vector<const SpecExpr*> entries;
  for (const auto& r : body.inertia)
    for (const SpecExpr& e : r) entries.push_back(&e);
  const std::string note = override_note(entries);
  const std::string key = body.mass.key.substr(0, body.mass.key.rfind('.')) + ".inertia";
  for (int r = 0; r < 3; ++r) {
    for (int c = r + 1; c < 3; ++c) {
      if (std::abs(I(r, c) - I(c, r)) > tolerance) {
        const SpecExpr& e = body.inertia[r][c];
        ctx.fail(place(e, at), key, "a symmetric inertia tensor",
                 "[" + std::to_string(r) + "][" + std::to_string(c) + "] = " + number(I(r, c)) +
                     " but [" + std::to_string(c) + "][" + std::to_string(r) +
                     "] = " + number(I(c, r)) + note);
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  if (moments(0) < -tolerance) {
    ctx.fail(at, key, "a positive semi-definite inertia tensor",
             "a principal moment of " + number(moments(0)) + " (principal moments " +
                 number(moments(0)) + ", " + number(moments(1)) + ", " + number(moments(2)) + ")" + note);
  }
  if (moments(0) + moments(1) < moments(2) - tolerance) {
    ctx.fail(at, key,
             "principal moments that obey the triangle inequality (I_a + I_b >= I_c)",
             number(moments(0)) + " + " + number(moments(1)) + " < " + number(moments(2)) +
                 ", short by " + number(moments(2) - moments(0) - moments(1)) +
                 " (tolerance " + number(tolerance) + ")" + note);
  }
}

namespace {

using Mat4 = Eigen::Matrix4d;

Mat4 rot_z(double t) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = std::cos(t), m(0, 1) = -std::sin(t), m(1, 0) = std::sin(t), m(1, 1) = std::cos(t);
  return m;
}
Mat4 rot_x(double t) {
  Mat4 m = Mat4::Identity();
  m(1, 1) = std::cos(t), m(1, 2) = -std::sin(t), m(2, 1) = std::sin(t), m(2, 2) = std::cos(t);
  return m;
}
Mat4 trans(double x, double z) {
  Mat4 m = Mat4::Identity();
  m(0, 3) = x, m(2, 3) = z;
  return m;
}

}  // namespace

void SpecBuilder::check_mass_matrix(const GiNaC::exmap& values) const {
  // H(q) = Σ_b m_b J_vᵀ J_v + J_ωᵀ R_b I_b R_bᵀ J_ω over the bodies, with the columns of joint k
  // (axis z_k through o_k, world) for a body after it: J_v = z_k × (c_b − o_k), J_ω = z_k.
  // The frames follow the DH convention of the derivation (kinematics.hpp): standard
  // A = Rz(θ) Tz(d) Tx(a) Rx(α), joint about z of the frame before the row; modified
  // A = Rx(α) Tx(a) Rz(θ) Tz(d), joint about z of the row's frame. Evaluated at two generic
  // configurations: a joint whose bodies have their mass on its axis and no moment about it
  // (e.g. a pendulum of length 0 and inertia 0) makes H singular at every q.
  const std::vector<int> joints = spec.joint_rows();
  const std::size_t n = joints.size(), rows = spec.rows.size();
  struct RowValues { double a, d, alpha, theta, m; Eigen::Vector3d c; Eigen::Matrix3d I; };
  std::vector<RowValues> v(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const DhRow& row = spec.rows[r];
    v[r] = {evaluate_with(row.a, values), evaluate_with(row.d, values), evaluate_with(row.alpha, values),
            evaluate_with(row.theta, values), 0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
    if (!row.body) continue;
    v[r].m = evaluate_with(row.body->mass, values);
    for (int i = 0; i < 3; ++i) {
      v[r].c(i) = evaluate_with(row.body->com[i], values);
      for (int j = 0; j < 3; ++j) v[r].I(i, j) = evaluate_with(row.body->inertia[i][j], values);
    }
  }
  const bool modified = spec.convention == DhConvention::kModified;
  double worst = INFINITY;
  Eigen::VectorXd worst_vector;
  double worst_scale = 0;
  for (const double seed : {0.37, 1.23}) {
    std::vector<Mat4> frame(rows + 1, Mat4::Identity());
    std::vector<Eigen::Vector3d> axis(n), origin(n);
    std::size_t k = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const bool revolute = spec.rows[r].type == JointType::kRevolute;
      const double theta = v[r].theta + (revolute ? seed * double(k + 1) + 0.1 * double(k * k) : 0.0);
      const Mat4 A = modified ? Mat4(rot_x(v[r].alpha) * trans(v[r].a, 0) * rot_z(theta) * trans(0, v[r].d))
                              : Mat4(rot_z(theta) * trans(0, v[r].d) * trans(v[r].a, 0) * rot_x(v[r].alpha));
      frame[r + 1] = frame[r] * A;
      if (revolute) {
        const Mat4& f = modified ? frame[r + 1] : frame[r];
        axis[k] = f.block<3, 1>(0, 2);
        origin[k] = f.block<3, 1>(0, 3);
        ++k;
      }
    }
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t r = 0; r < rows; ++r) {
      if (!spec.rows[r].body) continue;
      const Eigen::Matrix3d R = frame[r + 1].block<3, 3>(0, 0);
      const Eigen::Vector3d c = frame[r + 1].block<3, 3>(0, 0) * v[r].c + frame[r + 1].block<3, 1>(0, 3);
      const Eigen::Matrix3d Iw = R * v[r].I * R.transpose();
      Eigen::MatrixXd Jv = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(n)), Jw = Jv;
      for (std::size_t j = 0; j < n; ++j) {
        if (static_cast<std::size_t>(joints[j]) > r) break;  // joints after the body do not move it
        Jv.col(static_cast<Eigen::Index>(j)) = axis[j].cross(c - origin[j]);
        Jw.col(static_cast<Eigen::Index>(j)) = axis[j];
      }
      H += v[r].m * Jv.transpose() * Jv + Jw.transpose() * Iw * Jw;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
    const double scale = std::max(eig.eigenvalues().cwiseAbs().maxCoeff(), 1e-300);
    const double smallest = eig.eigenvalues()(0) / scale;
    if (smallest < worst || worst_vector.size() == 0) {
      worst = smallest;
      worst_vector = eig.eigenvectors().col(0);
      worst_scale = scale;
    }
    if (smallest > 1e-9) return;  // positive definite here: not degenerate
  }
  // The joint the null direction moves most, and the bodies after it.
  Eigen::Index j = 0;
  worst_vector.cwiseAbs().maxCoeff(&j);
  const DhRow& row = spec.rows[static_cast<std::size_t>(joints[static_cast<std::size_t>(j)])];
  std::vector<const SpecExpr*> exprs;
  for (std::size_t r = static_cast<std::size_t>(joints[static_cast<std::size_t>(j)]); r < rows; ++r) {
    exprs.insert(exprs.end(), {&spec.rows[r].a, &spec.rows[r].d, &spec.rows[r].alpha});
    if (!spec.rows[r].body) continue;
    const Body& b = *spec.rows[r].body;
    exprs.push_back(&b.mass);
    for (const SpecExpr& e : b.com) exprs.push_back(&e);
    for (const auto& rr : b.inertia)
      for (const SpecExpr& e : rr) exprs.push_back(&e);
  }
  ctx.fail(row.where, "dh[" + std::to_string(joints[static_cast<std::size_t>(j)]) + "]",
           "links that every joint moves (a positive definite mass matrix)",
           "joint " + row.name + " moves no inertia: its links have their mass on its axis and no "
           "moment of inertia about it (smallest eigenvalue of H " + number(worst * worst_scale) +
           ", largest " + number(worst_scale) + ")" + override_note(exprs));
}

std::string SpecBuilder::override_note(const std::vector<const SpecExpr*>& exprs) const {
  if (spec.overrides.empty()) return "";
  // Parameters reached from each overridden one through the derived parameters that use it.
  const std::size_t n = spec.parameters.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index[spec.parameters[i].name] = i;
  std::vector<std::vector<std::size_t>> users(n);
  for (std::size_t i = 0; i < n && i < parameter_uses.size(); ++i)
    for (const std::string& name : parameter_uses[i])
      if (auto it = index.find(name); it != index.end()) users[it->second].push_back(i);
  std::set<std::string> in_exprs;
  for (const SpecExpr* e : exprs)
    for (auto it = e->value.preorder_begin(); it != e->value.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it)) in_exprs.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
  std::string note;
  for (const std::string& text : spec.overrides) {
    const auto start = index.find(text.substr(0, text.find('=')));
    if (start == index.end()) continue;
    std::vector<bool> seen(n, false);
    std::deque<std::size_t> todo{start->second};
    seen[start->second] = true;
    bool reaches = false;
    while (!todo.empty() && !reaches) {
      const std::size_t i = todo.front();
      todo.pop_front();
      reaches = in_exprs.count(spec.parameters[i].name) > 0;
      for (std::size_t u : users[i])
        if (!seen[u]) seen[u] = true, todo.push_back(u);
    }
    if (reaches) note += (note.empty() ? " (with --set " : ", --set ") + text;
  }
  return note.empty() ? note : note + ")";
}

}  // namespace furuta::detail
