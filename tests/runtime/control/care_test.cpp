// solve_care: closed forms, random systems, the single Furuta pendulum, errors.
#include "furuta/runtime/control/care.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include "control_test_util.hpp"
#include "furuta/runtime/control/dare.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd scalar(double v) { return MatrixXd::Constant(1, 1, v); }

void expect_stabilising_solution(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                 const MatrixXd& R, const RiccatiSolution& s, double tol) {
  EXPECT_LE(s.residual, tol);
  EXPECT_LE(test::care_residual_double(A, B, Q, R, s.X), tol);
  EXPECT_EQ(s.X, s.X.transpose());
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<MatrixXd>(s.X).eigenvalues()(0),
            -1e-12 * s.X.norm());
  const MatrixXd K = R.ldlt().solve(B.transpose() * s.X);
  EXPECT_LT(Eigen::EigenSolver<MatrixXd>(A - B * K).eigenvalues().real().maxCoeff(), 0.0);
}

TEST(Care, ScalarByHand) {
  // 2ax − b²x²/r + q = 0  ⇒  x = r(a + √(a² + b²q/r))/b².
  for (auto [a, b, q, r] : {std::tuple{1.0, 1.0, 1.0, 1.0}, std::tuple{-3.0, 2.0, 5.0, 0.5},
                            std::tuple{10.0, 0.1, 1.0, 1.0}}) {
    const RiccatiSolution s = solve_care(scalar(a), scalar(b), scalar(q), scalar(r));
    const double x = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * x) << "a = " << a;
    EXPECT_LE(s.residual, 1e-15);
  }
}

TEST(Care, DoubleIntegrator) {
  // A = [0 1; 0 0], B = [0; 1], Q = I, R = 1: X = [√3 1; 1 √3], K = BᵀX = [1 √3].
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const RiccatiSolution s = solve_care(A, B, MatrixXd::Identity(2, 2), scalar(1));
  const double r3 = std::sqrt(3.0);
  MatrixXd X(2, 2);
  X << r3, 1, 1, r3;
  EXPECT_LT((s.X - X).cwiseAbs().maxCoeff(), 1e-14);
  const MatrixXd K = B.transpose() * s.X;
  EXPECT_NEAR(K(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(K(0, 1), r3, 1e-14);
  expect_stabilising_solution(A, B, MatrixXd::Identity(2, 2), scalar(1), s, 1e-15);
}

TEST(Care, RandomStabilisableSystems) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 7, m = 1 + trial % 3;
    const MatrixXd A = 3.0 * test::random_matrix(rng, n, n) / std::sqrt(double(n));
    const MatrixXd B = test::random_matrix(rng, n, m);
    const MatrixXd Cq = test::random_matrix(rng, std::max(1, n / 2), n);
    const MatrixXd Q = Cq.transpose() * Cq;
    const MatrixXd N = test::random_matrix(rng, m, m);
    const MatrixXd R = N * N.transpose() + 0.1 * MatrixXd::Identity(m, m);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RiccatiSolution s = solve_care(A, B, Q, R);
    expect_stabilising_solution(A, B, Q, R, s, 1e-12);
  }
}

TEST(Care, FurutaSingleUpright) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = scalar(1);
  const RiccatiSolution s = solve_care(m.lin.F, m.lin.G, Q, R);
  expect_stabilising_solution(m.lin.F, m.lin.G, Q, R, s, 1e-13);
}

TEST(Care, AgreesWithTheSampledProblemAsTheSamplePeriodShrinks) {
  // The DARE of (Φ, Γ) with weights QT, RT tends to the CARE as T → 0: S_T = S + O(T).
  GeneratedModel<furuta_single::Model> model;
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = scalar(1);
  const test::SampledModel m0 = test::linearize_and_sample(model, "upright", 1e-3);
  const MatrixXd S = solve_care(m0.lin.F, m0.lin.G, Q, R).X;
  double previous = 1e300;
  for (double T : {1e-2, 1e-3, 1e-4}) {
    const test::SampledModel m = test::linearize_and_sample(model, "upright", T);
    const MatrixXd ST = solve_dare(m.d.Phi, m.d.Gamma, Q * T, R * T).X;
    const double err = (ST - S).norm() / S.norm();
    EXPECT_LT(err, 50 * T) << "T = " << T;
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(Care, FurutaDoubleUpright) {
  // Badly conditioned (‖X‖ ≈ 2e8, a nearly uncontrollable unstable mode): measured residual
  // 5e-13 in long double; in double the evaluation itself is good to only ~1e-9.
  GeneratedModel<furuta_double::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  const MatrixXd Q = (VectorXd(6) << 200, 1, 500, 1, 500, 1).finished().asDiagonal();
  const RiccatiSolution s = solve_care(m.lin.F, m.lin.G, Q, scalar(1));
  EXPECT_LE(s.residual, 1e-11);
  EXPECT_LE(test::care_residual_double(m.lin.F, m.lin.G, Q, scalar(1), s.X), 1e-8);
}

TEST(CareResidual, IsZeroAtTheSolution) {
  const double x = 1 + std::sqrt(2.0);
  EXPECT_LE(care_residual(scalar(1), scalar(1), scalar(1), scalar(1), scalar(x)), 1e-16);
  EXPECT_GT(care_residual(scalar(1), scalar(1), scalar(1), scalar(1), scalar(0.5)), 0.1);
  EXPECT_THROW(care_residual(scalar(1), scalar(1), scalar(1), scalar(1), MatrixXd::Zero(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(care_residual(scalar(1), scalar(1), scalar(1), scalar(-1), scalar(x)),
               std::invalid_argument);
}

template <class F>
std::string invalid_argument_message(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Care, ThrowsForBadSizes) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1), R = scalar(1);
  EXPECT_THROW(solve_care(MatrixXd::Zero(2, 3), B, I2, R), std::invalid_argument);
  EXPECT_THROW(solve_care(I2, MatrixXd::Ones(3, 1), I2, R), std::invalid_argument);
  EXPECT_THROW(solve_care(I2, B, MatrixXd::Identity(3, 3), R), std::invalid_argument);
  EXPECT_THROW(solve_care(I2, B, I2, MatrixXd::Identity(2, 2)), std::invalid_argument);
  MatrixXd Binf = B;
  Binf(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(solve_care(I2, Binf, I2, R), std::invalid_argument);
}

TEST(Care, ThrowsForRNotSymmetricPositiveDefinite) {
  const MatrixXd A = -MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1);
  const std::string msg =
      invalid_argument_message([&] { solve_care(A, B, MatrixXd::Identity(2, 2), scalar(-2)); });
  EXPECT_NE(msg.find("R must be symmetric positive definite: its smallest eigenvalue is -2"),
            std::string::npos)
      << msg;
}

TEST(Care, ThrowsForQNotSymmetricPositiveSemiDefinite) {
  const MatrixXd A = -MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1);
  MatrixXd Q(2, 2);
  Q << 0, 1, 1, 0;  // eigenvalues ±1
  const std::string msg = invalid_argument_message([&] { solve_care(A, B, Q, scalar(1)); });
  EXPECT_NE(msg.find("Q must be symmetric positive semi-definite: its smallest eigenvalue is -1"),
            std::string::npos)
      << msg;
}

TEST(Care, ThrowsForAnUnstabilisablePair) {
  // λ = 1 (Re λ ≥ 0) unreachable from B = [0; 1]; a marginal λ = 0 likewise.
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  const std::string msg = invalid_argument_message(
      [&] { solve_care(A, B, MatrixXd::Identity(2, 2), scalar(1)); });
  EXPECT_NE(msg.find("(A, B) is not stabilisable: the mode λ = 1 (Re λ = 1 ≥ 0)"),
            std::string::npos)
      << msg;
  A(0, 0) = 0.0;
  EXPECT_THROW(solve_care(A, B, MatrixXd::Identity(2, 2), scalar(1)), std::invalid_argument);
}

TEST(Care, ThrowsRuntimeErrorForImaginaryAxisHamiltonianEigenvalues) {
  // An undamped oscillator with Q = 0: the Hamiltonian keeps the eigenvalues ±i, so the sign
  // function does not exist (and there is no stabilising solution).
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -1, 0;
  B << 0, 1;
  EXPECT_THROW(solve_care(A, B, MatrixXd::Zero(2, 2), scalar(1)), std::runtime_error);
}

TEST(Care, ThrowsRuntimeErrorWhenTheIterationDoesNotConverge) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  RiccatiOptions opt;
  opt.max_iterations = 2;
  EXPECT_THROW(solve_care(m.lin.F, m.lin.G, MatrixXd::Identity(4, 4), scalar(1), opt),
               std::runtime_error);
}

}  // namespace
}  // namespace furuta
