// Time-varying LQR: at an equilibrium it is the DARE's LQR; along a trajectory its first gain
// is the one the batch least-squares solution of the finite-horizon problem gives.
#include "furuta/runtime/control/tvlqr.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "control_test_util.hpp"
#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/control/dare.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(Tvlqr, AtAnEquilibriumWithTheDareTerminalCostItIsTheLqr) {
  const GeneratedModel<furuta_single::Model> model;
  const double T = 0.01;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", T);
  const MatrixXd Q = VectorXd::Ones(4).asDiagonal(), R = MatrixXd::Identity(1, 1);
  const LqrResult lqr = dlqr(m.d.Phi, m.d.Gamma, Q, R);
  const std::vector<VectorXd> x(40, VectorXd::Zero(4)), u(39, VectorXd::Zero(1));
  const TvlqrResult r = tvlqr(model, x, u, T, Q, R, lqr.S);
  ASSERT_EQ(r.K.size(), 39u);
  ASSERT_EQ(r.S.size(), 40u);
  for (std::size_t k = 0; k < r.K.size(); ++k) {
    EXPECT_LT(test::rel_error(r.K[k], lqr.K), 1e-9) << k;
    EXPECT_LT(test::rel_error(r.S[k], lqr.S), 1e-9) << k;
  }
}

TEST(Tvlqr, FromZeroTerminalCostTheGainsApproachTheLqr) {
  const GeneratedModel<furuta_double::Model> model;
  const double T = 0.01;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", T);
  MatrixXd Q = VectorXd::Ones(6).asDiagonal();
  const MatrixXd R = MatrixXd::Identity(1, 1);
  const LqrResult lqr = dlqr(m.d.Phi, m.d.Gamma, Q, R);
  const std::vector<VectorXd> x(3001, VectorXd::Zero(6)), u(3000, VectorXd::Zero(1));
  const TvlqrResult r = tvlqr(model, x, u, T, Q, R, MatrixXd::Zero(6, 6));
  EXPECT_GT(test::rel_error(r.K.back(), lqr.K), 0.1);   // one step from the end: far from it
  EXPECT_LT(test::rel_error(r.K.front(), lqr.K), 1e-6); // 30 s before it: converged
}

TEST(Tvlqr, FirstGainEqualsTheBatchLeastSquaresSolution) {
  // A trajectory of the single pendulum far from any equilibrium: x̄_k from Euler steps under
  // a varying torque (any sequence serves: the recursion only linearises along it).
  const GeneratedModel<furuta_single::Model> model;
  const double T = 0.02;
  const std::size_t N = 6;
  std::vector<VectorXd> x{(VectorXd(4) << 0.3, 1.0, 2.5, -3.0).finished()}, u;
  for (std::size_t k = 0; k < N; ++k) {
    u.push_back(VectorXd::Constant(1, 0.5 * std::sin(double(k))));
    x.push_back(x.back() + T * model.f(x.back(), u.back()));
  }
  const MatrixXd Q = (VectorXd(4) << 2, 0.1, 5, 0.3).finished().asDiagonal();
  const MatrixXd R = MatrixXd::Identity(1, 1) * 0.7;
  const MatrixXd SN = (VectorXd(4) << 10, 1, 20, 2).finished().asDiagonal();
  const TvlqrResult r = tvlqr(model, x, u, T, Q, R, SN);

  // Φ_k, Γ_k are the ZOH of the analytic Jacobians at the knots.
  for (std::size_t k = 0; k < N; ++k) {
    MatrixXd F, G;
    model.jacobians(x[k], u[k], F, G);
    const Discretization d = c2d(F, G, T);
    EXPECT_LT(test::rel_error(r.Phi[k], d.Phi), 1e-14);
    EXPECT_LT(test::rel_error(r.Gamma[k], d.Gamma), 1e-14);
  }
  // Batch: δX = [δx_1; …; δx_N] = 𝒜 δx_0 + ℬ δU; minimise δx_0ᵀQδx_0 + δXᵀ𝒬δX + δUᵀℛδU
  // (𝒬 = diag(Q, …, Q, S_N)): δU* = −(ℬᵀ𝒬ℬ + ℛ)⁻¹ ℬᵀ𝒬𝒜 δx_0, whose first row block is −K_0.
  const int n = 4, mu = 1;
  MatrixXd A = MatrixXd::Zero(N * n, n), B = MatrixXd::Zero(N * n, N * mu);
  MatrixXd P = MatrixXd::Identity(n, n);  // Φ_{k−1} ⋯ Φ_0
  for (std::size_t k = 0; k < N; ++k) {
    P = r.Phi[k] * P;
    A.block(k * n, 0, n, n) = P;
    for (std::size_t j = 0; j <= k; ++j) {
      MatrixXd M = r.Gamma[j];
      for (std::size_t i = j + 1; i <= k; ++i) M = r.Phi[i] * M;
      B.block(k * n, j * mu, n, mu) = M;
    }
  }
  MatrixXd Qb = MatrixXd::Zero(N * n, N * n), Rb = MatrixXd::Zero(N * mu, N * mu);
  for (std::size_t k = 0; k < N; ++k) {
    Qb.block(k * n, k * n, n, n) = k + 1 == N ? SN : Q;
    Rb.block(k * mu, k * mu, mu, mu) = R;
  }
  const MatrixXd gain = (B.transpose() * Qb * B + Rb).ldlt().solve(B.transpose() * Qb * A);
  EXPECT_LT(test::rel_error(r.K[0], gain.topRows(mu)), 1e-9);
  // And the cost-to-go: S_0 = Q + 𝒜ᵀ𝒬𝒜 − 𝒜ᵀ𝒬ℬ(ℬᵀ𝒬ℬ + ℛ)⁻¹ℬᵀ𝒬𝒜.
  const MatrixXd S0 = Q + A.transpose() * Qb * A - A.transpose() * Qb * B * gain;
  EXPECT_LT(test::rel_error(r.S[0], S0), 1e-9);
}

TEST(Tvlqr, RejectsBadArguments) {
  const GeneratedModel<furuta_single::Model> model;
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = MatrixXd::Identity(1, 1), S = Q;
  const std::vector<VectorXd> x(3, VectorXd::Zero(4)), u(2, VectorXd::Zero(1));
  EXPECT_THROW(tvlqr(model, {VectorXd::Zero(4)}, {}, 0.01, Q, R, S), std::invalid_argument);
  EXPECT_THROW(tvlqr(model, x, {VectorXd::Zero(1)}, 0.01, Q, R, S), std::invalid_argument);
  EXPECT_THROW(tvlqr(model, x, u, 0.0, Q, R, S), std::invalid_argument);
  EXPECT_THROW(tvlqr(model, x, u, 0.01, Q, MatrixXd::Zero(1, 1), S), std::invalid_argument);
  EXPECT_THROW(tvlqr(model, x, u, 0.01, MatrixXd::Identity(3, 3), R, S), std::invalid_argument);
  std::vector<VectorXd> bad = x;
  bad[1](0) = NAN;
  EXPECT_THROW(tvlqr(model, bad, u, 0.01, Q, R, S), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
