// RigidBodyModel against closed forms derived by hand (in the comments) for the planar
// pendulum, the planar double pendulum and the single Furuta pendulum of the thesis.
#include <gtest/gtest.h>

#include <cmath>

#include "furuta/runtime/dynamics/rigid_body_model.hpp"
#include "rigid_body_test_util.hpp"

namespace furuta {
namespace {

using test::kPi;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kTol = 1e-12;
constexpr double kG = 9.81;

// A standard-DH fixed row Rx(90°) turns the axes so that the following joints turn about
// z1 = Rx(90°) e_z = (0, −1, 0), a horizontal axis: the motion happens in the vertical x0–z0
// plane. A revolute row [a = L, d = 0, α = 0, θ = q] turns x1 = x0 about (0, −1, 0) into
// x2 = (cos q, 0, sin q): q is measured from the horizontal x0 towards z0 (up). In plane
// coordinates (x0, z0) this is the usual planar textbook setting, gravity along −z0.
DhTable planar_chain(int links, const double* L, const double* lc, const double* m,
                          const double* Izz) {
  DhTable c;
  c.gravity = kG;
  c.rows.push_back(test::fixed_row(0, 0, kPi / 2, 0));
  for (int i = 0; i < links; ++i) {
    ChainRow r = test::revolute_row(L[i], 0, 0);
    r.actuated = true;
    // COM at lc from the joint along the link, i.e. at (lc − L, 0, 0) in the link's frame;
    // small inertia about the COM, Izz about the (parallel) joint axis direction.
    test::set_body(r, m[i], Vector3d(lc[i] - L[i], 0, 0),
                   Vector3d(0.3 * Izz[i], 0.7 * Izz[i], Izz[i]).asDiagonal());
    c.rows.push_back(r);
  }
  return c;
}

TEST(RigidBodyClosedForm, PlanarPendulum) {
  // z_c = lc sin q  →  U = m g lc sin q,  g(q) = m g lc cos q;  H = m lc² + Izz;  h = 0.
  const double L = 0.8, lc = 0.5, m = 1.3, Izz = 0.02;
  RigidBodyModel rb(planar_chain(1, &L, &lc, &m, &Izz));
  ASSERT_EQ(rb.num_joints(), 1);
  for (double q : {-2.0, -0.3, 0.0, 0.7, 1.9}) {
    const VectorXd qv = VectorXd::Constant(1, q);
    EXPECT_NEAR(rb.mass_matrix(qv)(0, 0), m * lc * lc + Izz, kTol);
    EXPECT_NEAR(rb.gravity(qv)(0), m * kG * lc * std::cos(q), kTol);
    EXPECT_NEAR(rb.potential_energy(qv), m * kG * lc * std::sin(q), kTol);
    EXPECT_NEAR(rb.bias(qv, VectorXd::Constant(1, 2.5))(0), 0.0, kTol);
    // τ = H q̈ + g.
    const double tau = rb.inverse_dynamics(qv, VectorXd::Constant(1, 1.5),
                                           VectorXd::Constant(1, -0.4))(0);
    EXPECT_NEAR(tau, (m * lc * lc + Izz) * -0.4 + m * kG * lc * std::cos(q), kTol);
    // COM in world coordinates.
    const ChainKinematics kin = rb.forward_kinematics(qv);
    EXPECT_NEAR(kin.coms(0, 1), lc * std::cos(q), kTol);
    EXPECT_NEAR(kin.coms(1, 1), 0.0, kTol);
    EXPECT_NEAR(kin.coms(2, 1), lc * std::sin(q), kTol);
  }
}

TEST(RigidBodyClosedForm, PlanarDoublePendulum) {
  // Textbook (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, §7.4), angles from
  // the horizontal, q2 relative to link 1, gravity along −z0:
  //   H11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2) + I1 + I2
  //   H12 = m2 (lc2² + l1 lc2 cos q2) + I2,   H22 = m2 lc2² + I2
  //   h1 = −m2 l1 lc2 sin q2 (2 q̇1 q̇2 + q̇2²),   h2 = m2 l1 lc2 sin q2 q̇1²
  //   g1 = (m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2),   g2 = m2 lc2 g cos(q1 + q2)
  const double L[2] = {0.7, 0.55}, lc[2] = {0.4, 0.3}, m[2] = {1.1, 0.6}, I[2] = {0.03, 0.01};
  RigidBodyModel rb(planar_chain(2, L, lc, m, I));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = test::random_vector(rng, 2, kPi), qd = test::random_vector(rng, 2, 3.0);
    const double c2 = std::cos(q(1)), s2 = std::sin(q(1));
    const double c1 = std::cos(q(0)), c12 = std::cos(q(0) + q(1));
    Eigen::Matrix2d H;
    H(0, 0) = m[0] * lc[0] * lc[0] +
              m[1] * (L[0] * L[0] + lc[1] * lc[1] + 2 * L[0] * lc[1] * c2) + I[0] + I[1];
    H(0, 1) = H(1, 0) = m[1] * (lc[1] * lc[1] + L[0] * lc[1] * c2) + I[1];
    H(1, 1) = m[1] * lc[1] * lc[1] + I[1];
    const double k = m[1] * L[0] * lc[1] * s2;
    const Eigen::Vector2d h(-k * (2 * qd(0) * qd(1) + qd(1) * qd(1)), k * qd(0) * qd(0));
    const Eigen::Vector2d g((m[0] * lc[0] + m[1] * L[0]) * kG * c1 + m[1] * lc[1] * kG * c12,
                            m[1] * lc[1] * kG * c12);
    EXPECT_LT((rb.mass_matrix(q) - H).cwiseAbs().maxCoeff(), kTol);
    EXPECT_LT((rb.bias(q, qd) - h).cwiseAbs().maxCoeff(), kTol);
    EXPECT_LT((rb.gravity(q) - g).cwiseAbs().maxCoeff(), kTol);
  }
}

// The single Furuta pendulum, thesis DH table (ch. 1.2), standard DH:
//   row 1 [a0, 0, −90°, θ1], row 2 fixed [d0, 0, −90°, −90°], row 3 [a1, 0, 0, θ2].
// Hand derivation: frame 1 has x1 = (c1, s1, 0), y1 = (0, 0, −1), z1 = (−s1, c1, 0), origin
// a0 x1. Row 2 gives x2 = −y1 = up, z2 = x1 (the pendulum axis is along the arm), y2 = −z1, and
// the pivot o2 = a0 x1 + d0 e_z. Row 3: x3 = cos θ2 x2 + sin θ2 y2, so θ2 = 0 is upright and
// the pendulum COM (l1 − a1, 0, 0) in frame 3 is at o2 + l1 x3:
//   p = (a0 c1 + l1 s2 s1, a0 s1 − l1 s2 c1, d0 + l1 c2)  →  U = m2 g (d0 + l1 cos θ2),
//   g1 = 0, g2 = −m2 g l1 sin θ2.
//   |ṗ|² = (a0² + l1² s2²) θ̇1² − 2 a0 l1 c2 θ̇1 θ̇2 + l1² θ̇2².
// ω_pend = θ̇1 e_z + θ̇2 z2, inertia diag(0, I2, I2) in frame 3 (none about the bar x3):
//   ω·Iω = I2 (|ω|² − (ω·x3)²) = I2 (s2² θ̇1² + θ̇2²);  the arm (COM on the motor axis, no
//   inertia about x1, I1 about y1 ∥ e_z) adds I1 θ̇1². Hence
//   H11 = I1 + m2 a0² + (I2 + m2 l1²) s2²,  H12 = −m2 a0 l1 c2,  H22 = I2 + m2 l1²,
// and from the Christoffel symbols (H11' = 2 (I2 + m2 l1²) s2 c2, H12' = m2 a0 l1 s2):
//   h1 = H11' θ̇1 θ̇2 + H12' θ̇2²,  h2 = −½ H11' θ̇1².
struct FurutaParams {
  double m1 = 0.5, m2 = 0.1, a0 = 0.3, d0 = 0.1, a1 = 0.6, l1 = 0.3, g = 9.81;
  double I1() const { return m1 * (2 * a0) * (2 * a0) / 12; }
  double I2() const { return m2 * a1 * a1 / 12; }
};

DhTable furuta_chain(const FurutaParams& p) {
  DhTable c;
  c.name = "furuta1";
  c.gravity = p.g;
  ChainRow arm = test::revolute_row(p.a0, 0, -kPi / 2);
  arm.actuated = true;
  arm.friction = 0.1;
  test::set_body(arm, p.m1, Vector3d(-p.a0, 0, 0), Vector3d(0, p.I1(), p.I1()).asDiagonal());
  ChainRow pend = test::revolute_row(p.a1, 0, 0);
  pend.friction = 1e-6;
  test::set_body(pend, p.m2, Vector3d(p.l1 - p.a1, 0, 0),
                 Vector3d(0, p.I2(), p.I2()).asDiagonal());
  c.rows = {arm, test::fixed_row(p.d0, 0, -kPi / 2, -kPi / 2), pend};
  return c;
}

TEST(RigidBodyClosedForm, FurutaSinglePendulum) {
  const FurutaParams p;
  RigidBodyModel rb(furuta_chain(p));
  ASSERT_EQ(rb.num_joints(), 2);
  ASSERT_EQ(rb.num_inputs(), 1);
  const double J2 = p.I2() + p.m2 * p.l1 * p.l1;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = test::random_vector(rng, 2, kPi), qd = test::random_vector(rng, 2, 4.0);
    const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
    Eigen::Matrix2d H;
    H << p.I1() + p.m2 * p.a0 * p.a0 + J2 * s2 * s2, -p.m2 * p.a0 * p.l1 * c2,
        -p.m2 * p.a0 * p.l1 * c2, J2;
    const double dH11 = 2 * J2 * s2 * c2, dH12 = p.m2 * p.a0 * p.l1 * s2;
    const Eigen::Vector2d h(dH11 * qd(0) * qd(1) + dH12 * qd(1) * qd(1),
                            -0.5 * dH11 * qd(0) * qd(0));
    const Eigen::Vector2d g(0.0, -p.m2 * p.g * p.l1 * s2);
    EXPECT_LT((rb.mass_matrix(q) - H).cwiseAbs().maxCoeff(), kTol);
    EXPECT_LT((rb.bias(q, qd) - h).cwiseAbs().maxCoeff(), kTol);
    EXPECT_LT((rb.gravity(q) - g).cwiseAbs().maxCoeff(), kTol);
    // U = m2 g (d0 + l1 cos θ2) (the arm's COM is at height 0).
    EXPECT_NEAR(rb.potential_energy(q), p.m2 * p.g * (p.d0 + p.l1 * c2), kTol);
    EXPECT_NEAR(rb.kinetic_energy(q, qd), 0.5 * qd.dot(H * qd), kTol);
    // Pendulum COM in world coordinates (row index 2 = the pendulum row).
    const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
    const ChainKinematics kin = rb.forward_kinematics(q);
    const Vector3d pc(p.a0 * c1 + p.l1 * s2 * s1, p.a0 * s1 - p.l1 * s2 * c1,
                      p.d0 + p.l1 * c2);
    EXPECT_LT((kin.coms.col(2) - pc).norm(), kTol);
    EXPECT_LT((kin.joint_axes.col(1) - Vector3d(c1, s1, 0)).norm(), kTol);  // z2 = x1
    EXPECT_LT((kin.joint_axes.col(0) - Vector3d::UnitZ()).norm(), kTol);
  }
  // Upright is an equilibrium, hanging down too, and horizontal gives the largest torque.
  EXPECT_NEAR(rb.gravity(VectorXd::Zero(2))(1), 0.0, kTol);
  EXPECT_NEAR(rb.gravity(Eigen::Vector2d(0, kPi))(1), 0.0, kTol);
  EXPECT_NEAR(rb.gravity(Eigen::Vector2d(0, kPi / 2))(1), -p.m2 * p.g * p.l1, kTol);
}

TEST(RigidBodyClosedForm, FurutaForwardDynamicsWithFrictionAndInput) {
  // H q̈ = B u − b∘q̇ − h − g with B = [1; 0], b = (0.1, 1e-6).
  const FurutaParams p;
  RigidBodyModel rb(furuta_chain(p));
  EXPECT_EQ(rb.input_matrix(), (Eigen::MatrixXd(2, 1) << 1, 0).finished());
  EXPECT_EQ(rb.friction(), Eigen::Vector2d(0.1, 1e-6));
  const Eigen::Vector2d q(0.4, 2.0), qd(-1.0, 0.5);
  const VectorXd u = VectorXd::Constant(1, 0.7);
  const VectorXd Q = Eigen::Vector2d(0.7 - 0.1 * qd(0), -1e-6 * qd(1));
  const VectorXd expected = rb.mass_matrix(q).ldlt().solve(Q - rb.bias(q, qd) - rb.gravity(q));
  EXPECT_LT((rb.forward_dynamics(q, qd, u) - expected).norm(), 1e-12);
  EXPECT_LT((rb.forward_dynamics_aba(q, qd, u) - expected).norm(), 1e-12);
}

TEST(RigidBodyClosedForm, FurutaCoulombFrictionAndOffsets) {
  // Q_k = (B u)_k − b_k q̇_k − f_k tanh(q̇_k / v_k) + τ0_k, the same in both forward dynamics.
  const FurutaParams p;
  DhTable chain = furuta_chain(p);
  chain.rows[0].coulomb = 0.2, chain.rows[0].smoothing = 0.05, chain.rows[0].offset = -0.03;
  chain.rows[2].coulomb = 0.01, chain.rows[2].offset = 0.002;  // default smoothing 0.01
  RigidBodyModel rb(chain);
  EXPECT_EQ(rb.coulomb(), Eigen::Vector2d(0.2, 0.01));
  EXPECT_EQ(rb.smoothing(), Eigen::Vector2d(0.05, 0.01));
  EXPECT_EQ(rb.offset(), Eigen::Vector2d(-0.03, 0.002));
  const Eigen::Vector2d q(0.4, 2.0), qd(-0.02, 0.004);
  const VectorXd u = VectorXd::Constant(1, 0.7);
  const VectorXd Q = Eigen::Vector2d(0.7 - 0.1 * qd(0) - 0.2 * std::tanh(qd(0) / 0.05) - 0.03,
                                     -1e-6 * qd(1) - 0.01 * std::tanh(qd(1) / 0.01) + 0.002);
  VectorXd Qrb(2);
  rb.generalized_forces(qd, u, Qrb);
  EXPECT_LT((Qrb - Q).cwiseAbs().maxCoeff(), 1e-15);
  const VectorXd expected = rb.mass_matrix(q).ldlt().solve(Q - rb.bias(q, qd) - rb.gravity(q));
  EXPECT_LT((rb.forward_dynamics(q, qd, u) - expected).norm(), 1e-12);
  EXPECT_LT((rb.forward_dynamics_aba(q, qd, u) - expected).norm(), 1e-12);
  // Coulomb friction needs a positive smoothing velocity.
  chain.rows[2].smoothing = -0.01;
  EXPECT_THROW(RigidBodyModel{chain}, std::invalid_argument);
}

TEST(RigidBodyClosedForm, ModifiedDhPlanarPendulum) {
  // Modified DH: the joint turns about z of its own frame. Row 1 fixed [α = 90°] (frame 1 =
  // Rx(90°), z1 = (0, −1, 0)); row 2 revolute [a = 0, α = 0, θ = q] turns about z1 itself;
  // the COM at (lc, 0, 0) in frame 2 is at lc (cos q, 0, sin q).
  DhTable c;
  c.modified_dh = true;
  c.gravity = kG;
  c.rows.push_back(test::fixed_row(0, 0, kPi / 2, 0));
  ChainRow r = test::revolute_row(0, 0, 0);
  const double m = 0.9, lc = 0.45, Izz = 0.015;
  test::set_body(r, m, Vector3d(lc, 0, 0), Vector3d(0.01, 0.01, Izz).asDiagonal());
  c.rows.push_back(r);
  RigidBodyModel rb(c);
  for (double q : {-1.0, 0.2, 2.5}) {
    const VectorXd qv = VectorXd::Constant(1, q);
    EXPECT_NEAR(rb.mass_matrix(qv)(0, 0), m * lc * lc + Izz, kTol);
    EXPECT_NEAR(rb.gravity(qv)(0), m * kG * lc * std::cos(q), kTol);
    const ChainKinematics kin = rb.forward_kinematics(qv);
    EXPECT_LT((kin.joint_axes.col(0) - Vector3d(0, -1, 0)).norm(), kTol);
  }
}

TEST(RigidBodyClosedForm, RejectsBadInput) {
  DhTable c = furuta_chain(FurutaParams());
  RigidBodyModel rb(c);
  EXPECT_THROW(rb.mass_matrix(VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(rb.forward_dynamics(VectorXd::Zero(2), VectorXd::Zero(2), VectorXd::Zero(2)),
               std::invalid_argument);
  c.rows[0].body.mass = -1;
  EXPECT_THROW(RigidBodyModel{c}, std::invalid_argument);
  c.rows[0].body.mass = 1;
  c.rows[0].a = std::nan("");
  EXPECT_THROW(RigidBodyModel{c}, std::invalid_argument);
}

}  // namespace
}  // namespace furuta
