// LuenbergerEstimator: the error dynamics are exactly Φ − Lp D, and with the steady-state
// Kalman predictor gain Lp = Φ Lc it reproduces the steady-state filter's predictions.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <stdexcept>
#include <vector>

#include "estimation_test_util.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/estimation/kalman.hpp"
#include "furuta/runtime/estimation/luenberger.hpp"
#include "furuta/runtime/control/place.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Pendulum {
  GeneratedModel<furuta_single::Model> model;
  test::UprightDesign d = test::upright_design(
      model, 0.01, Eigen::Vector4d(1, 0, 1, 0).asDiagonal().toDenseMatrix(),
      MatrixXd::Identity(1, 1));
  MatrixXd W = MatrixXd::Identity(1, 1) * 0.01;
  MatrixXd V = MatrixXd::Identity(2, 2) * 1e-6;
  SteadyStateKalman ss = steady_state_kalman(d.Phi, d.Gamma, d.D, W, V);
};

TEST(LuenbergerEstimator, ErrorFollowsPhiMinusLpDExactly) {
  // Noise-free linear plant under LQR: x̃(k) = (Φ − Lp D)ᵏ x̃(0).
  Pendulum s;
  const VectorXd x0 = (VectorXd(4) << 0.02, -0.1, 0.05, 0.3).finished();
  LuenbergerEstimator est(s.d.Phi, s.d.Gamma, s.d.D, s.ss.Lp, VectorXd::Zero(4));
  const MatrixXd E = est.error_dynamics();
  EXPECT_LT((E - (s.d.Phi - s.ss.Lp * s.d.D)).norm(), 1e-15);
  EXPECT_LT(E.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  VectorXd x = x0;
  MatrixXd Ek = MatrixXd::Identity(4, 4);
  for (int k = 0; k < 200; ++k) {
    const VectorXd x_bar = est.correct(s.d.D * x);
    const VectorXd expected = Ek * x0;  // x̃(k), with x̄(0) = 0
    ASSERT_LT((x - x_bar - expected).norm(), 1e-12 * (1 + x0.norm())) << "k = " << k;
    const VectorXd u = -s.d.K * x_bar;
    est.predict(u);
    x = s.d.Phi * x + s.d.Gamma * u;
    Ek = E * Ek;
  }
  EXPECT_LT(Ek.norm(), 1e-2);  // and the error has decayed
}

TEST(LuenbergerEstimator, WithTheKalmanPredictorGainMatchesTheSteadyStateFilter) {
  // x̄(k+1) = Φ x̂ + Γ u = Φ x̄ + Γ u + Φ Lc (y − D x̄): the predictive estimator with
  // Lp = Φ Lc has the steady-state Kalman filter's predictions.
  Pendulum s;
  LuenbergerEstimator est(s.d.Phi, s.d.Gamma, s.d.D, s.ss.Lp, VectorXd::Zero(4));
  SteadyStateKalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, VectorXd::Zero(4));
  NoiseStream noise(5, 0);
  for (int k = 0; k < 500; ++k) {
    VectorXd y(2);
    y << noise.normal(0.01), noise.normal(0.01);
    const VectorXd u = VectorXd::Constant(1, noise.normal(1.0));
    est.correct(y);
    kf.correct(y);
    EXPECT_LT((est.innovation() - kf.innovation()).norm(), 1e-12);
    est.predict(u);
    kf.predict(u);
    ASSERT_LT((est.prediction() - kf.prediction()).norm(), 1e-12) << "k = " << k;
  }
}

TEST(LuenbergerEstimator, PlacedPolesSixTimesFasterThanTheController) {
  // Thesis §2.1.1: for each controller pole p, the estimator pole 1 − 6 (1 − |p|) (a time
  // constant of 1/(1 − |p|) samples divided by 6); Lp = observer_gain(Φ, D, poles).
  Pendulum s;
  const Eigen::VectorXcd controller = (s.d.Phi - s.d.Gamma * s.d.K).eigenvalues();
  std::vector<std::complex<double>> poles;
  for (Eigen::Index i = 0; i < controller.size(); ++i)
    poles.emplace_back(1.0 - 6.0 * (1.0 - std::abs(controller[i])), 0.0);
  const MatrixXd Lp = observer_gain(s.d.Phi, s.d.D, poles);
  LuenbergerEstimator est(s.d.Phi, s.d.Gamma, s.d.D, Lp, VectorXd::Zero(4));
  Eigen::VectorXcd got = est.error_dynamics().eigenvalues();
  std::vector<double> a, b;
  for (Eigen::Index i = 0; i < got.size(); ++i) {
    EXPECT_LT(std::abs(got[i].imag()), 1e-6);
    a.push_back(got[i].real());
    b.push_back(poles[static_cast<size_t>(i)].real());
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6) << i;
  // Noise-free: the error is gone (below 1e-6 of its start) within 100 samples, as the
  // slowest placed pole predicts.
  const VectorXd x0 = (VectorXd(4) << 0.02, -0.1, 0.05, 0.3).finished();
  VectorXd x = x0;
  for (int k = 0; k < 100; ++k) {
    const VectorXd u = -s.d.K * est.correct(s.d.D * x);
    est.predict(u);
    x = s.d.Phi * x + s.d.Gamma * u;
  }
  EXPECT_LT((x - est.prediction()).norm(), 1e-6 * x0.norm());
}

TEST(LuenbergerEstimator, ThrowsForBadArguments) {
  Pendulum s;
  const MatrixXd& Phi = s.d.Phi;
  const MatrixXd& G = s.d.Gamma;
  const MatrixXd& D = s.d.D;
  const MatrixXd& L = s.ss.Lp;
  const VectorXd x0 = VectorXd::Zero(4);
  EXPECT_THROW(LuenbergerEstimator(MatrixXd::Zero(4, 3), G, D, L, x0), std::invalid_argument);
  EXPECT_THROW(LuenbergerEstimator(MatrixXd(), G, D, L, x0), std::invalid_argument);
  EXPECT_THROW(LuenbergerEstimator(Phi, MatrixXd::Zero(3, 1), D, L, x0), std::invalid_argument);
  EXPECT_THROW(LuenbergerEstimator(Phi, G, MatrixXd::Zero(2, 3), L, x0), std::invalid_argument);
  EXPECT_THROW(LuenbergerEstimator(Phi, G, D, MatrixXd::Zero(4, 1), x0), std::invalid_argument);
  EXPECT_THROW(LuenbergerEstimator(Phi, G, D, L, VectorXd::Zero(5)), std::invalid_argument);
  LuenbergerEstimator est(Phi, G, D, L, x0);
  EXPECT_THROW(est.predict(VectorXd::Zero(1)), std::logic_error);
  EXPECT_THROW(est.correct(VectorXd::Zero(1)), std::invalid_argument);
  est.correct(VectorXd::Zero(2));
  EXPECT_THROW(est.correct(VectorXd::Zero(2)), std::logic_error);
  EXPECT_THROW(est.reset(VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
