// Physics invariants of each shipped generated model at 1,000 seeded random states (angles in
// [−π, π], velocities in [−5, 5] rad/s, torque in [−5, 5] N·m, the spec's friction):
//  - H symmetric positive definite (Cholesky succeeds, smallest eigenvalue > 0);
//  - Ḣ − 2C skew-symmetric, C from the generated coriolis_matrix, Ḣ both from
//    SymbolicEvaluator::mass_matrix_rate (exact: Σ ∂H/∂q_k q̇_k from the symbolic ∂H/∂q) and
//    from central differences of the generated mass_matrix along q̇;
//  - h = C q̇ (generated bias_forces and coriolis_matrix);
//  - g = ∂U/∂q (central differences of the generated potential_energy);
//  - dE/dt = q̇ᵀQ, E = total_energy, dE/dt as the central difference of E along the flow
//    f(x, u) of the generated dynamics, and from SymbolicEvaluator::energy_rate.
//
// Tolerances. Matrices Ḣ, C are measured relative to their natural size ‖H‖∞ ‖q̇‖∞ (∂H/∂q is
// of the order of H per radian), h − C q̇ relative to ‖H‖∞ ‖q̇‖∞². Exact quantities (symbolic
// Ḣ, h vs C q̇) are held to 1e-12: rounding is ~1e-15 there. Central differences with step δ
// (in the argument's units) have truncation error ~δ²/6 · (third derivative) and rounding
// error ~1e-16 · |value| / δ; for functions of angles with derivatives of order one, δ = 1e-5
// balances them at ~1e-11 relative; the bound 1e-7 leaves margin for the larger derivatives
// at 5 rad/s and for cancellation in the triple (measured worst cases are printed: ≤ 4e-9).
// For dE/dt the reference q̇ᵀQ can vanish (torque cancelling friction) while the terms of
// dE/dt = q̇ᵀ(H q̈ + ½ Ḣ q̇ + g) do not, so errors there are measured relative to the power
// scale P = Σ_i |q̇_i| (|(H q̈)_i| + |h_i| + |g_i| + |Q_i|) of those cancelling terms.
//
// How these fail: each test ends with a negative control that breaks the invariant on
// purpose and asserts the same measure is far above its bound — the "h-form" matrix
// C'_ij = Σ_k (∂H_ij/∂q_k − ½ ∂H_jk/∂q_i) q̇_k satisfies h = C' q̇ but not the skew identity;
// a 1% change of m2 in the dynamics but not in the energy breaks dE/dt = q̇ᵀQ.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cstdio>

#include "physics_test_util.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kStates = 1000;

template <class T>
class Invariants : public ::testing::Test {};
TYPED_TEST_SUITE(Invariants, ShippedModels, ModelNames);

double inf(const MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TYPED_TEST(Invariants, MassMatrixIsSymmetricPositiveDefinite) {
  using G = Gen<typename TypeParam::Model>;
  StateSampler s(101u + G::n);
  double asym = 0, min_ratio = 1e300;
  for (int trial = 0; trial < kStates; ++trial) {
    const MatrixXd H = G::H(s.angles(G::n));
    asym = std::max(asym, inf(H - H.transpose()) / inf(H));
    Eigen::LLT<MatrixXd> llt(H);
    ASSERT_EQ(llt.info(), Eigen::Success) << TypeParam::kName << " trial " << trial;
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(H, Eigen::EigenvaluesOnly);
    ASSERT_GT(es.eigenvalues().minCoeff(), 0.0);
    min_ratio = std::min(min_ratio, es.eigenvalues().minCoeff() / es.eigenvalues().maxCoeff());
  }
  std::printf("  %s: |H - H'|/|H| %.1e, min eigenvalue ratio %.2e\n", TypeParam::kName, asym,
              min_ratio);
  EXPECT_LE(asym, 1e-15);
  // A bound away from zero: conditioning is physical (lightest link vs whole chain), not a
  // rounding accident. Negative control: −H (or H with a zeroed row) fails the Cholesky above.
  EXPECT_GT(min_ratio, 1e-4);
  EXPECT_NE(Eigen::LLT<MatrixXd>(-G::H(VectorXd::Zero(G::n))).info(), Eigen::Success);
}

TYPED_TEST(Invariants, CoriolisMatrixIsSkewAndGivesBiasForces) {
  using G = Gen<typename TypeParam::Model>;
  constexpr int n = G::n;
  const SymbolicEvaluator& sym = *derived<TypeParam>().eval;
  StateSampler s(202u + n);
  double e_skew = 0, e_skew_fd = 0, e_hdot = 0, e_h = 0, e_bad = 0, nontrivial = 0;
  for (int trial = 0; trial < kStates; ++trial) {
    const VectorXd q = s.angles(n), qd = s.velocities(n);
    const MatrixXd C = G::C(q, qd);
    const MatrixXd Hd = sym.mass_matrix_rate(q, qd);
    // Central difference along q̇: Ḣ ≈ (H(q + ε q̇) − H(q − ε q̇)) / 2ε, step δ = ε‖q̇‖∞ = 1e-5.
    const double eps = 1e-5 / qd.cwiseAbs().maxCoeff();
    const MatrixXd Hd_fd = (G::H(q + eps * qd) - G::H(q - eps * qd)) / (2 * eps);
    // The natural size of Ḣ and C is ‖H‖∞ ‖q̇‖∞ (∂H/∂q is of the order of H per radian); it
    // is also what the rounding error of the central difference scales with (1e-16 ‖H‖ / ε).
    const double scale = inf(G::H(q)) * inf(qd);
    const MatrixXd S = Hd - 2 * C, S_fd = Hd_fd - 2 * C;
    e_skew = std::max(e_skew, inf(S + S.transpose()) / scale);
    e_skew_fd = std::max(e_skew_fd, inf(S_fd + S_fd.transpose()) / scale);
    e_hdot = std::max(e_hdot, inf(Hd_fd - Hd) / scale);
    nontrivial = std::max(nontrivial, inf(S) / scale);  // S itself is not zero
    // h = C q̇; h vanishes only with q̇, so its size is measured against C's terms.
    e_h = std::max(e_h, inf(G::h(q, qd) - C * qd) / (scale * inf(qd)));
    // Negative control: C' from ∂H/∂q_i by central differences (step 1e-5 rad).
    if (trial < 50) {
      MatrixXd Cp = Hd;  // Σ_k ∂H_ij/∂q_k q̇_k
      for (int i = 0; i < n; ++i) {
        const VectorXd e = VectorXd::Unit(n, i) * 1e-5;
        const VectorXd dHi_qd = (G::H(q + e) - G::H(q - e)) * qd / 2e-5;  // (∂H/∂q_i q̇)_j
        Cp.row(i) -= 0.5 * dHi_qd.transpose();
      }
      ASSERT_LE(inf(Cp * qd - G::h(q, qd)) / (scale * inf(qd)), 1e-7);  // also gives h …
      const MatrixXd Sp = Hd - 2 * Cp;                                    // … but is not skew
      e_bad = std::max(e_bad, inf(Sp + Sp.transpose()) / scale);
    }
  }
  std::printf("  %s: skew(Hdot_sym - 2C) %.1e, skew(Hdot_fd - 2C) %.1e, |Hdot_fd - Hdot_sym| %.1e,"
              " |h - C qd| %.1e; h-form C': %.1e\n",
              TypeParam::kName, e_skew, e_skew_fd, e_hdot, e_h, e_bad);
  EXPECT_LE(e_skew, 1e-12);
  EXPECT_LE(e_skew_fd, 1e-7);
  EXPECT_LE(e_hdot, 1e-7);
  EXPECT_LE(e_h, 1e-12);
  EXPECT_GT(nontrivial, 0.1);
  EXPECT_GT(e_bad, 1e-2);
}

TYPED_TEST(Invariants, GravityIsGradientOfPotentialEnergy) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  constexpr int n = G::n;
  const typename M::Parameters p{};
  StateSampler s(303u + n);
  double err = 0;
  for (int trial = 0; trial < kStates; ++trial) {
    const VectorXd q = s.angles(n);
    VectorXd grad(n);
    for (int i = 0; i < n; ++i) {
      const VectorXd e = VectorXd::Unit(n, i) * 1e-5;
      grad[i] = (M::potential_energy((q + e).eval().data(), p) -
                 M::potential_energy((q - e).eval().data(), p)) / 2e-5;
    }
    // g ~ Σ m g l ≈ 1 N·m for all links; the floor 0.01 N·m only matters near upright/hanging.
    err = std::max(err, rel_err(grad, G::g(q), 1e-2));
  }
  std::printf("  %s: |dU/dq (FD) - g| %.1e\n", TypeParam::kName, err);
  EXPECT_LE(err, 1e-7);
}

TYPED_TEST(Invariants, EnergyRateEqualsPowerOfGeneralisedForces) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  constexpr int n = G::n;
  const typename M::Parameters p{};
  typename M::Parameters off = p;
  off.m2 *= 1.01;  // negative control: dynamics of a different pendulum
  const SymbolicEvaluator& sym = *derived<TypeParam>().eval;
  StateSampler s(404u + n);
  auto energy = [&](const VectorXd& x) {
    VectorXd q(n), qd(n);
    for (int k = 0; k < n; ++k) q[k] = x[2 * k], qd[k] = x[2 * k + 1];
    return M::total_energy(q.data(), qd.data(), p);
  };
  double e_fd = 0, e_sym = 0, e_bad = 0;
  for (int trial = 0; trial < kStates; ++trial) {
    const VectorXd q = s.angles(n), qd = s.velocities(n), u = s.torques(G::nu);
    const VectorXd x = interleave(q, qd);
    const VectorXd Q = G::Q(qd, u);
    const double power = qd.dot(Q);
    const VectorXd qdd = G::qdd(q, qd, u);
    const double P = qd.cwiseAbs().dot((G::H(q) * qdd).cwiseAbs() + G::h(q, qd).cwiseAbs() +
                                       G::g(q).cwiseAbs() + Q.cwiseAbs());
    // d/dε E(x + ε f) at 0 = ∇E · f = dE/dt; step δ = ε‖f‖∞ = 1e-5 in the state's units.
    auto rate = [&](const typename M::Parameters& pf) {
      const VectorXd f = G::f(x, u, pf);
      const double eps = 1e-5 / f.cwiseAbs().maxCoeff();
      return (energy(x + eps * f) - energy(x - eps * f)) / (2 * eps);
    };
    e_fd = std::max(e_fd, std::abs(rate(p) - power) / P);
    e_sym = std::max(e_sym, std::abs(sym.energy_rate(q, qd, u) - power) / P);
    if (trial < 50) e_bad = std::max(e_bad, std::abs(rate(off) - power) / P);
  }
  std::printf("  %s: |dE/dt (FD along f) - qd'Q|/P %.1e, symbolic %.1e; m2 off by 1%%: %.1e\n",
              TypeParam::kName, e_fd, e_sym, e_bad);
  EXPECT_LE(e_fd, 1e-7);
  EXPECT_LE(e_sym, 1e-12);
  EXPECT_GT(e_bad, 1e-4);
}

}  // namespace
}  // namespace furuta
