// The "nearly uncontrollable" verdict does not depend on units: the scaled PBH margin (the
// margin in the best diagonal scaling of states and inputs) is the same after any change of
// units x → D⁻¹x, u → S⁻¹u, while the plain margin σ_min([λI − A, B]) / ‖[A B]‖₂ is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "control_test_util.hpp"
#include "furuta/runtime/control/controllability.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The scaled margin of the mode of `modes` nearest to λ.
double scaled_margin_near(const std::vector<PbhMode>& modes, std::complex<double> lambda) {
  const PbhMode* best = &modes.front();
  for (const PbhMode& m : modes)
    if (std::abs(m.eigenvalue - lambda) < std::abs(best->eigenvalue - lambda)) best = &m;
  return best->scaled_margin;
}

double min_scaled(const std::vector<PbhMode>& modes) {
  double v = INFINITY;
  for (const PbhMode& m : modes) v = std::min(v, m.scaled_margin);
  return v;
}
double min_plain(const std::vector<PbhMode>& modes) {
  double v = INFINITY;
  for (const PbhMode& m : modes) v = std::min(v, m.margin);
  return v;
}

// (A, B) in other units: states scaled by D, inputs by S, log10 of each uniform in [−3, 3].
void rescale(std::mt19937& rng, const MatrixXd& A, const MatrixXd& B, MatrixXd& As, MatrixXd& Bs) {
  std::uniform_real_distribution<double> e(-3.0, 3.0);
  VectorXd d(A.rows()), s(B.cols());
  for (Eigen::Index i = 0; i < d.size(); ++i) d(i) = std::pow(10.0, e(rng));
  for (Eigen::Index i = 0; i < s.size(); ++i) s(i) = std::pow(10.0, e(rng));
  As = d.cwiseInverse().asDiagonal() * A * d.asDiagonal();
  Bs = d.cwiseInverse().asDiagonal() * B * s.asDiagonal();
}

template <class M>
void expect_invariant(const char* name, double expected_verdict_margin_bound, bool nearly) {
  GeneratedModel<M> model;
  const test::SampledModel lin = test::linearize_and_sample(model, "upright", 0.01);
  const std::vector<PbhMode> base = pbh_controllability_in_best_units(lin.d.Phi, lin.d.Gamma);
  const double base_min = min_scaled(base);
  EXPECT_EQ(base_min < kNearlyUncontrollableMargin, nearly) << name << ": " << base_min;
  if (nearly) EXPECT_LT(base_min, expected_verdict_margin_bound) << name;
  else EXPECT_GT(base_min, expected_verdict_margin_bound) << name;
  for (const PbhMode& m : base) EXPECT_GE(m.scaled_margin, m.margin * (1 - 1e-12));

  std::mt19937 rng(7);
  double plain_lo = INFINITY, plain_hi = 0;
  for (int trial = 0; trial < 8; ++trial) {
    MatrixXd A, B;
    rescale(rng, lin.d.Phi, lin.d.Gamma, A, B);
    const std::vector<PbhMode> modes = pbh_controllability_in_best_units(A, B);
    ASSERT_EQ(modes.size(), base.size());
    for (const PbhMode& m : base)
      EXPECT_NEAR(scaled_margin_near(modes, m.eigenvalue), m.scaled_margin, 0.02 * m.scaled_margin)
          << name << " trial " << trial << " mode " << m.eigenvalue;
    EXPECT_EQ(min_scaled(modes) < kNearlyUncontrollableMargin, nearly) << name << " trial " << trial;
    plain_lo = std::min(plain_lo, min_plain(modes));
    plain_hi = std::max(plain_hi, min_plain(modes));
  }
  // The plain margin moves by orders of magnitude with the units: the reason for the scaled one.
  EXPECT_GT(plain_hi / plain_lo, 10.0) << name;
}

TEST(PbhUnits, ThesisSingleIsNotNearlyUncontrollableInAnyUnits) {
  expect_invariant<furuta_single::Model>("furuta_single", 5e-3, false);
}

TEST(PbhUnits, ThesisDoubleKeepsItsWarningInAnyUnits) {
  // The unstable mode z ≈ 1.021 with b2 = b3 = 0.1 N·m·s/rad (thesis ch. 2).
  expect_invariant<furuta_double::Model>("furuta_double", 3e-3, true);
}

TEST(PbhUnits, ExactlyUncontrollableModeStaysUncontrollableWhateverTheScaling) {
  // A = diag(2, 3), B = [1; 0]: λ = 3 cannot be reached; no scaling makes it reachable.
  MatrixXd A(2, 2), B(2, 1);
  A << 2, 0, 0, 3;
  B << 1, 0;
  for (const PbhMode& m : pbh_controllability_in_best_units(A, B)) {
    if (std::abs(m.eigenvalue - 3.0) < 1e-12) {
      EXPECT_FALSE(m.full_rank);
      EXPECT_LT(m.scaled_margin, 1e-12);
    } else {
      EXPECT_GT(m.scaled_margin, 0.1);
    }
  }
}

TEST(PbhUnits, ScaledMarginOfABadlyScaledButWellControlledPairIsLarge) {
  // ẋ1 = x2 in rad from a rate in mrad/ms … : A = [1 1e-6; 0 1], B = [0; 1e6] is the pair
  // [1 1; 0 1], [0; 1] in other units; the plain margin is ~1e-12, the scaled one is that of
  // the well-scaled pair.
  MatrixXd A(2, 2), B(2, 1), A0(2, 2), B0(2, 1);
  A << 1, 1e-6, 0, 1;
  B << 0, 1e6;
  A0 << 1, 1, 0, 1;
  B0 << 0, 1;
  const std::vector<PbhMode> bad = pbh_controllability_in_best_units(A, B), good = pbh_controllability(A0, B0);
  EXPECT_LT(min_plain(bad), 1e-5);
  EXPECT_NEAR(min_scaled(bad), min_scaled(good), 0.02 * min_scaled(good));
  EXPECT_GT(min_scaled(bad), kNearlyUncontrollableMargin);
}

}  // namespace
}  // namespace furuta
