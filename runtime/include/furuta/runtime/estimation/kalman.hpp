// Linear Kalman filters (thesis §1.3.3; Franklin, Powell & Workman, "Digital Control of
// Dynamic Systems", 3rd ed., §9.2), for the model of estimators.hpp:
//   x(k+1) = Φ x(k) + Γ u(k) + Γw w(k),  w ~ N(0, W);   y(k) = D x(k) + v(k),  v ~ N(0, V).
//
// Correction (measurement update) with y(k):
//   S  = D P̄ Dᵀ + V                      innovation covariance (ny×ny)
//   Lc = P̄ Dᵀ S⁻¹                        Kalman gain (nx×ny)
//   x̂  = x̄ + Lc (y − D x̄)
//   P̂  = (I − Lc D) P̄ (I − Lc D)ᵀ + Lc V Lcᵀ   (Joseph form: symmetric and positive
//                                          semidefinite in floating point for any gain;
//                                          equal to (I − Lc D) P̄ in exact arithmetic)
// Prediction (time update) with u(k):
//   x̄(k+1) = Φ x̂ + Γ u,    P̄(k+1) = Φ P̂ Φᵀ + Γw W Γwᵀ.
// Γw defaults to Γ (the actuator disturbance enters like the input). Both covariances are
// symmetrised after every update.
//
// Sizes: Φ nx×nx, Γ nx×nu, D ny×nx, W nw×nw, V ny×ny, Γw nx×nw, x̄(0) nx, P̄(0) nx×nx.
// The steady-state filter uses the constant gain of the limit P̄∞, the stabilising solution
// of the filter DARE (the dual of the control DARE, solved by dare.hpp's solve_dare(Φᵀ, Dᵀ,
// Γw W Γwᵀ, V)):
//   P̄∞ = Φ P̄∞ Φᵀ − Φ P̄∞ Dᵀ (D P̄∞ Dᵀ + V)⁻¹ D P̄∞ Φᵀ + Γw W Γwᵀ.
#pragma once

#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

/// The Kalman measurement update with its workspace, shared by KalmanFilter and
/// ExtendedKalmanFilter. correct() does not allocate.
class KalmanCorrector {
 public:
  /// @throws std::invalid_argument when D is empty or V is not ny×ny, symmetric and
  /// positive definite.
  KalmanCorrector(const ConstMatrixRef& D, const ConstMatrixRef& V);

  /// x̂ = x̄ + Lc (y − D x̄), P̂ in Joseph form (sizes as above; unchecked, for the filters).
  /// Plain vectors and matrices, not Eigen::Ref: the small products of this per-sample path
  /// are faster on plain operands (docs/benchmarks.md, the estimator step).
  /// @throws std::runtime_error when S = D P̄ Dᵀ + V is not numerically positive definite.
  void correct(const Eigen::VectorXd& x_bar, const Eigen::MatrixXd& P_bar, const Eigen::VectorXd& y,
               Eigen::VectorXd& x_hat, Eigen::MatrixXd& P_hat);
  /// Gain of the last correct().
  const Eigen::MatrixXd& gain() const { return Lc_; }
  /// y − D x̄ of the last correct().
  const Eigen::VectorXd& innovation() const { return e_; }
  /// S = D P̄ Dᵀ + V of the last correct().
  const Eigen::MatrixXd& innovation_covariance() const { return S_; }
  /// Normalised innovation squared eᵀ S⁻¹ e of the last correct() (χ²(ny) when consistent).
  double nis() const { return nis_; }
  const Eigen::MatrixXd& D() const { return D_; }
  const Eigen::MatrixXd& V() const { return V_; }

 private:
  Eigen::MatrixXd D_, V_;
  Eigen::MatrixXd S_, DP_, LcT_, Lc_, IKD_, tmp_, LcV_;
  Eigen::VectorXd e_, Se_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  double nis_ = 0.0;
};

/// Time-varying Kalman filter.
class KalmanFilter final : public StateEstimator {
 public:
  /// Gamma_w empty means Γw = Γ.
  /// @throws std::invalid_argument when Φ is not square, a size differs from those above,
  /// W or P̄(0) is not symmetric positive semidefinite, or V is not symmetric positive
  /// definite.
  KalmanFilter(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma, const ConstMatrixRef& D,
               const ConstMatrixRef& W, const ConstMatrixRef& V, const ConstVectorRef& x0,
               const ConstMatrixRef& P0, const ConstMatrixRef& Gamma_w = Eigen::MatrixXd());

  std::string name() const override { return "KalmanFilter"; }
  /// Starts over from x̄ = x0, P̄ = P0. @throws std::invalid_argument as the constructor.
  void reset(const ConstVectorRef& x0, const ConstMatrixRef& P0);

  const Eigen::VectorXd& estimate() const override { return x_hat_; }
  const Eigen::VectorXd& prediction() const override { return x_bar_; }
  /// P̂(k), the covariance of x − x̂ after the last correct().
  const Eigen::MatrixXd& covariance() const { return P_hat_; }
  /// P̄, the covariance of x − x̄.
  const Eigen::MatrixXd& predicted_covariance() const { return P_bar_; }
  const Eigen::MatrixXd& gain() const { return corrector_.gain(); }
  const Eigen::VectorXd& innovation() const { return corrector_.innovation(); }
  const Eigen::MatrixXd& innovation_covariance() const {
    return corrector_.innovation_covariance();
  }
  double nis() const { return corrector_.nis(); }
  /// Γw W Γwᵀ.
  const Eigen::MatrixXd& process_noise() const { return Qd_; }

 private:
  const Eigen::VectorXd& do_correct(const Eigen::VectorXd& y) override;
  void do_predict(const Eigen::VectorXd& u) override;

  Eigen::MatrixXd Phi_, Gamma_, Qd_;
  KalmanCorrector corrector_;
  Eigen::VectorXd x_bar_, x_hat_;
  Eigen::MatrixXd P_bar_, P_hat_, tmp_;
};

/// The steady-state Kalman filter's matrices.
struct SteadyStateKalman {
  Eigen::MatrixXd P_bar;  ///< P̄∞, the filter DARE's stabilising solution (nx×nx)
  Eigen::MatrixXd P_hat;  ///< P̂∞ = (I − Lc D) P̄∞ (nx×nx)
  Eigen::MatrixXd Lc;     ///< Lc = P̄∞ Dᵀ (D P̄∞ Dᵀ + V)⁻¹ (nx×ny), the correction gain
  Eigen::MatrixXd Lp;     ///< Φ Lc, the gain of the equivalent predictive estimator
  double residual = 0;    ///< the DARE residual reported by solve_dare
};

/// Solves the filter DARE for Γw W Γwᵀ and V (sizes as above; Gamma_w empty = Γ).
/// @throws std::invalid_argument for the size and covariance conditions of KalmanFilter, and
/// whatever solve_dare throws (e.g. when (Φᵀ, Dᵀ) is not stabilisable, i.e. (Φ, D) not
/// detectable).
SteadyStateKalman steady_state_kalman(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                                      const ConstMatrixRef& D, const ConstMatrixRef& W,
                                      const ConstMatrixRef& V,
                                      const ConstMatrixRef& Gamma_w = Eigen::MatrixXd());

/// Kalman filter with the constant steady-state gain: x̂ = x̄ + Lc (y − D x̄),
/// x̄(k+1) = Φ x̂ + Γ u. Its covariances are the constants P̄∞ and P̂∞.
class SteadyStateKalmanFilter final : public StateEstimator {
 public:
  /// @throws as steady_state_kalman, and std::invalid_argument for a wrong size of x0.
  SteadyStateKalmanFilter(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                          const ConstMatrixRef& D, const ConstMatrixRef& W, const ConstMatrixRef& V,
                          const ConstVectorRef& x0,
                          const ConstMatrixRef& Gamma_w = Eigen::MatrixXd());

  std::string name() const override { return "SteadyStateKalmanFilter"; }
  void reset(const ConstVectorRef& x0);

  const Eigen::VectorXd& estimate() const override { return x_hat_; }
  const Eigen::VectorXd& prediction() const override { return x_bar_; }
  const SteadyStateKalman& solution() const { return ss_; }
  const Eigen::MatrixXd& gain() const { return ss_.Lc; }
  const Eigen::MatrixXd& covariance() const { return ss_.P_hat; }
  const Eigen::MatrixXd& predicted_covariance() const { return ss_.P_bar; }
  const Eigen::VectorXd& innovation() const { return e_; }

 private:
  const Eigen::VectorXd& do_correct(const Eigen::VectorXd& y) override;
  void do_predict(const Eigen::VectorXd& u) override;

  Eigen::MatrixXd Phi_, Gamma_, D_;
  SteadyStateKalman ss_;
  Eigen::VectorXd x_bar_, x_hat_, e_;
};

}  // namespace furuta
