#include "furuta/runtime/control/supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "furuta/firmware/conventions.hpp"
#include "furuta/firmware/tracking.hpp"
#include "furuta/runtime/simulation/simulation_log.hpp"

namespace furuta {
namespace {

firmware::Phase to_phase(int mode) {
  return mode == kModeCatch     ? firmware::Phase::kCatch
         : mode == kModeBalance ? firmware::Phase::kBalance
                                : firmware::Phase::kSwingUp;
}

int to_mode(firmware::Phase phase) {
  return phase == firmware::Phase::kCatch     ? kModeCatch
         : phase == firmware::Phase::kBalance ? kModeBalance
                                              : kModeSwingUp;
}

}  // namespace

void check_supervisor_config(const std::string& who, const SupervisorConfig& c) {
  if (!(c.catch_angle > 0) || !(c.catch_speed > 0) || c.smoothing_time < 0 || !(c.release_angle > c.catch_angle))
    throw std::invalid_argument(who + ": expected catch angle and speed > 0, smoothing time >= 0 and "
                                      "release angle > catch angle");
}

SwingUpSupervisor::SwingUpSupervisor(SwingUpLaw swing_up, Eigen::MatrixXd K,
                                     std::unique_ptr<StateEstimator> estimator, SupervisorConfig config)
    : swing_up_(std::move(swing_up)), K_(std::move(K)), estimator_(std::move(estimator)), config_(config) {
  if (!estimator_) throw std::invalid_argument("supervisor: no estimator");
  const int nx = estimator_->num_states();
  if (K_.rows() != 1 || K_.cols() != nx)
    throw std::invalid_argument("supervisor: K must be 1x" + std::to_string(nx));
  check_supervisor_config("supervisor", config_);
  x_ref_ = Eigen::VectorXd::Zero(nx);
}

double SwingUpSupervisor::lqr(const Eigen::VectorXd& x) const {
  return firmware::feedback(K_.data(), x.data(), x_ref_.data(), 0.0, static_cast<int>(x.size()));
}

ControlOutput SwingUpSupervisor::update(double t, const Eigen::VectorXd& y) {
  const Eigen::VectorXd x = estimator_->correct(y);
  const double th2 = std::fabs(wrap_angle(x[firmware::kLinkAngle]));
  bool slow = true;
  for (int i = firmware::kArmRate; i < x.size(); i += 2) slow = slow && std::fabs(x[i]) < config_.catch_speed;
  const firmware::Transition next = firmware::next_phase(to_phase(mode_), th2, slow, t - mode_since_, config_);
  mode_ = to_mode(next.phase);
  if (next.caught) {
    mode_since_ = t;
    x_ref_.setZero();
    x_ref_[firmware::kArmAngle] = x[firmware::kArmAngle];  // balance about the arm angle of the catch
  } else if (next.released) {
    mode_since_ = t;
  }
  const double limit = swing_up_.config().torque_limit;
  double u = 0;
  if (mode_ == kModeSwingUp) {
    u = swing_up_(x);
  } else if (mode_ == kModeCatch) {
    const double s = std::clamp((t - mode_since_) / config_.smoothing_time, 0.0, 1.0);
    u = firmware::blend(swing_up_(x), lqr(x), s);
  } else {
    u = lqr(x);
  }
  if (!std::isfinite(u)) u = 0;
  u = std::clamp(u, -limit, limit);
  ControlOutput out{Eigen::VectorXd::Constant(1, u), x, mode_};
  estimator_->predict(out.u);
  return out;
}

}  // namespace furuta
