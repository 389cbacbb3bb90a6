// The state-estimator interface shared by the predictive (Luenberger) estimator, the linear
// Kalman filters and the extended Kalman filter, and the noise covariances they take.
//
// Discrete model (thesis §1.3.3), sample k at t_k = k T:
//   x(k+1) = Φ x(k) + Γ u(k) + Γw w(k),   y(k) = D x(k) + v(k),
//   w ~ N(0, W) (actuator disturbance, nw), v ~ N(0, V) (sensor noise, ny).
// x has nx = 2 nq entries [θ1, θ̇1, θ2, θ̇2, …]; the outputs are positions only, so D (ny×nx)
// selects the measured angles (PlantSpec::measurement_matrix).
//
// One sample of an estimator in a control loop, in the thesis's order:
//   const ConstVectorRef& x_hat = est.correct(y);  // measurement update with y(k)
//   u = −K x_hat;                            // control from the estimate
//   est.predict(u);                          // time update: x̄(k+1)
// correct() returns the estimate to control with at sample k: x̂(k) for the filters (the
// "current" estimators) and x̄(k) for the predictive estimator (which uses y(k) only in the
// prediction of x̄(k+1)). The calls must alternate, starting with correct(); a second
// correct() or a predict() out of turn throws std::logic_error.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;

  int num_states() const { return nx_; }
  int num_outputs() const { return ny_; }
  int num_inputs() const { return nu_; }
  virtual std::string name() const = 0;

  /// Measurement update with y(k) (ny entries); returns the estimate for control at sample k.
  /// The per-sample calls take plain vectors (the construction and design functions take
  /// Eigen::Ref): their small products are faster on plain operands.
  /// @throws std::invalid_argument for a wrong size of y.
  /// @throws std::logic_error when the previous call was correct() too.
  const Eigen::VectorXd& correct(const Eigen::VectorXd& y);
  /// Time update with the input u(k) held over the sample (nu entries): forms x̄(k+1).
  /// @throws std::invalid_argument for a wrong size of u.
  /// @throws std::logic_error unless the previous call was correct().
  void predict(const Eigen::VectorXd& u);

  /// The estimate returned by the last correct() (x̂(k), or x̄(k) for the predictive
  /// estimator); before the first correct(), the initial prediction.
  virtual const Eigen::VectorXd& estimate() const = 0;
  /// x̄: the prediction for the next (or, between predict() and correct(), current) sample.
  virtual const Eigen::VectorXd& prediction() const = 0;

 protected:
  StateEstimator(int nx, int ny, int nu);
  virtual const Eigen::VectorXd& do_correct(const Eigen::VectorXd& y) = 0;
  virtual void do_predict(const Eigen::VectorXd& u) = 0;
  /// Lets a derived reset() start over with correct().
  void restart() { corrected_ = false; }

 private:
  int nx_, ny_, nu_;
  bool corrected_ = false;
};

/// Variance of the quantisation error of an encoder with `counts_per_rev` counts: Δ²/12 with
/// Δ = 2π/counts (the error uniform on a count); 0 for counts_per_rev = 0 (ideal sensor).
/// @throws std::invalid_argument for counts_per_rev < 0.
double quantisation_variance(long counts_per_rev);

/// V = diag(σ_v² [+ Δ_j²/12]) (ny×ny), one entry per sensor j with counts_per_rev[j] counts;
/// the quantisation term is added when include_quantisation is true.
/// @throws std::invalid_argument for σ_v < 0 or non-finite, or a negative count.
Eigen::MatrixXd sensor_covariance(double sigma_v, const std::vector<long>& counts_per_rev,
                                  bool include_quantisation = false);

/// W = σ_w² I (nu×nu): independent actuator disturbances of standard deviation σ_w (N·m).
/// @throws std::invalid_argument for σ_w < 0 or non-finite, or nu < 1.
Eigen::MatrixXd actuator_covariance(double sigma_w, int nu = 1);

}  // namespace furuta
