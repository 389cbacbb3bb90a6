// Predictive (Luenberger) estimator, thesis §1.3.2 (Franklin, Powell & Workman, "Digital
// Control of Dynamic Systems", 3rd ed., §8.2.1):
//
//   x̄(k+1) = Φ x̄(k) + Γ u(k) + Lp (y(k) − D x̄(k)).
//
// The estimation error x̃ = x − x̄ obeys x̃(k+1) = (Φ − Lp D) x̃(k) (for a noise-free linear
// plant), so the eigenvalues of Φ − Lp D are the estimator poles; Lp comes from pole
// placement (place.hpp: observer_gain(Φ, D, poles), e.g. poles ~6× faster than the
// controller's) or from a steady-state Kalman filter (the predictor gain Φ Lc).
//
// Sizes: Φ nx×nx, Γ nx×nu, D ny×nx, Lp nx×ny, x̄(0) nx. The estimate used for control at
// sample k is the prediction x̄(k), returned by correct(y(k)); y(k) enters in predict().
#pragma once

#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

class LuenbergerEstimator final : public StateEstimator {
 public:
  /// @throws std::invalid_argument when Φ is not square or empty, or Γ, D, Lp, x̄(0) do not
  /// have the sizes above, or any entry is not finite.
  LuenbergerEstimator(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                      const ConstMatrixRef& D, const ConstMatrixRef& Lp, const ConstVectorRef& x0);

  std::string name() const override { return "LuenbergerEstimator"; }
  /// Starts over from x̄ = x0 (next call: correct()). @throws std::invalid_argument for a
  /// wrong size.
  void reset(const ConstVectorRef& x0);

  const Eigen::VectorXd& estimate() const override { return x_bar_; }
  const Eigen::VectorXd& prediction() const override { return x_bar_; }
  /// y(k) − D x̄(k) of the last correct().
  const Eigen::VectorXd& innovation() const { return e_; }
  /// Φ − Lp D: the error dynamics, whose eigenvalues are the estimator poles.
  Eigen::MatrixXd error_dynamics() const { return Phi_ - Lp_ * D_; }
  const Eigen::MatrixXd& gain() const { return Lp_; }

 private:
  const Eigen::VectorXd& do_correct(const Eigen::VectorXd& y) override;
  void do_predict(const Eigen::VectorXd& u) override;

  Eigen::MatrixXd Phi_, Gamma_, D_, Lp_;
  Eigen::VectorXd x_bar_, e_, tmp_;
};

}  // namespace furuta
