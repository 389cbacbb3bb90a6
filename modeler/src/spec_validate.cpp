// Checks on the assembled spec: the chain has something to move and drive, and every
// expression has a physically sensible value with the parameter values (after --set).
#include "spec_builder.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>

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
             shown(spec.gravity, g));
  }

  const int first_joint = spec.joint_rows().front();
  bool moving_body = false;
  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    const DhRow& row = spec.rows[i];
    for (const SpecExpr* e : {&row.a, &row.d, &row.alpha, &row.theta}) evaluate_with(*e, values);
    const double b = evaluate_with(row.friction, values);
    if (b < 0) {
      ctx.fail(place(row.friction, row.where), row.friction.key,
               "a viscous friction coefficient >= 0", shown(row.friction, b));
    }
    if (!row.body) continue;
    const Body& body = *row.body;
    const double m = evaluate_with(body.mass, values);
    if (m < 0) ctx.fail(body.mass.where, body.mass.key, "a mass >= 0", shown(body.mass, m));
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
                 "a no-load current >= 0", shown(a.motor->no_load_current, i0));
      }
    }
  }
}

void SpecBuilder::check_positive(const SpecExpr& e, const GiNaC::exmap& values,
                                 const std::string& expected) const {
  const double x = evaluate_with(e, values);
  if (!(x > 0)) ctx.fail(e.where, e.key, expected, shown(e, x));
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
  const std::string key = body.mass.key.substr(0, body.mass.key.rfind('.')) + ".inertia";
  for (int r = 0; r < 3; ++r) {
    for (int c = r + 1; c < 3; ++c) {
      if (std::abs(I(r, c) - I(c, r)) > tolerance) {
        const SpecExpr& e = body.inertia[r][c];
        ctx.fail(place(e, at), key, "a symmetric inertia tensor",
                 "[" + std::to_string(r) + "][" + std::to_string(c) + "] = " + number(I(r, c)) +
                     " but [" + std::to_string(c) + "][" + std::to_string(r) +
                     "] = " + number(I(c, r)));
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  if (moments(0) < -tolerance) {
    ctx.fail(at, key, "a positive semi-definite inertia tensor",
             "a principal moment of " + number(moments(0)) + " (principal moments " +
                 number(moments(0)) + ", " + number(moments(1)) + ", " + number(moments(2)) + ")");
  }
  if (moments(0) + moments(1) < moments(2) - tolerance) {
    ctx.fail(at, key,
             "principal moments that obey the triangle inequality (I_a + I_b >= I_c)",
             number(moments(0)) + " + " + number(moments(1)) + " < " + number(moments(2)) +
                 ", short by " + number(moments(2) - moments(0) - moments(1)) +
                 " (tolerance " + number(tolerance) + ")");
  }
}

}  // namespace furuta::detail
