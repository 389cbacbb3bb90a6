// c2d against the truncated series, a scalar system by hand and the double integrator.
#include "furuta/runtime/control/c2d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "control_test_util.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using test::rel_error;

TEST(C2d, MatchesTheTruncatedSeriesForASmallPeriod) {
  // Φ = Σ (FT)ᵏ/k!, Γ0 = Σ Fᵏ Tᵏ⁺¹/(k+1)!, 20 terms (‖FT‖ ≈ 0.03: the tail is < 1e-40).
  std::mt19937 rng(4);
  const MatrixXd F = 3.0 * test::random_matrix(rng, 4, 4);
  const MatrixXd G = test::random_matrix(rng, 4, 2);
  const double T = 0.01;
  MatrixXd Phi = MatrixXd::Zero(4, 4), Gamma0 = MatrixXd::Zero(4, 4);
  MatrixXd Fk = MatrixXd::Identity(4, 4);  // Fᵏ
  double fact = 1.0;                       // k!
  for (int k = 0; k < 20; ++k) {
    Phi += Fk * std::pow(T, k) / fact;
    Gamma0 += Fk * std::pow(T, k + 1) / (fact * (k + 1));
    Fk = Fk * F;
    fact *= k + 1;
  }
  const Discretization d = c2d(F, G, T);
  EXPECT_LT(rel_error(d.Phi, Phi), 1e-15);
  EXPECT_LT((d.Gamma0 - Gamma0).cwiseAbs().maxCoeff(), 1e-17);
  EXPECT_LT((d.Gamma - Gamma0 * G).cwiseAbs().maxCoeff(), 1e-17);
  EXPECT_EQ(d.dt, T);
}

TEST(C2d, ScalarSystemByHand) {
  // ẋ = a x + b u:  Φ = e^{aT}, Γ0 = (e^{aT} − 1)/a, Γ = b Γ0.
  const double a = -2.0, b = 3.0, T = 0.5;
  const Discretization d = c2d(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b), T);
  EXPECT_NEAR(d.Phi(0, 0), std::exp(a * T), 1e-15);
  EXPECT_NEAR(d.Gamma0(0, 0), (std::exp(a * T) - 1.0) / a, 1e-15);
  EXPECT_NEAR(d.Gamma(0, 0), b * (std::exp(a * T) - 1.0) / a, 1e-15);
}

TEST(C2d, DoubleIntegratorExactly) {
  // F = [0 1; 0 0], G = [0; 1]: Φ = [1 T; 0 1], Γ0 = [T T²/2; 0 T], Γ = [T²/2; T].
  MatrixXd F(2, 2), G(2, 1);
  F << 0, 1, 0, 0;
  G << 0, 1;
  for (double T : {0.01, 0.1, 1.0, 7.0}) {
    const Discretization d = c2d(F, G, T);
    MatrixXd Phi(2, 2), Gamma0(2, 2), Gamma(2, 1);
    Phi << 1, T, 0, 1;
    Gamma0 << T, T * T / 2, 0, T;
    Gamma << T * T / 2, T;
    EXPECT_LT(rel_error(d.Phi, Phi), 1e-15) << "T = " << T;
    EXPECT_LT(rel_error(d.Gamma0, Gamma0), 1e-15) << "T = " << T;
    EXPECT_LT(rel_error(d.Gamma, Gamma), 1e-15) << "T = " << T;
  }
}

TEST(C2d, Gamma0SatisfiesTheIntegralIdentity) {
  // ∫₀ᵀ e^{Fs} ds · F = e^{FT} − I for any F (here the single pendulum's, T = 0.01 and 1).
  std::mt19937 rng(5);
  const MatrixXd F = 5.0 * test::random_matrix(rng, 5, 5);
  for (double T : {0.01, 1.0}) {
    const Discretization d = c2d(F, MatrixXd::Zero(5, 0), T);
    EXPECT_LT(rel_error(d.Gamma0 * F, d.Phi - MatrixXd::Identity(5, 5)), 1e-12) << "T = " << T;
    EXPECT_EQ(d.Gamma.cols(), 0);
  }
}

TEST(C2d, ThrowsForANonPositivePeriod) {
  const MatrixXd F = MatrixXd::Zero(2, 2), G = MatrixXd::Zero(2, 1);
  EXPECT_THROW(c2d(F, G, 0.0), std::invalid_argument);
  EXPECT_THROW(c2d(F, G, -0.01), std::invalid_argument);
  EXPECT_THROW(c2d(F, G, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(c2d(F, G, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(C2d, ThrowsForNonSquareF) {
  EXPECT_THROW(c2d(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 1), 0.1), std::invalid_argument);
}

TEST(C2d, ThrowsForMismatchedG) {
  EXPECT_THROW(c2d(MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 1), 0.1), std::invalid_argument);
}

TEST(C2d, ThrowsForNonFiniteEntries) {
  MatrixXd F = MatrixXd::Zero(2, 2), G = MatrixXd::Zero(2, 1);
  F(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(c2d(F, G, 0.1), std::invalid_argument);
  F(1, 0) = 0.0;
  G(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c2d(F, G, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
