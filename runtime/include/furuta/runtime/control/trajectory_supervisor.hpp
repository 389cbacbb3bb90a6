// The swing-up of a multi-link pendulum by a planned trajectory: track the plan with
// time-varying LQR gains (tvlqr.hpp), then catch into the LQR at the target — the phases of
// furuta/firmware/tracking.hpp (the exported controller's logic, shared), on the estimate
// of a state estimator (an EKF on the nonlinear model), in closed_loop.hpp's order:
//   x̂ = estimator.correct(y);  phase from x̂;  u = law(phase, x̂);  estimator.predict(u)
// Logged modes: track and hold kModeSwingUp, catch kModeCatch, balance kModeBalance,
// released kModeReleased (motor off, latched). u is saturated at the torque limit.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <vector>

#include "furuta/firmware/tracking.hpp"
#include "furuta/runtime/control/supervisor.hpp"
#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"

namespace furuta {

/// The released phase's logged mode (continuing SupervisorMode).
inline constexpr int kModeReleased = 5;

/// The plan at the controller's sample period: row k (t = k T from the first update) holds the
/// reference x_ref[k] (nx), the feed-forward u_ref[k] and the gain K[k] (1×nx).
struct TrackingTables {
  double sample_period = 0;           ///< T, s
  std::vector<Eigen::VectorXd> x_ref; ///< N rows, nx
  std::vector<double> u_ref;          ///< N rows
  std::vector<Eigen::MatrixXd> K;     ///< N rows, 1×nx
};

class TrajectorySupervisor final : public Controller {
 public:
  /// x_target: the equilibrium the plan ends at (nx; its arm angle is replaced by the arm
  /// angle at the catch); K_target: the LQR gain there (1×nx).
  /// @throws std::invalid_argument for a null estimator, empty or inconsistent tables, sizes
  /// that do not match the estimator's nx, T or the torque limit not finite > 0, or
  /// thresholds as SwingUpSupervisor's.
  TrajectorySupervisor(TrackingTables tables, Eigen::VectorXd x_target, Eigen::MatrixXd K_target,
                       std::unique_ptr<StateEstimator> estimator, double torque_limit,
                       SupervisorConfig config = {});
  ControlOutput update(double t, const Eigen::VectorXd& y) override;

  firmware::TrackPhase phase() const { return phase_; }
  /// Time of the catch (s), NaN before it.
  double catch_time() const { return catch_time_; }
  const StateEstimator& estimator() const { return *estimator_; }

 private:
  TrackingTables tables_;
  Eigen::VectorXd x_target_, x_balance_;
  Eigen::MatrixXd K_target_;
  std::unique_ptr<StateEstimator> estimator_;
  double torque_limit_;
  SupervisorConfig config_;
  firmware::TrackPhase phase_ = firmware::TrackPhase::kTrack;
  double t0_ = 0, phase_since_ = 0, catch_time_;
  bool started_ = false;
};

}  // namespace furuta
