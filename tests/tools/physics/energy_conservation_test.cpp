// Energy conservation of each shipped model's generated dynamics under CVODE: with every
// friction coefficient zero and no torque, E = T + U is a constant of the motion. The model is
// integrated for 10 s (Adams–Moulton, rtol = atol = 1e-12, the analytic Jacobian of
// dynamics_jacobians for the Newton iteration) and E sampled every 0.01 s.
//
// Initial state: the first link horizontal (θ2 = π/2), further links bent by ±0.3 rad, the arm
// turning at 2 rad/s, the links at rest. The energy scale: U is zero at the base frame's
// height, so E(0) is an arbitrary datum plus the motion's energy; the initial state is chosen
// so that |E(0)| is of the order of the energy exchanged between T and U during the motion,
// S = max T − min T over the samples (printed: E(0) = 0.17, 0.50, 0.69 J and S = 0.29, 1.38,
// 1.95 J for the single, double, triple). The drift max_t |E(t) − E(0)| is bounded by 1e-8
// relative to both |E(0)| and S (measured ~1e-10).
//
// Negative control (how it fails): with the spec's friction on, the same run must lose energy
// monotonically (each sample ≤ the previous + 1e-10·|E(0)| of integration noise; the exact
// rate is −Σ b_k q̇_k² ≤ 0) and lose a substantial fraction of it, so the conservation bound
// fails by many orders of magnitude.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "furuta/runtime/numerics/integrator.hpp"
#include "physics_test_util.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::VectorXd;

template <class T>
class EnergyConservation : public ::testing::Test {};
TYPED_TEST_SUITE(EnergyConservation, ShippedModels, ModelNames);

template <class M>
typename M::Parameters frictionless() {
  typename M::Parameters p;
  p.b1 = p.b2 = 0;
  if constexpr (M::kNumJoints > 2) p.b3 = 0;
  if constexpr (M::kNumJoints > 3) p.b4 = 0;
  static_assert(M::kNumJoints <= 4, "set the friction of further joints to zero");
  return p;
}

struct Run {
  std::vector<double> E, T;
  long steps = 0;
};

// Integrates the model without torque from x0 for 10 s, sampling every 0.01 s.
template <class M>
Run simulate(const typename M::Parameters& p, const VectorXd& x0) {
  constexpr int nx = M::kNumStates, n = M::kNumJoints;
  const double u[M::kNumInputs] = {};
  CvodeIntegrator::Options opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-12;
  opt.method = CvodeMethod::Adams;
  CvodeIntegrator ode(
      nx, [&](double, const double* x, double* xd) { M::dynamics(x, u, p, xd); },
      [&](double, const double* x, double* J) {
        double xd[nx], A[nx * nx], B[nx * M::kNumInputs];
        M::dynamics_jacobians(x, u, p, xd, A, B);
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < nx; ++j) J[i + nx * j] = A[i * nx + j];  // row- to column-major
      },
      opt);
  ode.reset(0.0, x0.data());
  Run r;
  double x[nx];
  for (int k = 0; k <= 1000; ++k) {
    if (k > 0) ode.advance_to(0.01 * k, x);
    else std::copy(x0.data(), x0.data() + nx, x);
    double q[n], qd[n];
    for (int j = 0; j < n; ++j) q[j] = x[2 * j], qd[j] = x[2 * j + 1];
    r.E.push_back(M::total_energy(q, qd, p));
    r.T.push_back(M::kinetic_energy(q, qd, p));
  }
  r.steps = ode.stats().steps;
  return r;
}

template <class M>
VectorXd initial_state() {
  VectorXd x = VectorXd::Zero(M::kNumStates);
  x[1] = 2.0;        // arm speed, rad/s
  x[2] = kPi / 2;    // first link horizontal
  for (int k = 2; k < M::kNumJoints; ++k) x[2 * k] = (k % 2 ? -0.3 : 0.3);
  return x;
}

TYPED_TEST(EnergyConservation, FrictionlessUnforcedMotionConservesEnergy) {
  using M = typename TypeParam::Model;
  const Run r = simulate<M>(frictionless<M>(), initial_state<M>());
  const double E0 = r.E.front();
  double drift = 0;
  for (double e : r.E) drift = std::max(drift, std::abs(e - E0));
  const double S = *std::max_element(r.T.begin(), r.T.end()) - *std::min_element(r.T.begin(), r.T.end());
  std::printf("  %s: E(0) = %.4f J, exchanged S = %.4f J, drift %.2e J = %.1e |E(0)| = %.1e S"
              " (%ld steps)\n",
              TypeParam::kName, E0, S, drift, drift / std::abs(E0), drift / S, r.steps);
  ASSERT_GT(S, 0.1);                   // the motion is not trivial
  ASSERT_GT(std::abs(E0), 0.2 * S);    // and E(0) is not small against it
  EXPECT_LT(drift / std::abs(E0), 1e-8);
  EXPECT_LT(drift / S, 1e-8);
}

TYPED_TEST(EnergyConservation, WithFrictionEnergyDecreasesMonotonically) {
  using M = typename TypeParam::Model;
  const typename M::Parameters p;  // the spec's friction
  ASSERT_GT(p.b1, 0.0);
  const Run r = simulate<M>(p, initial_state<M>());
  const double E0 = r.E.front();
  double worst_rise = -1e300;
  for (std::size_t k = 1; k < r.E.size(); ++k) worst_rise = std::max(worst_rise, r.E[k] - r.E[k - 1]);
  const double lost = E0 - r.E.back();
  std::printf("  %s: E(0) = %.4f J, E(10 s) = %.4f J, largest rise between samples %.1e J\n",
              TypeParam::kName, E0, r.E.back(), worst_rise);
  EXPECT_LE(worst_rise, 1e-10 * std::abs(E0));
  // Friction takes more than 1% of the energy in 10 s: the conservation bound above (1e-8)
  // would fail by more than six orders of magnitude.
  EXPECT_GT(lost / std::abs(E0), 1e-2);
}

}  // namespace
}  // namespace furuta
