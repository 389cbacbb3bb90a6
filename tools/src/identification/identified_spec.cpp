// The minimum-norm standard parameters for identified base parameters and the spec file
// that holds them (identified_spec.hpp).
#include "furuta/tools/identification/identified_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace furuta {
namespace {

std::string num(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v == 0 ? 0.0 : v);
  return s;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct BodyPi {
  double m = 0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  // about the frame origin
  bool present = false;
};

struct JointPi {
  double b = 0, fc = 0, tau0 = 0;
};

void unpack(const Regressor& r, const Eigen::VectorXd& pi, std::map<int, BodyPi>& bodies,
            std::map<int, JointPi>& joints) {
  for (size_t k = 0; k < r.parameters.size(); ++k) {
    const RegressorParameter& p = r.parameters[k];
    const double x = pi(static_cast<long>(k));
    using K = RegressorParameterKind;
    if (p.joint >= 0) {
      JointPi& j = joints[p.row];
      if (p.kind == K::kViscous) j.b = x;
      if (p.kind == K::kCoulomb) j.fc = x;
      if (p.kind == K::kOffset) j.tau0 = x;
      continue;
    }
    BodyPi& b = bodies[p.row];
    b.present = true;
    switch (p.kind) {
      case K::kMass: b.m = x; break;
      case K::kFirstMomentX: b.mc(0) = x; break;
      case K::kFirstMomentY: b.mc(1) = x; break;
      case K::kFirstMomentZ: b.mc(2) = x; break;
      case K::kInertiaXX: b.I(0, 0) = x; break;
      case K::kInertiaXY: b.I(0, 1) = b.I(1, 0) = x; break;
      case K::kInertiaXZ: b.I(0, 2) = b.I(2, 0) = x; break;
      case K::kInertiaYY: b.I(1, 1) = x; break;
      case K::kInertiaYZ: b.I(1, 2) = b.I(2, 1) = x; break;
      case K::kInertiaZZ: b.I(2, 2) = x; break;
      default: break;
    }
  }
}

// Centre of mass and inertia about it (Steiner).
void about_com(const BodyPi& b, Eigen::Vector3d& c, Eigen::Matrix3d& Ic) {
  c = b.m > 0 ? Eigen::Vector3d(b.mc / b.m) : Eigen::Vector3d::Zero();
  Ic = b.I - b.m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

IdentifiedStandardParameters identified_standard_parameters(const Regressor& r,
                                                            const BaseParameters& b,
                                                            const Eigen::VectorXd& theta) {
  const long nb = static_cast<long>(b.base.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nb, r.p);
  for (long j = 0; j < nb; ++j)
    for (const BaseParameterTerm& t : b.base[j].terms) K(j, t.column) += t.value;
  const Eigen::VectorXd pi0 = regressor_parameter_values(r);
  IdentifiedStandardParameters out;
  const Eigen::VectorXd delta = theta - K * pi0;
  out.pi = pi0 + K.transpose() * (K * K.transpose()).ldlt().solve(delta);

  std::map<int, BodyPi> bodies;
  std::map<int, JointPi> joints;
  unpack(r, out.pi, bodies, joints);
  for (const auto& [row, body] : bodies) {
    const std::string name = r.spec.rows[row].name;
    const double scale = std::max({std::abs(body.m), body.mc.cwiseAbs().maxCoeff(),
                                   body.I.cwiseAbs().maxCoeff()});
    const double tol = 1e-9 * scale;
    if (body.m <= 0 && !(body.m == 0 && body.mc.isZero(0) && body.I.isZero(0))) {
      out.problems.push_back("body " + name + ": mass " + num(body.m) + " kg, expected > 0");
      continue;
    }
    Eigen::Vector3d c;
    Eigen::Matrix3d Ic;
    about_com(body, c, Ic);
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic).eigenvalues();
    const double ts = 1e-9 * std::max(Ic.cwiseAbs().maxCoeff(), 1e-300);
    if (e(0) < -std::max(ts, 1e-12 * tol))
      out.problems.push_back("body " + name + ": inertia about the centre of mass not positive "
                             "semi-definite (principal moments " + num(e(0)) + ", " + num(e(1)) +
                             ", " + num(e(2)) + " kg·m²)");
    else if (e(0) + e(1) < e(2) - ts)
      out.problems.push_back("body " + name + ": principal moments " + num(e(0)) + ", " +
                             num(e(1)) + ", " + num(e(2)) +
                             " kg·m² break the triangle inequality I_a + I_b >= I_c");
  }
  for (const auto& [row, j] : joints) {
    const std::string name = r.spec.rows[row].name;
    if (j.b < 0)
      out.problems.push_back("joint " + name + ": viscous friction " + num(j.b) + " N·m·s/rad, expected >= 0");
    if (j.fc < 0)
      out.problems.push_back("joint " + name + ": Coulomb friction " + num(j.fc) + " N·m, expected >= 0");
  }
  return out;
}

std::string identified_spec_yaml(const Regressor& r, const Eigen::VectorXd& pi,
                                 const std::string& header) {
  const ModelSpec& s = r.spec;
  std::map<int, BodyPi> bodies;
  std::map<int, JointPi> joints;
  unpack(r, pi, bodies, joints);
  std::ostringstream y;
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) y << "# " << line << "\n";
  y << "name: " << s.name << "\n";
  if (!s.description.empty()) y << "description: " << quoted(s.description) << "\n";
  y << "convention: " << (s.convention == DhConvention::kStandard ? "standard" : "modified") << "\n";
  if (!s.gravity.text.empty()) y << "gravity: " << quoted(s.gravity.text) << "\n";
  if (!s.parameters.empty()) {
    y << "parameters:\n";
    for (const Parameter& p : s.parameters) {
      y << "  " << p.name << ": {value: " << quoted(p.value.text);
      if (!p.unit.empty()) y << ", unit: " << quoted(p.unit);
      if (!p.description.empty()) y << ", description: " << quoted(p.description);
      y << "}\n";
    }
  }
  y << "dh:\n";
  for (size_t i = 0; i < s.rows.size(); ++i) {
    const DhRow& row = s.rows[i];
    const int ri = static_cast<int>(i);
    y << "  - name: " << row.name << "\n";
    y << "    type: " << (row.type == JointType::kRevolute ? "revolute" : "fixed") << "\n";
    if (row.actuated) y << "    actuated: true\n";
    const std::pair<const char*, const SpecExpr*> geometry[] = {
        {"a", &row.a}, {"d", &row.d}, {"alpha", &row.alpha}, {"theta", &row.theta}};
    for (const auto& [key, e] : geometry)
      if (!e->text.empty()) y << "    " << key << ": " << quoted(e->text) << "\n";
    if (row.type == JointType::kRevolute) {
      const JointPi j = joints.count(ri) ? joints.at(ri) : JointPi{};
      y << "    friction: {viscous: " << num(j.b) << ", coulomb: " << num(j.fc);
      if (!row.smoothing.text.empty()) y << ", smoothing: " << quoted(row.smoothing.text);
      y << ", offset: " << num(j.tau0) << "}\n";
    }
    if (row.body && bodies.count(ri)) {
      Eigen::Vector3d c;
      Eigen::Matrix3d Ic;
      about_com(bodies.at(ri), c, Ic);
      Ic = 0.5 * (Ic + Ic.transpose()).eval();
      y << "    link:\n      mass: " << num(bodies.at(ri).m) << "\n      com: [" << num(c(0))
        << ", " << num(c(1)) << ", " << num(c(2)) << "]\n      inertia: [";
      for (int a = 0; a < 3; ++a)
        y << (a ? ", " : "") << "[" << num(Ic(a, 0)) << ", " << num(Ic(a, 1)) << ", "
          << num(Ic(a, 2)) << "]";
      y << "]\n";
    }
  }
  if (!s.sensors.empty()) {
    y << "sensors:\n";
    for (const Sensor& se : s.sensors)
      y << "  - {joint: " << se.joint << ", counts_per_rev: " << se.counts_per_rev << "}\n";
  }
  if (s.actuator) {
    const Actuator& a = *s.actuator;
    y << "actuator:\n  joint: " << a.joint << "\n";
    if (!a.torque_limit.text.empty()) y << "  torque_limit: " << quoted(a.torque_limit.text) << "\n";
    if (a.motor) {
      const Motor& m = *a.motor;
      y << "  motor: {kt: " << quoted(m.kt.text) << ", resistance: " << quoted(m.resistance.text)
        << ", kv: " << quoted(m.kv.text) << ", supply_voltage: " << quoted(m.supply_voltage.text);
      if (!m.no_load_current.text.empty()) y << ", no_load_current: " << quoted(m.no_load_current.text);
      y << "}\n";
    }
  }
  return y.str();
}

}  // namespace furuta
