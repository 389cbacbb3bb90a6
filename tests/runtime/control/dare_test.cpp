// solve_dare: closed forms, a published gain, the Furuta pendulums, random systems, errors.
#include "furuta/runtime/control/dare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "control_test_util.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd scalar(double v) { return MatrixXd::Constant(1, 1, v); }

// Checks that X is a stabilising, symmetric PSD solution with a small residual, measured here.
void expect_stabilising_solution(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                 const MatrixXd& R, const RiccatiSolution& s, double tol) {
  EXPECT_LE(s.residual, tol);
  EXPECT_LE(test::dare_residual_double(A, B, Q, R, s.X), tol);
  EXPECT_EQ(s.X, s.X.transpose());
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<MatrixXd>(s.X).eigenvalues()(0),
            -1e-12 * s.X.norm());
  const MatrixXd K = (R + B.transpose() * s.X * B).ldlt().solve(B.transpose() * s.X * A);
  EXPECT_LT(test::spectral_radius(A - B * K), 1.0);
}

TEST(Dare, ScalarClosedForm) {
  // x = a²x − a²b²x²/(r + b²x) + q  ⇔  b²x² + (r − a²r − qb²)x − qr = 0; for a = 2, b = q =
  // r = 1: x² − 4x − 1 = 0, x = 2 + √5.
  const RiccatiSolution s = solve_dare(scalar(2), scalar(1), scalar(1), scalar(1));
  EXPECT_NEAR(s.X(0, 0), 2 + std::sqrt(5.0), 1e-14);
  EXPECT_LE(s.residual, 1e-15);
  // A stable a with q = 0: x = 0 is the stabilising solution.
  EXPECT_EQ(solve_dare(scalar(0.5), scalar(1), scalar(0), scalar(1)).X(0, 0), 0.0);
}

TEST(Dare, PublishedTwoStateCase) {
  // A = [9 0.2; 0 8], B = [0; 1], Q = [2 1; 1 2], R = 1: K = [394.61003, 16.76761].
  MatrixXd A(2, 2), B(2, 1), Q(2, 2);
  A << 9, 0.2, 0, 8;
  B << 0, 1;
  Q << 2, 1, 1, 2;
  const MatrixXd R = scalar(1);
  const RiccatiSolution s = solve_dare(A, B, Q, R);
  expect_stabilising_solution(A, B, Q, R, s, 1e-10);
  const MatrixXd K = (R + B.transpose() * s.X * B).inverse() * B.transpose() * s.X * A;
  EXPECT_NEAR(K(0, 0), 394.61003, 1e-5);
  EXPECT_NEAR(K(0, 1), 16.76761, 1e-5);
}

TEST(Dare, SingularAIsFine) {
  // A nilpotent (SDA never inverts A): A = [0 1; 0 0], B = [0; 1], Q = I, R = 1.
  // X = Q + AᵀXA − AᵀXB(1 + x₂₂)⁻¹BᵀXA gives x₁₂ = 0, x₁₁ = 1, x₂₂ = 1 + x₁₁ = 2.
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const RiccatiSolution s = solve_dare(A, B, MatrixXd::Identity(2, 2), scalar(1));
  MatrixXd X(2, 2);
  X << 1, 0, 0, 2;
  EXPECT_LT((s.X - X).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Dare, FurutaSingleUprightSampled) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = scalar(1);
  const RiccatiSolution s = solve_dare(m.d.Phi, m.d.Gamma, Q, R);
  expect_stabilising_solution(m.d.Phi, m.d.Gamma, Q, R, s, 1e-10);
  EXPECT_LE(s.residual, 1e-14);  // measured 4e-17
  EXPECT_LT(s.iterations, 30);
}

TEST(Dare, FurutaDoubleUprightSampled) {
  // Thesis weights (ch. 2): 200, 500, 500 on the positions, 1 on the speeds and input.
  GeneratedModel<furuta_double::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  const MatrixXd Q = (VectorXd(6) << 200, 1, 500, 1, 500, 1).finished().asDiagonal();
  const MatrixXd R = scalar(1);
  const RiccatiSolution s = solve_dare(m.d.Phi, m.d.Gamma, Q, R);
  // ‖X‖ ≈ 2e10 (a nearly uncontrollable unstable mode, see thesis_double_lqr_test): measured
  // residual 4.5e-12 here and ~1e-11 when evaluated in double.
  expect_stabilising_solution(m.d.Phi, m.d.Gamma, Q, R, s, 1e-10);
}

TEST(Dare, RandomStabilisableSystems) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 7, m = 1 + trial % 3;
    // A with spectral radius up to ~2 (unstable modes are the interesting ones).
    const MatrixXd A = 2.0 * test::random_matrix(rng, n, n) / std::sqrt(double(n));
    const MatrixXd B = test::random_matrix(rng, n, m);
    const MatrixXd Cq = test::random_matrix(rng, std::max(1, n / 2), n);  // rank-deficient Q
    const MatrixXd Q = Cq.transpose() * Cq;
    const MatrixXd N = test::random_matrix(rng, m, m);
    const MatrixXd R = N * N.transpose() + 0.1 * MatrixXd::Identity(m, m);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RiccatiSolution s = solve_dare(A, B, Q, R);
    expect_stabilising_solution(A, B, Q, R, s, 1e-12);
  }
}

TEST(Dare, StabilisableButUncontrollable) {
  // An uncontrollable but stable mode (0.5) next to a controllable unstable one (2).
  MatrixXd A(2, 2), B(2, 1);
  A << 2, 1, 0, 0.5;
  B << 1, 0;
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = scalar(1);
  const RiccatiSolution s = solve_dare(A, B, Q, R);
  expect_stabilising_solution(A, B, Q, R, s, 1e-12);
}

TEST(Dare, UnbalancedAndUnrefinedOptionsStillSolve) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = scalar(1);
  RiccatiOptions opt;
  opt.balance = false;
  opt.max_refinement_steps = 0;
  const RiccatiSolution s = solve_dare(m.d.Phi, m.d.Gamma, Q, R, opt);
  EXPECT_EQ(s.refinement_steps, 0);
  EXPECT_LE(s.residual, 1e-12);
  EXPECT_LT((s.X - solve_dare(m.d.Phi, m.d.Gamma, Q, R).X).norm(), 1e-10 * s.X.norm());
}

TEST(DareResidual, IsZeroAtTheSolutionAndLargeElsewhere) {
  const MatrixXd A = scalar(2), B = scalar(1), Q = scalar(1), R = scalar(1);
  EXPECT_LE(dare_residual(A, B, Q, R, scalar(2 + std::sqrt(5.0))), 1e-16);
  EXPECT_GT(dare_residual(A, B, Q, R, scalar(1.0)), 0.1);
  EXPECT_THROW(dare_residual(A, B, Q, R, MatrixXd::Zero(2, 2)), std::invalid_argument);
  EXPECT_THROW(dare_residual(A, B, Q, R, scalar(-1.0)), std::invalid_argument);  // R + BᵀXB = 0
}

// The error message of f(), or "" if it did not throw std::invalid_argument.
template <class F>
std::string invalid_argument_message(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Dare, ThrowsForBadSizes) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1), R = scalar(1);
  EXPECT_THROW(solve_dare(MatrixXd::Zero(2, 3), B, I2, R), std::invalid_argument);
  EXPECT_THROW(solve_dare(MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(0, 0), R),
               std::invalid_argument);
  EXPECT_THROW(solve_dare(I2, MatrixXd::Ones(3, 1), I2, R), std::invalid_argument);
  EXPECT_THROW(solve_dare(I2, MatrixXd::Ones(2, 0), I2, MatrixXd(0, 0)), std::invalid_argument);
  EXPECT_THROW(solve_dare(I2, B, MatrixXd::Identity(3, 3), R), std::invalid_argument);
  EXPECT_THROW(solve_dare(I2, B, I2, MatrixXd::Identity(2, 2)), std::invalid_argument);
  MatrixXd Anan = I2;
  Anan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_dare(Anan, B, I2, R), std::invalid_argument);
}

TEST(Dare, ThrowsForRNotSymmetricPositiveDefinite) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2), B = MatrixXd::Identity(2, 2);
  MatrixXd R(2, 2);
  R << 1, 0.5, 0, 1;  // not symmetric
  EXPECT_NE(invalid_argument_message([&] { solve_dare(I2, B, I2, R); }).find("R must be symmetric"),
            std::string::npos);
  R << 1, 0, 0, -1;  // indefinite
  const std::string msg = invalid_argument_message([&] { solve_dare(I2, B, I2, R); });
  EXPECT_NE(msg.find("R must be symmetric positive definite: its smallest eigenvalue is -1"),
            std::string::npos)
      << msg;
  EXPECT_THROW(solve_dare(I2, B, I2, MatrixXd::Zero(2, 2)), std::invalid_argument);
}

TEST(Dare, ThrowsForQNotSymmetricPositiveSemiDefinite) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1), R = scalar(1);
  MatrixXd Q(2, 2);
  Q << 1, 1, 0, 1;  // not symmetric
  EXPECT_NE(invalid_argument_message([&] { solve_dare(I2, B, Q, R); }).find("Q must be symmetric"),
            std::string::npos);
  Q << 1, 0, 0, -0.5;  // indefinite
  const std::string msg = invalid_argument_message([&] { solve_dare(I2, B, Q, R); });
  EXPECT_NE(msg.find("Q must be symmetric positive semi-definite: its smallest eigenvalue is "
                     "-0.5"),
            std::string::npos)
      << msg;
}

TEST(Dare, ThrowsForAnUnstabilisablePair) {
  // λ = 2 unstable and unreachable from B = [0; 1].
  MatrixXd A(2, 2), B(2, 1);
  A << 2, 0, 0, 0.5;
  B << 0, 1;
  const std::string msg = invalid_argument_message(
      [&] { solve_dare(A, B, MatrixXd::Identity(2, 2), scalar(1)); });
  EXPECT_NE(msg.find("(A, B) is not stabilisable: the mode λ = 2 (|λ| = 2 ≥ 1)"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("PBH margin"), std::string::npos) << msg;
  // A unit-circle mode counts as unstable.
  A(0, 0) = 1.0;
  EXPECT_THROW(solve_dare(A, B, MatrixXd::Identity(2, 2), scalar(1)), std::invalid_argument);
}

TEST(Dare, ThrowsRuntimeErrorWithoutAStabilisingSolution) {
  // x⁺ = x + u with Q = 0: the cost never sees x, X = 0 and A − BK = 1 is not stable.
  EXPECT_THROW(solve_dare(scalar(1), scalar(1), scalar(0), scalar(1)), std::runtime_error);
}

TEST(Dare, ThrowsRuntimeErrorWhenTheIterationDoesNotConverge) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  RiccatiOptions opt;
  opt.max_iterations = 2;
  EXPECT_THROW(solve_dare(m.d.Phi, m.d.Gamma, MatrixXd::Identity(4, 4), scalar(1), opt),
               std::runtime_error);
}

}  // namespace
}  // namespace furuta
