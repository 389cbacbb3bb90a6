// expm against the power series, closed forms, exp(A)exp(−A) = I, and large norms.
#include "furuta/runtime/numerics/expm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <tuple>

#include "../control/control_test_util.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using test::kPi;
using test::rel_error;

// Σ_{k=0}^{K} A^k/k!, summed until the terms stop contributing. Accurate for matrices with
// nonnegative entries (no cancellation between terms).
MatrixXd series(const MatrixXd& A) {
  const Eigen::Index n = A.rows();
  MatrixXd sum = MatrixXd::Identity(n, n), term = MatrixXd::Identity(n, n);
  for (int k = 1; k < 400; ++k) {
    term = term * A / static_cast<double>(k);
    sum += term;
    if (term.cwiseAbs().maxCoeff() <= 1e-18 * sum.cwiseAbs().maxCoeff()) break;
  }
  return sum;
}

TEST(Expm, MatchesTheSeriesForEveryPadeDegreeAndWithScaling) {
  // ‖A‖₁ in each degree's range (θ3 = 0.015, θ5 = 0.25, θ7 = 0.95, θ9 = 2.1, θ13 = 5.4) and
  // beyond θ13 (scaling and squaring).
  std::mt19937 rng(1);
  for (double norm : {0.01, 0.2, 0.9, 2.0, 5.0, 12.0, 40.0}) {
    MatrixXd A = test::random_matrix(rng, 5, 5, 0.0, 1.0);
    A *= norm / test::norm1(A);
    EXPECT_LT(rel_error(expm(A), series(A)), 1e-13 * std::max(1.0, std::exp(norm)))
        << "‖A‖₁ = " << norm;
  }
}

TEST(Expm, RotationGeneratorGivesCosineAndSine) {
  // exp([0 −ω; ω 0] t) = [cos ωt −sin ωt; sin ωt cos ωt], also for ωt = 100 (s = 5 squarings).
  for (double wt : {0.3, 2.0, 100.0}) {
    MatrixXd A(2, 2);
    A << 0, -wt, wt, 0;
    MatrixXd R(2, 2);
    R << std::cos(wt), -std::sin(wt), std::sin(wt), std::cos(wt);
    EXPECT_LT((expm(A) - R).cwiseAbs().maxCoeff(), 1e-15 * std::max(1.0, wt) * 10)
        << "ωt = " << wt;
  }
}

TEST(Expm, NilpotentIsAFinitePolynomial) {
  // N strictly upper triangular 4×4: N⁴ = 0, e^N = I + N + N²/2 + N³/6 exactly.
  MatrixXd N = MatrixXd::Zero(4, 4);
  N << 0, 1, 2, 3, 0, 0, 4, 5, 0, 0, 0, 6, 0, 0, 0, 0;
  const MatrixXd I = MatrixXd::Identity(4, 4);
  const MatrixXd expected = I + N + N * N / 2.0 + N * N * N / 6.0;
  EXPECT_LT(rel_error(expm(N), expected), 1e-15);
}

TEST(Expm, DiagonalizableIsVExpLambdaVinv) {
  std::mt19937 rng(2);
  const MatrixXd V = MatrixXd::Identity(4, 4) + 0.3 * test::random_matrix(rng, 4, 4);
  Eigen::VectorXd lambda(4);
  lambda << -3.0, -1.0, 0.5, 2.0;
  const MatrixXd A = V * lambda.asDiagonal() * V.inverse();
  const MatrixXd expected = V * lambda.array().exp().matrix().asDiagonal() * V.inverse();
  EXPECT_LT(rel_error(expm(A), expected), 1e-13);
}

TEST(Expm, ExpOfMinusAIsTheInverse) {
  std::mt19937 rng(3);
  for (double norm : {0.1, 1.0, 3.0, 8.0}) {
    MatrixXd A = test::random_matrix(rng, 6, 6);
    A *= norm / test::norm1(A);
    EXPECT_LT((expm(A) * expm(-A) - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-13)
        << "‖A‖₁ = " << norm;
  }
}

TEST(Expm, StiffAndLargeNormTriangularClosedForms) {
  // exp([a c; 0 b]) = [eᵃ c(eᵇ − eᵃ)/(b − a); 0 eᵇ].
  auto closed_form = [](double a, double b, double c) {
    MatrixXd E(2, 2);
    E << std::exp(a), c * (std::exp(b) - std::exp(a)) / (b - a), 0.0, std::exp(b);
    return E;
  };
  for (auto [a, b, c] : {std::tuple{-1000.0, -1.0, 1.0}, std::tuple{10.0, 20.0, 1.0},
                         std::tuple{-50.0, 30.0, 5.0}}) {
    MatrixXd A(2, 2);
    A << a, c, 0.0, b;
    const MatrixXd expected = closed_form(a, b, c);
    const MatrixXd E = expm(A);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(E(i, j), expected(i, j), 1e-12 * expected.cwiseAbs().maxCoeff())
            << "a = " << a << ", b = " << b << ", entry " << i << j;
  }
}

TEST(Expm, ZeroAndEmpty) {
  EXPECT_EQ(expm(MatrixXd::Zero(3, 3)), MatrixXd::Identity(3, 3));
  EXPECT_EQ(expm(MatrixXd(0, 0)).size(), 0);
}

TEST(Expm, ThrowsForNonSquare) { EXPECT_THROW(expm(MatrixXd::Zero(2, 3)), std::invalid_argument); }

TEST(Expm, ThrowsForNonFinite) {
  MatrixXd A = MatrixXd::Zero(2, 2);
  A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(expm(A), std::invalid_argument);
  A(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(expm(A), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
