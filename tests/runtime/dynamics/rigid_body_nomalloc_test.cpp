// The allocation-free path of RigidBodyModel: same numbers as the value-returning path, and
// no heap allocation by Eigen. This executable compiles the rigid-body sources itself with
// EIGEN_RUNTIME_NO_MALLOC and without NDEBUG (see CMakeLists.txt), so a forbidden allocation
// anywhere in them aborts through eigen_assert.
#include <gtest/gtest.h>

#include <random>

#include "furuta/runtime/dynamics/rigid_body_model.hpp"
#include "rigid_body_test_util.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test needs EIGEN_RUNTIME_NO_MALLOC"
#endif

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct NoMalloc {  // forbids Eigen heap allocation for its lifetime
  NoMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
};

TEST(RigidBodyNoMallocDeathTest, GuardIsActive) {
  // Makes sure the check below is not vacuous: allocating under the guard aborts.
  EXPECT_DEATH(
      {
        NoMalloc guard;
        VectorXd v(100);
        v.setZero();
      },
      "");
  // ... and it is active inside the rigid-body sources: the value-returning overload
  // allocates its result.
  std::mt19937 rng(5);
  RigidBodyModel rb(test::random_chain(rng, 3, false));
  const VectorXd q = VectorXd::Zero(3);
  EXPECT_DEATH(
      {
        NoMalloc guard;
        const MatrixXd H = rb.mass_matrix(q);
      },
      "");
}

class NoMallocChain : public ::testing::TestWithParam<bool> {};

TEST_P(NoMallocChain, AllocationFreePathMatchesAndDoesNotAllocate) {
  std::mt19937 rng(99);
  const DhTable chain = test::random_chain(rng, 5, GetParam());
  RigidBodyModel rb(chain);
  const int n = rb.num_joints(), m = rb.num_inputs();
  const VectorXd q = test::random_vector(rng, n, 3), qd = test::random_vector(rng, n, 2),
                 qdd = test::random_vector(rng, n, 4), u = test::random_vector(rng, m, 1);
  VectorXd x(2 * n), xdot(2 * n);
  for (int k = 0; k < n; ++k) x(2 * k) = q(k), x(2 * k + 1) = qd(k);

  // Reference values through the allocating overloads.
  const MatrixXd H_ref = rb.mass_matrix(q);
  const VectorXd tau_ref = rb.inverse_dynamics(q, qd, qdd, true);
  const VectorXd h_ref = rb.bias(q, qd), g_ref = rb.gravity(q);
  const VectorXd a_ref = rb.forward_dynamics(q, qd, u);
  const VectorXd aba_ref = rb.forward_dynamics_aba(q, qd, u);
  const ChainKinematics kin_ref = rb.forward_kinematics(q);
  const double T_ref = rb.kinetic_energy(q, qd), U_ref = rb.potential_energy(q);

  // Outputs allocated beforehand (a block of a larger matrix, too, through Ref).
  MatrixXd H(n, n), big = MatrixXd::Zero(n + 2, n + 3);
  VectorXd tau(n), h(n), g(n), a(n), aba(n), Q(n);
  ChainKinematics kin = kin_ref;
  double T = 0, U = 0;
  RigidBodyData d(rb);  // the workspace, made before the guard
  {
    NoMalloc guard;
    for (int rep = 0; rep < 3; ++rep) {
      rb.mass_matrix(d, q, H);
      rb.mass_matrix(d, q, big.block(1, 2, n, n));
      rb.inverse_dynamics(d, q, qd, qdd, true, tau);
      rb.bias(d, q, qd, h);
      rb.gravity(d, q, g);
      rb.generalized_forces(qd, u, Q);
      rb.forward_dynamics(d, q, qd, u, a);
      rb.forward_dynamics_aba(d, q, qd, u, aba);
      rb.forward_kinematics(q, kin);
      T = rb.kinetic_energy(d, q, qd);
      U = rb.potential_energy(d, q);
      rb.state_derivative(d, x.data(), u.data(), xdot.data());
    }
  }
  EXPECT_EQ(H, H_ref);
  EXPECT_EQ(MatrixXd(big.block(1, 2, n, n)), H_ref);
  EXPECT_EQ(tau, tau_ref);
  EXPECT_EQ(h, h_ref);
  EXPECT_EQ(g, g_ref);
  EXPECT_EQ(a, a_ref);
  EXPECT_EQ(aba, aba_ref);
  EXPECT_DOUBLE_EQ(T, T_ref);
  EXPECT_DOUBLE_EQ(U, U_ref);
  for (std::size_t i = 0; i < kin.frames.size(); ++i) EXPECT_EQ(kin.frames[i], kin_ref.frames[i]);
  EXPECT_EQ(kin.coms, kin_ref.coms);
  EXPECT_EQ(kin.joint_axes, kin_ref.joint_axes);
  EXPECT_EQ(kin.joint_origins, kin_ref.joint_origins);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(xdot(2 * k), qd(k));
    EXPECT_EQ(xdot(2 * k + 1), a_ref(k));
  }
}

INSTANTIATE_TEST_SUITE_P(Conventions, NoMallocChain, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return std::string(info.param ? "modified" : "standard");
                         });

}  // namespace
}  // namespace furuta
