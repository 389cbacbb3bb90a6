// Controllers for run_closed_loop (closed_loop.hpp): linear state feedback on the true state
// (ideal) or on an estimator's estimate, tracking, and open loop.
//
// State feedback (thesis §1.3.1), u = −K x for regulation about x = 0 and, for tracking a
// constant x_d,
//   u = sat(u_ff − K (x − x_d)),   u_ff = pinv(Γ) (I − Φ) x_d   (lqr.hpp, tracking_feedforward),
// with sat the torque limit (none when 0). K is nu×nx, e.g. dlqr(Φ, Γ, Q, R).K.
// With an estimator (thesis §1.3.3, §2.1.2), each sample is
//   x̂ = estimator.correct(y);  u = law(x̂);  estimator.predict(u)
// so the estimator predicts with the saturated command it knows of (not the disturbance).
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <utility>

#include "furuta/runtime/numerics/eigen_ref.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/simulation/plant.hpp"

namespace furuta {

/// u = sat(u_ff − K (x − x_d)).
struct StateFeedbackLaw {
  StateFeedbackLaw() = default;
  /// The regulator u = sat(−K x).
  explicit StateFeedbackLaw(Eigen::MatrixXd K_, double torque_limit_ = 0.0)
      : K(std::move(K_)), torque_limit(torque_limit_) {}
  /// The tracking law u = sat(u_ff − K (x − x_d)).
  StateFeedbackLaw(Eigen::MatrixXd K_, Eigen::VectorXd x_d_, Eigen::VectorXd u_ff_,
                   double torque_limit_ = 0.0)
      : K(std::move(K_)), x_d(std::move(x_d_)), u_ff(std::move(u_ff_)),
        torque_limit(torque_limit_) {}

  Eigen::MatrixXd K;       ///< nu×nx
  Eigen::VectorXd x_d;     ///< nx, empty = 0
  Eigen::VectorXd u_ff;    ///< nu, empty = 0
  double torque_limit = 0; ///< N·m, 0 = none

  /// @throws std::invalid_argument unless K is nu×nx with nu ≥ 1, x_d and u_ff have nx and nu
  /// entries or none, and the torque limit is finite and ≥ 0.
  void validate(int nx) const;
  /// @throws std::invalid_argument as validate(x.size()).
  Eigen::VectorXd operator()(const ConstVectorRef& x) const;
};

/// The tracking law for x_d: u_ff = pinv(Γ)(I − Φ) x_d (lqr.hpp's tracking_feedforward).
/// @throws std::invalid_argument for inconsistent sizes.
StateFeedbackLaw tracking_law(const ConstMatrixRef& K, const ConstMatrixRef& Phi,
                              const ConstMatrixRef& Gamma, const ConstVectorRef& x_d,
                              double torque_limit = 0.0);

/// Ideal full-state feedback: reads the plant's true state (x̂ = x). For reference runs.
class FullStateFeedbackController final : public Controller {
 public:
  /// The plant is held by reference. @throws std::invalid_argument as law.validate(nx).
  FullStateFeedbackController(const Plant& plant, StateFeedbackLaw law);
  ControlOutput update(double t, const Eigen::VectorXd& y) override;
  const StateFeedbackLaw& law() const { return law_; }

 private:
  const Plant& plant_;
  StateFeedbackLaw law_;
};

/// Feedback from an estimator: predictive, Kalman, steady-state Kalman or EKF.
class EstimatorFeedbackController final : public Controller {
 public:
  /// @throws std::invalid_argument for a null estimator, or as law.validate(nx), or when K's
  /// rows differ from the estimator's inputs.
  EstimatorFeedbackController(StateFeedbackLaw law, std::unique_ptr<StateEstimator> estimator);
  ControlOutput update(double t, const Eigen::VectorXd& y) override;
  const StateEstimator& estimator() const { return *estimator_; }
  StateEstimator& estimator() { return *estimator_; }
  const StateFeedbackLaw& law() const { return law_; }

 private:
  StateFeedbackLaw law_;
  std::unique_ptr<StateEstimator> estimator_;
};

/// Open loop: u(k) = signal(t_k) (zero by default). With an estimator it is run alongside
/// (x̂ logged); without, x̂ is empty.
class OpenLoopController final : public Controller {
 public:
  using Signal = std::function<Eigen::VectorXd(double t)>;
  /// Zero input. @throws std::invalid_argument for nu < 1.
  explicit OpenLoopController(int nu, std::unique_ptr<StateEstimator> estimator = nullptr);
  /// @throws std::invalid_argument for nu < 1 or an empty signal.
  OpenLoopController(int nu, Signal signal, std::unique_ptr<StateEstimator> estimator = nullptr);
  /// @throws std::invalid_argument when the signal returns a vector of a size other than nu.
  ControlOutput update(double t, const Eigen::VectorXd& y) override;

 private:
  int nu_;
  Signal signal_;
  std::unique_ptr<StateEstimator> estimator_;
};

}  // namespace furuta
