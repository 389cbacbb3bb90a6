#include "furuta/runtime/control/trajectory_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "furuta/firmware/conventions.hpp"

namespace furuta {

using firmware::TrackPhase;

TrajectorySupervisor::TrajectorySupervisor(TrackingTables tables, Eigen::VectorXd x_target,
                                           Eigen::MatrixXd K_target,
                                           std::unique_ptr<StateEstimator> estimator,
                                           double torque_limit, SupervisorConfig config)
    : tables_(std::move(tables)),
      x_target_(std::move(x_target)),
      K_target_(std::move(K_target)),
      estimator_(std::move(estimator)),
      torque_limit_(torque_limit),
      config_(config),
      catch_time_(std::nan("")) {
  const char* who = "trajectory supervisor: ";
  if (!estimator_) throw std::invalid_argument(std::string(who) + "no estimator");
  const int nx = estimator_->num_states();
  const std::size_t N = tables_.x_ref.size();
  if (N == 0 || tables_.u_ref.size() != N || tables_.K.size() != N)
    throw std::invalid_argument(std::string(who) + "expected as many (at least one) references, " +
                                "feed-forwards and gains, got " + std::to_string(N) + ", " +
                                std::to_string(tables_.u_ref.size()) + ", " + std::to_string(tables_.K.size()));
  for (std::size_t k = 0; k < N; ++k)
    if (tables_.x_ref[k].size() != nx || tables_.K[k].rows() != 1 || tables_.K[k].cols() != nx ||
        !tables_.x_ref[k].allFinite() || !tables_.K[k].allFinite() || !std::isfinite(tables_.u_ref[k]))
      throw std::invalid_argument(std::string(who) + "row " + std::to_string(k) + " of the tables is not " +
                                  "a finite reference of " + std::to_string(nx) + " states and a 1x" +
                                  std::to_string(nx) + " gain");
  if (x_target_.size() != nx || K_target_.rows() != 1 || K_target_.cols() != nx)
    throw std::invalid_argument(std::string(who) + "the target must have " + std::to_string(nx) +
                                " states and its gain be 1x" + std::to_string(nx));
  if (!(tables_.sample_period > 0) || !std::isfinite(tables_.sample_period) || !(torque_limit_ > 0) ||
      !std::isfinite(torque_limit_))
    throw std::invalid_argument(std::string(who) + "expected a sample period and a torque limit > 0");
  check_supervisor_config("trajectory supervisor", config_);
  x_balance_ = x_target_;
}

ControlOutput TrajectorySupervisor::update(double t, const Eigen::VectorXd& y) {
  if (!started_) t0_ = phase_since_ = t, started_ = true;
  const Eigen::VectorXd x = estimator_->correct(y);
  const int nx = static_cast<int>(x.size());
  const long N = static_cast<long>(tables_.x_ref.size());
  const long k = std::lround((t - t0_) / tables_.sample_period);
  const long row = std::clamp(k, 0L, N - 1);
  const Eigen::VectorXd& r = tables_.x_ref[static_cast<std::size_t>(row)];
  const double to_reference = firmware::pendulum_error(x.data(), r.data(), nx);
  const double to_target = firmware::pendulum_error(x.data(), x_target_.data(), nx);
  const bool slow = firmware::all_slow(x.data(), nx, config_.catch_speed);
  const firmware::TrackTransition next =
      firmware::next_track_phase(phase_, k, N, to_reference, to_target, slow, t - phase_since_, config_);
  phase_ = next.phase;
  if (next.caught) {
    phase_since_ = catch_time_ = t;
    x_balance_ = x_target_;
    x_balance_[firmware::kArmAngle] = x[firmware::kArmAngle];
  } else if (next.released) {
    phase_since_ = t;
  }
  auto track = [&] {
    return firmware::feedback(tables_.K[static_cast<std::size_t>(row)].data(), x.data(), r.data(),
                              tables_.u_ref[static_cast<std::size_t>(row)], nx);
  };
  auto lqr = [&] { return firmware::feedback(K_target_.data(), x.data(), x_balance_.data(), 0.0, nx); };
  double u = 0;
  int mode = kModeSwingUp;
  switch (phase_) {
    case TrackPhase::kTrack:
    case TrackPhase::kHold:
      u = track();
      break;
    case TrackPhase::kCatch: {
      const double s = std::clamp((t - phase_since_) / config_.smoothing_time, 0.0, 1.0);
      u = firmware::blend(track(), lqr(), s);
      mode = kModeCatch;
      break;
    }
    case TrackPhase::kBalance:
      u = lqr();
      mode = kModeBalance;
      break;
    case TrackPhase::kReleased:
      u = 0;
      mode = kModeReleased;
      break;
  }
  if (!std::isfinite(u)) u = 0;
  u = std::clamp(u, -torque_limit_, torque_limit_);
  ControlOutput out{Eigen::VectorXd::Constant(1, u), x, mode};
  estimator_->predict(out.u);
  return out;
}

}  // namespace furuta
