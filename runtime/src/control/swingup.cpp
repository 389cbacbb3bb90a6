#include "furuta/runtime/control/swingup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "furuta/firmware/conventions.hpp"

namespace furuta {
namespace {

// The plant adapter of furuta/firmware/swingup.hpp for a DynamicsModel (double).
struct ModelPlant {
  const DynamicsModel& model;

  Eigen::VectorXd state(const double* x) const {
    return Eigen::Map<const Eigen::VectorXd>(x, model.num_states());
  }
  double energy(const double* x, bool arm_at_rest) const {
    Eigen::VectorXd v = state(x);
    if (arm_at_rest) v[firmware::kArmRate] = 0;
    return model.energy(v);
  }
  double arm_acceleration(const double* x, double u) const {
    return model.f(state(x), Eigen::VectorXd::Constant(1, u))[firmware::kArmRate];
  }
  double potential_with_link_at(double angle) const {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model.num_states());
    v[firmware::kLinkAngle] = angle;
    return model.potential(v);
  }
  double upright_coupling() const {
    const int nq = model.num_joints();
    Eigen::MatrixXd H(nq, nq);
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(nq);
    model.mass_matrix(q0.data(), H.data());  // symmetric: row- or column-major alike
    return H(firmware::kLinkJoint, firmware::kArmJoint);
  }
};

}  // namespace

SwingUpConfig SwingUpConfig::thesis(double torque_limit) {
  SwingUpConfig c;
  c.law = Law::kThesis;
  c.gain = firmware::default_swing_up_gain(Law::kThesis);
  c.torque_limit = torque_limit;
  return c;
}

SwingUpConfig SwingUpConfig::astrom(double torque_limit) {
  SwingUpConfig c;
  c.torque_limit = torque_limit;
  return c;
}

SwingUpLaw::SwingUpLaw(const DynamicsModel& model, SwingUpConfig config)
    : model_(model), config_(std::move(config)) {
  if (model.num_joints() < 2 || model.num_inputs() != 1)
    throw std::invalid_argument("swing-up: expected an arm and a pendulum link with one input, got " +
                                std::to_string(model.num_joints()) + " joints and " +
                                std::to_string(model.num_inputs()) + " inputs");
  if (!(config_.torque_limit > 0) || !std::isfinite(config_.torque_limit))
    throw std::invalid_argument("swing-up: the torque limit must be positive and finite");
  if (!(config_.gain > 0) || !(config_.acceleration_limit > 0) || config_.centering_frequency < 0 ||
      config_.centering_damping < 0)
    throw std::invalid_argument("swing-up: gain and acceleration limit must be positive, centering >= 0");
  const firmware::SwingUpEnergies<double> e = firmware::swing_up_energies<double>(ModelPlant{model});
  if (!(e.target > 0)) throw std::invalid_argument("swing-up: the upright pendulum has no potential energy above horizontal");
  kappa_ = e.coupling;
  terms_ = firmware::swing_up_terms(config_, config_.torque_limit, e);
}

double SwingUpLaw::energy(const Eigen::VectorXd& x) const {
  return firmware::swing_up_energy(terms_, ModelPlant{model_}, x.data(), false);
}

double SwingUpLaw::pendulum_energy(const Eigen::VectorXd& x) const {
  return firmware::swing_up_energy(terms_, ModelPlant{model_}, x.data(), true);
}

double SwingUpLaw::operator()(const Eigen::VectorXd& x) const {
  const double u = firmware::swing_up_command(terms_, ModelPlant{model_}, x.data());
  if (!std::isfinite(u)) return 0.0;
  return std::clamp(u, -config_.torque_limit, config_.torque_limit);
}

}  // namespace furuta
