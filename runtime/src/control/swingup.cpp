#include "furuta/runtime/control/swingup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace furuta {

SwingUpConfig SwingUpConfig::thesis(double torque_limit) {
  SwingUpConfig c;
  c.law = Law::kThesis;
  c.gain = 0.8;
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
  const int nx = model.num_states(), nq = model.num_joints();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx);
  const double U_up = model.potential(x);
  x[2] = M_PI / 2;
  U_h_ = model.potential(x);
  E_d_ = U_up - U_h_;
  if (!(E_d_ > 0)) throw std::invalid_argument("swing-up: the upright pendulum has no potential energy above horizontal");
  Eigen::MatrixXd H(nq, nq);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(nq);
  model.mass_matrix(q0.data(), H.data());
  kappa_ = H(1, 0);
}

double SwingUpLaw::energy(const Eigen::VectorXd& x) const { return model_.energy(x) - U_h_; }

double SwingUpLaw::pendulum_energy(const Eigen::VectorXd& x) const {
  Eigen::VectorXd arm_at_rest = x;
  arm_at_rest[1] = 0;
  return energy(arm_at_rest);
}

double SwingUpLaw::operator()(const Eigen::VectorXd& x) const {
  const SwingUpConfig& c = config_;
  const bool astrom = c.law == SwingUpConfig::Law::kAstrom;
  const double e = astrom ? pendulum_energy(x) : energy(x);
  const double s = (kappa_ >= 0 ? 1.0 : -1.0) * std::cos(x[2]) * x[3];
  const double pump = (e - E_d_) / E_d_ * (s >= 0 ? 1.0 : -1.0);
  double u;
  if (astrom) {
    const double w = c.centering_frequency;
    const double a = std::clamp(c.gain * pump, -c.acceleration_limit, c.acceleration_limit) -
                     w * w * x[0] - 2 * c.centering_damping * w * x[1];
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1), one = Eigen::VectorXd::Ones(1);
    const double f0 = model_.f(x, zero)[1], b = model_.f(x, one)[1] - f0;
    u = (a - f0) / b;
  } else {
    u = c.gain * pump;
    if (std::fabs(x[0]) > M_PI / 2) u -= 2 * c.torque_limit * x[0] / M_PI;
  }
  if (!std::isfinite(u)) return 0.0;
  return std::clamp(u, -c.torque_limit, c.torque_limit);
}

}  // namespace furuta
