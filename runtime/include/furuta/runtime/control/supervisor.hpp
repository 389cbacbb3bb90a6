// The supervisor of a swing-up: energy swing-up from hanging, the catch into LQR balance in
// the linear region, and back to swing-up when the pendulum falls out, all on the estimate
// of a state estimator (an EKF on the nonlinear model, thesis §2.4).
//
// Each sample (closed_loop.hpp's order):
//   x̂ = estimator.correct(y);  mode from x̂;  u = law(mode, x̂);  estimator.predict(u)
// Modes (logged as ControlMode):
//   swing-up  u = swing_up(x̂) (swingup.hpp);
//   catch     entered from swing-up when |wrap θ2| < catch_angle and |θ̇1|, |θ̇2| < catch_speed
//             (thesis: 0.1 rad, 0.5 rad/s): u = (1 − s) sat(swing_up(x̂)) + s u_LQR with
//             s = (t − t_catch)/smoothing_time rising 0 → 1 (the smoothing mode the thesis
//             suggests; smoothing_time = 0 skips it);
//   balance   u = −K (x̂ − x_ref), x_ref = the arm angle at the catch, the pendulum angles
//             wrapped to (−π, π];
//   back to swing-up from catch or balance when |wrap θ2| > release_angle (> catch_angle:
//             the gap is the hysteresis that keeps the switch from chattering).
// u is saturated at the swing-up's torque limit. The mode logic is the exported controller's
// state machine (furuta/firmware/supervisor.hpp).
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <string>

#include "furuta/firmware/supervisor.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/control/swingup.hpp"

namespace furuta {

/// Logged modes of the supervisor (continuing ControlMode of closed_loop.hpp).
enum SupervisorMode : int { kModeSwingUp = 2, kModeCatch = 3, kModeBalance = 4 };

/// catch_angle (rad), catch_speed (rad/s, on every joint velocity), release_angle (rad,
/// > catch_angle), smoothing_time (s, 0 = switch at once); defaults 0.1, 0.5, 0.3, 0.1.
using SupervisorConfig = firmware::SupervisorConfig;

/// @throws std::invalid_argument ("WHO: expected catch angle and speed > 0, …") unless the
/// catch angle and speed are > 0, the smoothing time ≥ 0 and the release angle > the catch angle.
void check_supervisor_config(const std::string& who, const SupervisorConfig& config);

class SwingUpSupervisor final : public Controller {
 public:
  /// K: 1×nx LQR gain about upright. @throws std::invalid_argument for a null estimator, K
  /// of the wrong size, release_angle ≤ catch_angle or negative thresholds.
  SwingUpSupervisor(SwingUpLaw swing_up, Eigen::MatrixXd K, std::unique_ptr<StateEstimator> estimator,
                    SupervisorConfig config = {});
  ControlOutput update(double t, const Eigen::VectorXd& y) override;

  int mode() const { return mode_; }
  const SwingUpLaw& swing_up() const { return swing_up_; }
  const StateEstimator& estimator() const { return *estimator_; }

 private:
  double lqr(const Eigen::VectorXd& x) const;

  SwingUpLaw swing_up_;
  Eigen::MatrixXd K_;
  std::unique_ptr<StateEstimator> estimator_;
  SupervisorConfig config_;
  int mode_ = kModeSwingUp;
  double mode_since_ = 0;
  Eigen::VectorXd x_ref_;
};

}  // namespace furuta
