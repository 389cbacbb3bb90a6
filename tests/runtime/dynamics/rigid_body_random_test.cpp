// RigidBodyModel on random chains (3–6 joints, random DH parameters, fixed rows in between,
// random physical inertias), both DH conventions: the algorithms against each other and
// against independent identities (Lagrange's equations via finite differences, power
// balance, an exact standard ↔ modified DH conversion).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <random>
#include <tuple>

#include "furuta/runtime/dynamics/rigid_body_model.hpp"
#include "rigid_body_test_util.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

double max_abs(const MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// (modified DH, number of joints, seed)
class RandomChain : public ::testing::TestWithParam<std::tuple<bool, int, int>> {
 protected:
  void SetUp() override {
    const auto [modified, joints, seed] = GetParam();
    rng_.seed(static_cast<unsigned>(seed));
    chain_ = test::random_chain(rng_, joints, modified);
    n_ = joints;
  }
  VectorXd rand(double scale) { return test::random_vector(rng_, n_, scale); }

  std::mt19937 rng_;
  DhTable chain_;
  int n_ = 0;
};

TEST_P(RandomChain, CrbaEqualsRneaColumnsAndIsSymmetricPositiveDefinite) {
  RigidBodyModel rb(chain_);
  ASSERT_EQ(rb.num_joints(), n_);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = rand(test::kPi);
    const MatrixXd H = rb.mass_matrix(q);
    MatrixXd Hr(n_, n_);
    for (int j = 0; j < n_; ++j)  // H e_j = RNEA(q, 0, e_j) without gravity
      Hr.col(j) = rb.inverse_dynamics(q, VectorXd::Zero(n_), VectorXd::Unit(n_, j), false);
    EXPECT_LT(max_abs(H - Hr), 1e-12 * (1 + max_abs(H)));
    EXPECT_LT(max_abs(H - H.transpose()), 1e-13 * (1 + max_abs(H)));
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(H);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(RandomChain, RneaIsMassMatrixPlusBiasPlusGravity) {
  RigidBodyModel rb(chain_);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = rand(test::kPi), qd = rand(3.0), qdd = rand(5.0);
    const VectorXd tau = rb.inverse_dynamics(q, qd, qdd, true);
    const VectorXd ref = rb.mass_matrix(q) * qdd + rb.bias(q, qd) + rb.gravity(q);
    EXPECT_LT((tau - ref).cwiseAbs().maxCoeff(), 1e-11 * (1 + tau.norm()));
    const VectorXd tau0 = rb.inverse_dynamics(q, qd, qdd, false);
    EXPECT_LT((tau - tau0 - rb.gravity(q)).cwiseAbs().maxCoeff(), 1e-11 * (1 + tau.norm()));
  }
}

TEST_P(RandomChain, AbaEqualsCrbaForwardDynamics) {
  RigidBodyModel rb(chain_);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = rand(test::kPi), qd = rand(3.0), u = test::random_vector(rng_, rb.num_inputs(), 2.0);
    const VectorXd a1 = rb.forward_dynamics(q, qd, u), a2 = rb.forward_dynamics_aba(q, qd, u);
    EXPECT_LT((a1 - a2).cwiseAbs().maxCoeff(), 1e-9 * (1 + a1.norm()));
    // and q̈ reproduces the joint forces through inverse dynamics
    VectorXd Q(n_);
    rb.generalized_forces(qd, u, Q);
    EXPECT_LT((rb.inverse_dynamics(q, qd, a1) - Q).cwiseAbs().maxCoeff(), 1e-10 * (1 + Q.norm()));
  }
}

TEST_P(RandomChain, GravityIsGradientOfPotentialEnergy) {
  // g(q) from the RNEA recursion vs ∂U/∂q of U = Σ m g z_c from the DH forward kinematics.
  RigidBodyModel rb(chain_);
  const VectorXd q = rand(test::kPi);
  const double d = 1e-6;
  const VectorXd g = rb.gravity(q);
  for (int k = 0; k < n_; ++k) {
    const VectorXd e = VectorXd::Unit(n_, k) * d;
    const double dU = (rb.potential_energy(q + e) - rb.potential_energy(q - e)) / (2 * d);
    EXPECT_NEAR(g(k), dU, 1e-7 * (1 + g.norm()));
  }
}

TEST_P(RandomChain, BiasEqualsChristoffelTerms) {
  // Lagrange: h_i = Σ_jk (∂H_ij/∂q_k − ½ ∂H_jk/∂q_i) q̇_j q̇_k, ∂H by central differences.
  RigidBodyModel rb(chain_);
  const VectorXd q = rand(test::kPi), qd = rand(2.0);
  const double d = 1e-5;
  std::vector<MatrixXd> dH(static_cast<std::size_t>(n_));
  for (int k = 0; k < n_; ++k) {
    const VectorXd e = VectorXd::Unit(n_, k) * d;
    dH[static_cast<std::size_t>(k)] = (rb.mass_matrix(q + e) - rb.mass_matrix(q - e)) / (2 * d);
  }
  VectorXd h = VectorXd::Zero(n_);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j)
      for (int k = 0; k < n_; ++k)
        h(i) += (dH[static_cast<std::size_t>(k)](i, j) -
                 0.5 * dH[static_cast<std::size_t>(i)](j, k)) * qd(j) * qd(k);
  const VectorXd hb = rb.bias(q, qd);
  EXPECT_LT((hb - h).cwiseAbs().maxCoeff(), 1e-6 * (1 + hb.norm()));
}

TEST_P(RandomChain, KineticEnergyAndPowerBalance) {
  RigidBodyModel rb(chain_);
  const int m = rb.num_inputs();
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = rand(test::kPi), qd = rand(2.0), u = test::random_vector(rng_, m, 2.0);
    // T from body velocities equals ½ q̇ᵀ H q̇ from CRBA.
    const double T = rb.kinetic_energy(q, qd);
    EXPECT_NEAR(T, 0.5 * qd.dot(rb.mass_matrix(q) * qd), 1e-12 * (1 + T));
    // d(T + U)/dt along the flow (one RK4 step of ±δ with u held) = q̇ᵀ (B u − b∘q̇).
    RigidBodyData data(rb);
    const auto f = [&](const VectorXd& x) {
      VectorXd xd(2 * n_);
      rb.state_derivative(data, x.data(), u.data(), xd.data());
      return xd;
    };
    VectorXd x(2 * n_);
    for (int k = 0; k < n_; ++k) x(2 * k) = q(k), x(2 * k + 1) = qd(k);
    const auto energy = [&](const VectorXd& s) {
      VectorXd qs(n_), vs(n_);
      for (int k = 0; k < n_; ++k) qs(k) = s(2 * k), vs(k) = s(2 * k + 1);
      return rb.kinetic_energy(qs, vs) + rb.potential_energy(qs);
    };
    const auto rk4 = [&](double h) {
      const VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                     k4 = f(x + h * k3);
      return VectorXd(x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
    };
    const double d = 1e-4;
    const double dE = (energy(rk4(d)) - energy(rk4(-d))) / (2 * d);
    VectorXd Q(n_);
    rb.generalized_forces(qd, u, Q);
    EXPECT_NEAR(dE, qd.dot(Q), 1e-6 * (1 + std::abs(qd.dot(Q)) + T));
  }
}

// Exact conversion of a standard-DH chain to modified DH: since Tx and Rx commute,
// A_1 ⋯ A_N = Rz(θ1)Tz(d1) · Π_{i≥2} [Rx(α_{i−1})Tx(a_{i−1}) Rz(θ_i)Tz(d_i)] · Rx(α_N)Tx(a_N),
// so modified row i = (α_{i−1}, a_{i−1}, θ_i, d_i) plus a closing fixed row (α_N, a_N). The
// modified frame i is the standard frame i before its Tx(a_i)Rx(α_i), and turns about the same
// axis; row i's body moves to it through that transform.
DhTable to_modified(const DhTable& s) {
  DhTable m = s;
  m.modified_dh = true;
  double prev_a = 0, prev_alpha = 0;
  for (ChainRow& r : m.rows) {
    const double a = r.a, alpha = r.alpha;
    r.a = prev_a;
    r.alpha = prev_alpha;
    prev_a = a;
    prev_alpha = alpha;
    if (!r.has_body) continue;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Vector3d c = R * Eigen::Vector3d(r.body.com[0], r.body.com[1], r.body.com[2]) +
                              Eigen::Vector3d(a, 0, 0);
    const Eigen::Matrix3d I =
        R * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.body.inertia.data()) *
        R.transpose();
    test::set_body(r, r.body.mass, c, I);
  }
  m.rows.push_back(test::fixed_row(prev_a, 0, prev_alpha, 0));
  return m;
}

TEST(RigidBodyConventions, StandardAndModifiedDhDescribeTheSameChain) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 3 + trial % 4;
    const DhTable s = test::random_chain(rng, n, false);
    RigidBodyModel a(s), b(to_modified(s));
    const VectorXd q = test::random_vector(rng, n, test::kPi), qd = test::random_vector(rng, n, 2);
    EXPECT_LT(max_abs(a.mass_matrix(q) - b.mass_matrix(q)), 1e-12);
    EXPECT_LT(max_abs(a.bias(q, qd) - b.bias(q, qd)), 1e-11);
    EXPECT_LT(max_abs(a.gravity(q) - b.gravity(q)), 1e-11);
    EXPECT_NEAR(a.potential_energy(q), b.potential_energy(q), 1e-11);
    EXPECT_NEAR(a.kinetic_energy(q, qd), b.kinetic_energy(q, qd), 1e-11);
    const ChainKinematics ka = a.forward_kinematics(q), kb = b.forward_kinematics(q);
    EXPECT_LT(max_abs(ka.frames.back() - kb.frames.back()), 1e-12);
    EXPECT_LT(max_abs(ka.joint_axes - kb.joint_axes), 1e-12);
    for (std::size_t i = 0; i < s.rows.size(); ++i) {  // a massless row's "COM" is its origin
      if (!s.rows[i].has_body) continue;
      const auto c = static_cast<Eigen::Index>(i);
      EXPECT_LT((ka.coms.col(c) - kb.coms.col(c)).norm(), 1e-12);
    }
  }
}

TEST(RigidBodyConventions, ChainWithoutJoints) {
  DhTable c;
  c.rows.push_back(test::fixed_row(0.1, 0.2, 0.3, 0.4));
  test::set_body(c.rows[0], 2.0, Eigen::Vector3d(0, 0, 0.5), Eigen::Matrix3d::Identity());
  RigidBodyModel rb(c);
  EXPECT_EQ(rb.num_joints(), 0);
  EXPECT_EQ(rb.mass_matrix(VectorXd()).size(), 0);
  EXPECT_EQ(rb.forward_dynamics(VectorXd(), VectorXd(), VectorXd()).size(), 0);
  EXPECT_DOUBLE_EQ(rb.kinetic_energy(VectorXd(), VectorXd()), 0.0);
  const ChainKinematics k = rb.forward_kinematics(VectorXd());
  EXPECT_NEAR(rb.potential_energy(VectorXd()), 2.0 * 9.81 * k.coms(2, 0), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Chains, RandomChain,
    ::testing::Combine(::testing::Bool(), ::testing::Values(3, 4, 5, 6), ::testing::Values(1, 2, 3)),
    [](const ::testing::TestParamInfo<RandomChain::ParamType>& info) {
      return std::string(std::get<0>(info.param) ? "modified" : "standard") + "_n" +
             std::to_string(std::get<1>(info.param)) + "_seed" +
             std::to_string(std::get<2>(info.param));
    });

}  // namespace
}  // namespace furuta
