// KalmanFilter and SteadyStateKalmanFilter: statistical consistency on a long seeded run
// (NEES, NIS, innovation whiteness), convergence of the time-varying covariance to the
// filter DARE, the scalar closed form, the Joseph form, and every @throws.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "estimation_test_util.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/estimation/kalman.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::gaussian;

MatrixXd diag(std::initializer_list<double> d) {
  VectorXd v(static_cast<Eigen::Index>(d.size()));
  Eigen::Index i = 0;
  for (double x : d) v[i++] = x;
  return v.asDiagonal();
}

// The single pendulum about upright, T = 0.01, LQR with the thesis's Q = diag(1, 0, 1, 0),
// R = 1; actuator σ_w = 0.1 N·m, sensors σ_v = 0.002 rad.
struct Pendulum {
  GeneratedModel<furuta_single::Model> model;
  test::UprightDesign d = test::upright_design(model, 0.01, diag({1, 0, 1, 0}), diag({1}));
  MatrixXd W = diag({0.1 * 0.1});
  MatrixXd V = diag({0.002 * 0.002, 0.002 * 0.002});
  MatrixXd P0 = diag({1e-4, 1e-2, 1e-4, 1e-2});
};

TEST(KalmanFilter, NeesAndNisWithinChiSquareBoundsOnALongRun) {
  // Truth x(k+1) = Φ x + Γ (u + w), y = D x + v with the filter's own W and V, x(0) drawn
  // from N(x̄(0), P̄(0)); the loop is closed through the estimate (u = −K x̂).
  Pendulum s;
  const int nx = 4, ny = 2;
  const long N = 6000;
  NoiseStream init(7, 0), w_noise(7, 1), v_noise(7, 2);
  VectorXd x = gaussian(init, s.P0);
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, VectorXd::Zero(nx), s.P0);
  double nees_sum = 0, nis_sum = 0, innovation_lag1 = 0, innovation_sq = 0;
  VectorXd e_prev = VectorXd::Zero(ny);
  for (long k = 0; k < N; ++k) {
    const VectorXd y = s.d.D * x + gaussian(v_noise, s.V);
    const VectorXd x_hat = kf.correct(y);
    nees_sum += test::nees(x - x_hat, kf.covariance());
    nis_sum += kf.nis();
    // Whiteness of the first innovation, normalised by its standard deviation.
    const double e0 = kf.innovation()[0] / std::sqrt(kf.innovation_covariance()(0, 0));
    innovation_lag1 += e0 * e_prev[0];
    innovation_sq += e0 * e0;
    e_prev[0] = e0;
    const VectorXd u = -s.d.K * x_hat;
    kf.predict(u);
    x = s.d.Phi * x + s.d.Gamma * (u + gaussian(w_noise, s.W));
  }
  const double nees = nees_sum / N, nis = nis_sum / N;

  // The estimation errors are correlated in time (their dynamics (I − Lc D)Φ have spectral
  // radius ρ), so the NEES average is held to the χ² bounds of N/s independent samples, s
  // the steps over which ρˢ ≤ 0.05: a conservative effective sample size.
  const SteadyStateKalman ss = steady_state_kalman(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V);
  const MatrixXd E = (MatrixXd::Identity(nx, nx) - ss.Lc * s.d.D) * s.d.Phi;
  const double rho = E.eigenvalues().cwiseAbs().maxCoeff();
  const long stride = static_cast<long>(std::ceil(std::log(0.05) / std::log(rho)));
  const test::MeanBounds nees_bounds = test::chi_square_mean_bounds(N / stride, nx, test::kZ975);
  // The innovations of the optimal filter are white, so the NIS average has N samples.
  const test::MeanBounds nis_bounds = test::chi_square_mean_bounds(N, ny, test::kZ975);
  std::cout << "NEES " << nees << " in [" << nees_bounds.lo << ", " << nees_bounds.hi
            << "] (rho " << rho << ", stride " << stride << "), NIS " << nis << " in ["
            << nis_bounds.lo << ", " << nis_bounds.hi << "]\n";
  EXPECT_GT(nees, nees_bounds.lo);
  EXPECT_LT(nees, nees_bounds.hi);
  EXPECT_GT(nis, nis_bounds.lo);
  EXPECT_LT(nis, nis_bounds.hi);
  const double lag1 = innovation_lag1 / innovation_sq;
  EXPECT_LT(std::abs(lag1), test::kZ975 / std::sqrt(static_cast<double>(N))) << lag1;
}

TEST(KalmanFilter, TimeVaryingCovarianceConvergesToTheFilterDare) {
  Pendulum s;
  const int nx = 4;
  const SteadyStateKalman ss = steady_state_kalman(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V);
  // P̄∞ solves P̄ = Φ P̄ Φᵀ − Φ P̄ Dᵀ (D P̄ Dᵀ + V)⁻¹ D P̄ Φᵀ + Γ W Γᵀ (checked here directly).
  const MatrixXd& P = ss.P_bar;
  const MatrixXd S = s.d.D * P * s.d.D.transpose() + s.V;
  const MatrixXd rhs = s.d.Phi * P * s.d.Phi.transpose() -
                       s.d.Phi * P * s.d.D.transpose() * S.inverse() * s.d.D * P *
                           s.d.Phi.transpose() +
                       s.d.Gamma * s.W * s.d.Gamma.transpose();
  EXPECT_LT((rhs - P).norm(), 1e-12 * P.norm());
  EXPECT_LT((ss.Lc - P * s.d.D.transpose() * S.inverse()).norm(), 1e-10 * ss.Lc.norm());
  EXPECT_LT((ss.Lp - s.d.Phi * ss.Lc).norm(), 1e-12 * ss.Lp.norm());
  EXPECT_LT((ss.P_hat - (MatrixXd::Identity(nx, nx) - ss.Lc * s.d.D) * P).norm(),
            1e-10 * P.norm());

  // The Riccati recursion does not depend on the data: run it on zero measurements.
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, VectorXd::Zero(nx), s.P0);
  for (int k = 0; k < 3000; ++k) {
    kf.correct(VectorXd::Zero(2));
    kf.predict(VectorXd::Zero(1));
  }
  const double rel = (kf.predicted_covariance() - P).norm() / P.norm();
  std::cout << "relative |P̄(3000) - P̄∞| = " << rel << "\n";
  EXPECT_LT(rel, 1e-9);
  kf.correct(VectorXd::Zero(2));
  EXPECT_LT((kf.gain() - ss.Lc).norm(), 1e-8 * ss.Lc.norm());
  EXPECT_LT((kf.covariance() - ss.P_hat).norm(), 1e-8 * ss.P_hat.norm());
}

TEST(KalmanFilter, ScalarRandomWalkMatchesTheClosedForm) {
  // x(k+1) = x + u + w, y = x + v: P̄∞ = P̄∞ − P̄∞²/(P̄∞ + V) + W, so
  // P̄∞ = (W + √(W² + 4 W V))/2 and Lc = P̄∞/(P̄∞ + V).
  const double W = 0.3, V = 2.0;
  const double P_inf = (W + std::sqrt(W * W + 4 * W * V)) / 2;
  const MatrixXd one = MatrixXd::Identity(1, 1);
  const SteadyStateKalman ss = steady_state_kalman(one, one, one, W * one, V * one);
  EXPECT_NEAR(ss.P_bar(0, 0), P_inf, 1e-12);
  EXPECT_NEAR(ss.Lc(0, 0), P_inf / (P_inf + V), 1e-12);
  EXPECT_NEAR(ss.P_hat(0, 0), P_inf * V / (P_inf + V), 1e-12);
  KalmanFilter kf(one, one, one, W * one, V * one, VectorXd::Zero(1), 100 * one);
  for (int k = 0; k < 200; ++k) {
    kf.correct(VectorXd::Zero(1));
    kf.predict(VectorXd::Zero(1));
  }
  EXPECT_NEAR(kf.predicted_covariance()(0, 0), P_inf, 1e-12);
  // One step by hand: x̄ = 1, P̄ = 2 → Lc = 2/4, x̂ = 1 + (3 − 1)/2 = 2, P̂ = 1; then with
  // u = 0.5: x̄ = 2.5, P̄ = 1 + W.
  kf.reset(VectorXd::Constant(1, 1.0), 2 * one);
  EXPECT_NEAR(kf.correct(VectorXd::Constant(1, 3.0))[0], 2.0, 1e-15);
  EXPECT_NEAR(kf.gain()(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(kf.covariance()(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(kf.innovation()[0], 2.0, 1e-15);
  EXPECT_NEAR(kf.nis(), 1.0, 1e-15);  // 2² / 4
  kf.predict(VectorXd::Constant(1, 0.5));
  EXPECT_NEAR(kf.prediction()[0], 2.5, 1e-15);
  EXPECT_NEAR(kf.predicted_covariance()(0, 0), 1.0 + W, 1e-15);
}

TEST(KalmanFilter, JosephFormKeepsTheCovarianceSymmetricPositiveSemidefinite) {
  // Nearly perfect sensors (V = 1e-14) and a vague prior: the short form (I − Lc D) P̄ loses
  // symmetry and definiteness in floating point; the Joseph form, symmetrised, does not.
  Pendulum s;
  const int nx = 4;
  const MatrixXd V = diag({1e-14, 1e-14});
  const MatrixXd P0 = diag({1e2, 1e4, 1e2, 1e4});
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, V, VectorXd::Zero(nx), P0);
  NoiseStream noise(3, 0);
  double worst_asym = 0, worst_eig = 0, short_asym = 0, short_eig = 0;
  MatrixXd P_short = P0;  // the same recursion with P̂ = (I − Lc D) P̄
  const MatrixXd I = MatrixXd::Identity(nx, nx);
  const auto min_eig = [](const MatrixXd& P) {
    const MatrixXd sym = 0.5 * (P + P.transpose());
    return Eigen::SelfAdjointEigenSolver<MatrixXd>(sym).eigenvalues().minCoeff() / P.norm();
  };
  for (int k = 0; k < 2000; ++k) {
    VectorXd y(2);
    y << noise.normal(0.1), noise.normal(0.1);
    kf.correct(y);
    const MatrixXd& P = kf.covariance();
    worst_asym = std::max(worst_asym, (P - P.transpose()).cwiseAbs().maxCoeff());
    worst_eig = std::min(worst_eig, min_eig(P));
    kf.predict(VectorXd::Zero(1));

    const MatrixXd S = s.d.D * P_short * s.d.D.transpose() + V;
    const MatrixXd L = P_short * s.d.D.transpose() * S.inverse();
    const MatrixXd P_hat_short = (I - L * s.d.D) * P_short;
    short_asym = std::max(short_asym, (P_hat_short - P_hat_short.transpose()).norm() /
                                          P_hat_short.norm());
    short_eig = std::min(short_eig, min_eig(P_hat_short));
    P_short = s.d.Phi * P_hat_short * s.d.Phi.transpose() + kf.process_noise();
  }
  EXPECT_EQ(worst_asym, 0.0);
  EXPECT_GE(worst_eig, -1e-15);
  std::cout << "short form: relative asymmetry " << short_asym << ", relative smallest "
            << "eigenvalue " << short_eig << "; Joseph form: " << worst_asym << ", " << worst_eig
            << "\n";
  EXPECT_GT(short_asym, 1e-6);  // the case does tell the two forms apart
  EXPECT_LT(short_eig, -1e-12);
}

TEST(SteadyStateKalmanFilter, AgreesWithTheTimeVaryingFilterOnceConverged) {
  Pendulum s;
  const int nx = 4;
  const VectorXd x0 = VectorXd::Zero(nx);
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, x0, s.P0);
  SteadyStateKalmanFilter sskf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, x0);
  NoiseStream noise(11, 0);
  VectorXd x = VectorXd::Zero(nx);
  double late_diff = 0;
  for (int k = 0; k < 4000; ++k) {
    const VectorXd y = s.d.D * x + gaussian(noise, s.V);
    const VectorXd a = kf.correct(y), b = sskf.correct(y);
    if (k > 3000) late_diff = std::max(late_diff, (a - b).norm());
    const VectorXd u = -s.d.K * a;
    kf.predict(u);
    sskf.predict(u);
    x = s.d.Phi * x + s.d.Gamma * (u + gaussian(noise, s.W));
  }
  // The two estimates' difference obeys the stable error dynamics driven by the gain
  // difference, which decays to zero.
  EXPECT_LT(late_diff, 1e-9);
  EXPECT_EQ(sskf.predicted_covariance(), sskf.solution().P_bar);
}

TEST(KalmanFilter, ExplicitGammaWIsUsedForTheProcessNoise) {
  Pendulum s;
  const MatrixXd Gw = MatrixXd::Identity(4, 4);
  const MatrixXd W = diag({1e-6, 2e-6, 3e-6, 4e-6});
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, W, s.V, VectorXd::Zero(4), s.P0, Gw);
  EXPECT_LT((kf.process_noise() - W).norm(), 1e-20);
}

// --- @throws ---------------------------------------------------------------------------

TEST(KalmanFilter, ThrowsForBadArguments) {
  Pendulum s;
  const MatrixXd& Phi = s.d.Phi;
  const MatrixXd& G = s.d.Gamma;
  const MatrixXd& D = s.d.D;
  const VectorXd x0 = VectorXd::Zero(4);
  EXPECT_THROW(KalmanFilter(MatrixXd::Zero(4, 3), G, D, s.W, s.V, x0, s.P0),
               std::invalid_argument);  // Φ not square
  EXPECT_THROW(KalmanFilter(Phi, MatrixXd::Zero(3, 1), D, s.W, s.V, x0, s.P0),
               std::invalid_argument);  // Γ rows
  EXPECT_THROW(KalmanFilter(Phi, G, MatrixXd::Zero(2, 3), s.W, s.V, x0, s.P0),
               std::invalid_argument);  // D columns
  EXPECT_THROW(KalmanFilter(Phi, G, D, diag({1, 1}), s.V, x0, s.P0),
               std::invalid_argument);  // W size
  EXPECT_THROW(KalmanFilter(Phi, G, D, diag({-1}), s.V, x0, s.P0),
               std::invalid_argument);  // W not PSD
  EXPECT_THROW(KalmanFilter(Phi, G, D, s.W, diag({1, 0}), x0, s.P0),
               std::invalid_argument);  // V not PD
  MatrixXd asym = s.V;
  asym(0, 1) = 1e-3;
  EXPECT_THROW(KalmanFilter(Phi, G, D, s.W, asym, x0, s.P0), std::invalid_argument);
  EXPECT_THROW(KalmanFilter(Phi, G, D, s.W, s.V, VectorXd::Zero(3), s.P0),
               std::invalid_argument);  // x0 size
  EXPECT_THROW(KalmanFilter(Phi, G, D, s.W, s.V, x0, -s.P0),
               std::invalid_argument);  // P0 not PSD
  EXPECT_THROW(KalmanFilter(Phi, G, D, s.W, s.V, x0, s.P0, MatrixXd::Zero(3, 1)),
               std::invalid_argument);  // Γw rows
  MatrixXd nan_phi = Phi;
  nan_phi(0, 0) = std::nan("");
  EXPECT_THROW(KalmanFilter(nan_phi, G, D, s.W, s.V, x0, s.P0), std::invalid_argument);
}

TEST(KalmanFilter, ThrowsForCallsOutOfTurnAndWrongSizes) {
  Pendulum s;
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, VectorXd::Zero(4), s.P0);
  EXPECT_THROW(kf.predict(VectorXd::Zero(1)), std::logic_error);  // before correct
  EXPECT_THROW(kf.correct(VectorXd::Zero(3)), std::invalid_argument);
  kf.correct(VectorXd::Zero(2));
  EXPECT_THROW(kf.correct(VectorXd::Zero(2)), std::logic_error);  // twice
  EXPECT_THROW(kf.predict(VectorXd::Zero(2)), std::invalid_argument);
  kf.predict(VectorXd::Zero(1));
  EXPECT_THROW(kf.reset(VectorXd::Zero(4), MatrixXd::Zero(3, 3)), std::invalid_argument);
}

TEST(SteadyStateKalmanFilter, ThrowsWhenTheModelIsNotDetectable) {
  // An unstable mode the sensor cannot see: (Φ, D) not detectable, no stabilising P̄∞.
  MatrixXd Phi = diag({1.1, 0.5});
  const MatrixXd G = MatrixXd::Ones(2, 1);
  MatrixXd D(1, 2);
  D << 0, 1;
  EXPECT_THROW(steady_state_kalman(Phi, G, D, diag({1}), diag({1})), std::invalid_argument);
  EXPECT_THROW(SteadyStateKalmanFilter(Phi, G, D, diag({1}), diag({1}), VectorXd::Zero(2)),
               std::invalid_argument);
  EXPECT_THROW(SteadyStateKalmanFilter(Phi, G, MatrixXd::Identity(2, 2), diag({1}),
                                       diag({1, 1}), VectorXd::Zero(3)),
               std::invalid_argument);  // x0 size
}

}  // namespace
}  // namespace furuta
