// Kalman matrices, numerical rank and PBH margins on textbook pairs and the single pendulum.
#include "furuta/runtime/control/controllability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "control_test_util.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(Controllability, KalmanMatricesOfAJordanBlock) {
  // A = [1 1; 0 1], B = [0; 1]: 𝒞 = [B AB] = [0 1; 1 1]; C = [1 0]: 𝒪 = [C; CA] = [1 0; 1 1].
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 1, 1, 0, 1;
  B << 0, 1;
  C << 1, 0;
  MatrixXd ctrb(2, 2), obsv(2, 2);
  ctrb << 0, 1, 1, 1;
  obsv << 1, 0, 1, 1;
  EXPECT_EQ(controllability_matrix(A, B), ctrb);
  EXPECT_EQ(observability_matrix(A, C), obsv);
  // Two inputs, three states: 3×6, block k = Aᵏ B.
  MatrixXd A3 = MatrixXd::Identity(3, 3) * 2.0, B3 = MatrixXd::Ones(3, 2);
  const MatrixXd C3 = controllability_matrix(A3, B3);
  ASSERT_EQ(C3.rows(), 3);
  ASSERT_EQ(C3.cols(), 6);
  EXPECT_EQ(C3.rightCols(2), 4.0 * B3);
}

TEST(Controllability, TextbookControllablePair) {
  // A = [0 1; −2 −3] (poles −1, −2), B = [0; 1]: 𝒞 = [0 1; 1 −3], det = −1.
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -2, -3;
  B << 0, 1;
  const NumericalRank r = numerical_rank(controllability_matrix(A, B));
  EXPECT_EQ(r.rank, 2);
  // Singular values of [0 1; 1 −3]: √((11 ± √117)/2).
  EXPECT_NEAR(r.singular_values(0), std::sqrt((11 + std::sqrt(117.0)) / 2), 1e-14);
  EXPECT_NEAR(r.singular_values(1), std::sqrt((11 - std::sqrt(117.0)) / 2), 1e-14);
  for (const PbhMode& m : pbh_controllability(A, B)) {
    EXPECT_TRUE(m.full_rank);
    EXPECT_GT(m.margin, 0.05);
  }
}

TEST(Controllability, TextbookUncontrollablePair) {
  // A = diag(1, 2), B = [1; 0]: the mode 2 is not reached; 𝒞 = [1 1; 0 0] has rank 1.
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, 2;
  B << 1, 0;
  EXPECT_EQ(numerical_rank(controllability_matrix(A, B)).rank, 1);
  const std::vector<PbhMode> modes = pbh_controllability(A, B);
  ASSERT_EQ(modes.size(), 2u);
  for (const PbhMode& m : modes) {
    if (std::abs(m.eigenvalue - 2.0) < 1e-12) {
      EXPECT_FALSE(m.full_rank);
      EXPECT_LT(m.margin, 1e-15);
    } else {
      EXPECT_NEAR(m.eigenvalue.real(), 1.0, 1e-12);
      EXPECT_TRUE(m.full_rank);
    }
  }
}

TEST(Controllability, PbhMarginOfANearlyUncontrollableModeIsAnalytic) {
  // A = diag(0.5, 2), B = [1; δ]. At λ = 2, M = [1.5 0 1; 0 0 δ]: MMᵀ = [3.25 δ; δ δ²] with
  // trace t = 3.25 + δ² and determinant 2.25δ², so σ_min² = 2·2.25δ²/(t + √(t² − 9δ²)).
  // ‖[A B]‖₂² is the larger eigenvalue of [1.25 δ; δ 4 + δ²].
  for (double delta : {1e-2, 1e-6, 1e-12}) {
    MatrixXd A(2, 2), B(2, 1);
    A << 0.5, 0, 0, 2;
    B << 1, delta;
    const double t = 3.25 + delta * delta;
    const double smin = std::sqrt(4.5 * delta * delta / (t + std::sqrt(t * t - 9 * delta * delta)));
    const double s = 5.25 + delta * delta, det = 1.25 * (4 + delta * delta) - delta * delta;
    const double smax = std::sqrt((s + std::sqrt(s * s - 4 * det)) / 2);
    for (const PbhMode& m : pbh_controllability(A, B)) {
      if (std::abs(m.eigenvalue - 2.0) > 1e-9) continue;
      // The SVD gives σ_min to about ε σ_max absolutely.
      EXPECT_NEAR(m.margin, smin / smax, 1e-12 * smin / smax + 1e-15) << "δ = " << delta;
      EXPECT_EQ(m.full_rank, delta > 1e-9) << "δ = " << delta;
    }
  }
}

TEST(Observability, SinglePendulumUprightWithPositionsOnly) {
  // Linearised upright, T = 0.01, y = D x = [θ1, θ2]: observable (rank 4).
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel s = test::linearize_and_sample(model, "upright", 0.01);
  MatrixXd D(2, 4);
  D << 1, 0, 0, 0, 0, 0, 1, 0;
  const MatrixXd O = observability_matrix(s.d.Phi, D);
  ASSERT_EQ(O.rows(), 8);
  EXPECT_EQ(numerical_rank(O).rank, 4);
  for (const PbhMode& m : pbh_observability(s.d.Phi, D)) EXPECT_TRUE(m.full_rank);
  // And controllable from the arm torque.
  EXPECT_EQ(numerical_rank(controllability_matrix(s.d.Phi, s.d.Gamma)).rank, 4);
}

TEST(Observability, ArmVelocityAloneCannotSeeTheArmAngle) {
  // The arm angle is cyclic: Φ e₀ = e₀ (λ = 1) and D e₀ = 0 for D = [0 1 0 0].
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel s = test::linearize_and_sample(model, "upright", 0.01);
  MatrixXd D(1, 4);
  D << 0, 1, 0, 0;
  EXPECT_EQ(numerical_rank(observability_matrix(s.d.Phi, D)).rank, 3);
  int lost = 0;
  for (const PbhMode& m : pbh_observability(s.d.Phi, D)) {
    if (!m.full_rank) {
      ++lost;
      EXPECT_NEAR(m.eigenvalue.real(), 1.0, 1e-12);
      EXPECT_LT(m.margin, 1e-14);
    }
  }
  EXPECT_EQ(lost, 1);
}

TEST(NumericalRank, DefaultToleranceIsMaxDimTimesEpsTimesSigmaMax) {
  MatrixXd M = MatrixXd::Zero(3, 4);
  M(0, 0) = 3, M(1, 1) = 2, M(2, 2) = 1e-20;
  const NumericalRank r = numerical_rank(M);
  EXPECT_EQ(r.rank, 2);
  EXPECT_DOUBLE_EQ(r.tolerance, 4 * kEps * 3);
  ASSERT_EQ(r.singular_values.size(), 3);
  EXPECT_DOUBLE_EQ(r.singular_values(0), 3);
  EXPECT_DOUBLE_EQ(r.singular_values(1), 2);
  // A caller's tolerance is used as given.
  const NumericalRank r2 = numerical_rank(M, 2.5);
  EXPECT_EQ(r2.rank, 1);
  EXPECT_EQ(r2.tolerance, 2.5);
  EXPECT_EQ(numerical_rank(MatrixXd::Zero(2, 2)).rank, 0);
}

TEST(Controllability, ThrowsForBadSizes) {
  EXPECT_THROW(controllability_matrix(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 1)),
               std::invalid_argument);
  EXPECT_THROW(controllability_matrix(MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 1)),
               std::invalid_argument);
  EXPECT_THROW(observability_matrix(MatrixXd::Zero(2, 3), MatrixXd::Zero(1, 2)),
               std::invalid_argument);
  EXPECT_THROW(observability_matrix(MatrixXd::Zero(2, 2), MatrixXd::Zero(1, 3)),
               std::invalid_argument);
  EXPECT_THROW(pbh_controllability(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 1)),
               std::invalid_argument);
  EXPECT_THROW(pbh_controllability(MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 1)),
               std::invalid_argument);
  EXPECT_THROW(pbh_observability(MatrixXd::Zero(2, 3), MatrixXd::Zero(1, 2)),
               std::invalid_argument);
  EXPECT_THROW(pbh_observability(MatrixXd::Zero(2, 2), MatrixXd::Zero(1, 3)),
               std::invalid_argument);
}

TEST(Controllability, ThrowsForNonFiniteEntries) {
  MatrixXd A = MatrixXd::Zero(2, 2), B = MatrixXd::Zero(2, 1);
  A(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(pbh_controllability(A, B), std::invalid_argument);
  EXPECT_THROW(pbh_observability(A, B.transpose()), std::invalid_argument);
  EXPECT_THROW(numerical_rank(A), std::invalid_argument);
  A(0, 0) = 0;
  B(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(pbh_controllability(A, B), std::invalid_argument);
  EXPECT_THROW(pbh_observability(A, B.transpose()), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
