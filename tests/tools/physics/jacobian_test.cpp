// The analytic Jacobians of the generated code, A = ∂f/∂x and B = ∂f/∂u from
// dynamics_jacobians, against central finite differences of the generated dynamics(), for
// each shipped model at 300 seeded random states (angles in [−π, π], velocities in [−5, 5]
// rad/s, torque in [−5, 5] N·m, the spec's friction); and the ẋ that dynamics_jacobians
// returns is bit-for-bit the one dynamics() returns.
//
// Tolerance. Column j of A is (f(x + δ e_j) − f(x − δ e_j)) / 2δ, with δ = 1e-6 · max(1, |x_j|)
// (x is in rad and rad/s of order 1–5). The truncation error is δ²/6 · ∂³f/∂x_j³; f is a
// rational function of sin/cos of the angles and quadratic in the velocities, its third
// derivatives are of the size of f's entries (≤ ~1e3 for the triple), so truncation is
// ~1e-12 · 1e3 ≈ 1e-9; rounding is ~1e-16 · |f| / δ ≈ 1e-10 · |f| ≈ 1e-7 for |f| ~ 1e3. Errors
// are measured as ‖A_fd − A‖∞ / max(‖A‖∞, 1) (entries ~1–1e3 per unit of x) and bounded by
// 1e-6, ten times the FD error estimate; the measured worst cases (printed) are lower.
//
// How these fail: any error in a derivative term beyond ~1e-6 relative; e.g. dropping the
// −∂H/∂q_k q̈ term of ∂q̈/∂q_k, or a 1% change of one parameter in the analytic side only
// (negative control below: errors ~1e-3).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "physics_test_util.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kStates = 300;
constexpr double kTol = 1e-6;

template <class T>
class Jacobians : public ::testing::Test {};
TYPED_TEST_SUITE(Jacobians, ShippedModels, ModelNames);

template <class M>
struct Jac {
  VectorXd xdot;
  MatrixXd A, B;
};
template <class M>
Jac<M> analytic(const VectorXd& x, const VectorXd& u, const typename M::Parameters& p) {
  constexpr int nx = M::kNumStates, nu = M::kNumInputs;
  double xd[nx], a[nx * nx], b[nx * nu];
  M::dynamics_jacobians(x.data(), u.data(), p, xd, a, b);
  return {Eigen::Map<VectorXd>(xd, nx), from_row_major(a, nx, nx), from_row_major(b, nx, nu)};
}

// Central differences of f in every coordinate of x and u.
template <class M>
void finite_differences(const VectorXd& x, const VectorXd& u, const typename M::Parameters& p,
                        MatrixXd& A, MatrixXd& B) {
  using G = Gen<M>;
  A.resize(G::nx, G::nx);
  B.resize(G::nx, G::nu);
  for (int j = 0; j < G::nx; ++j) {
    const double d = 1e-6 * std::max(1.0, std::abs(x[j]));
    const VectorXd e = VectorXd::Unit(G::nx, j) * d;
    A.col(j) = (G::f(x + e, u, p) - G::f(x - e, u, p)) / (2 * d);
  }
  for (int j = 0; j < G::nu; ++j) {
    const double d = 1e-6 * std::max(1.0, std::abs(u[j]));
    const VectorXd e = VectorXd::Unit(G::nu, j) * d;
    B.col(j) = (G::f(x, u + e, p) - G::f(x, u - e, p)) / (2 * d);
  }
}

double err(const MatrixXd& fd, const MatrixXd& an) {
  return (fd - an).cwiseAbs().maxCoeff() / std::max(an.cwiseAbs().maxCoeff(), 1.0);
}

TYPED_TEST(Jacobians, AnalyticMatchesCentralDifferences) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  const typename M::Parameters p{};
  StateSampler s(505u + G::n);
  double eA = 0, eB = 0, worst_A = 0;
  for (int trial = 0; trial < kStates; ++trial) {
    const VectorXd x = interleave(s.angles(G::n), s.velocities(G::n)), u = s.torques(G::nu);
    const Jac<M> an = analytic<M>(x, u, p);
    // ẋ identical to dynamics(), bit for bit (same kernel, no rounding difference allowed).
    const VectorXd f = G::f(x, u, p);
    ASSERT_EQ(std::memcmp(f.data(), an.xdot.data(), sizeof(double) * G::nx), 0)
        << TypeParam::kName << " trial " << trial << ": " << (f - an.xdot).transpose();
    // The kinematic rows are exact: ∂q̇_k/∂x = e_{2k+1}, ∂q̇_k/∂u = 0.
    for (int k = 0; k < G::n; ++k) {
      ASSERT_EQ(an.A.row(2 * k), VectorXd::Unit(G::nx, 2 * k + 1).transpose());
      ASSERT_EQ(an.B.row(2 * k), MatrixXd::Zero(1, G::nu));
    }
    MatrixXd A, B;
    finite_differences<M>(x, u, p, A, B);
    eA = std::max(eA, err(A, an.A));
    eB = std::max(eB, err(B, an.B));
    worst_A = std::max(worst_A, an.A.cwiseAbs().maxCoeff());
  }
  std::printf("  %s: A %.1e, B %.1e (largest |A_ij| %.0f)\n", TypeParam::kName, eA, eB, worst_A);
  EXPECT_LE(eA, kTol);
  EXPECT_LE(eB, kTol);
}

TYPED_TEST(Jacobians, MismatchIsCaught) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  const typename M::Parameters p{};
  typename M::Parameters off = p;
  off.l1 *= 1.01;
  StateSampler s(606u + G::n);
  double eA = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd x = interleave(s.angles(G::n), s.velocities(G::n)), u = s.torques(G::nu);
    MatrixXd A, B;
    finite_differences<M>(x, u, p, A, B);
    eA = std::max(eA, err(A, analytic<M>(x, u, off).A));
  }
  EXPECT_GT(eA, 100 * kTol);
}

}  // namespace
}  // namespace furuta
