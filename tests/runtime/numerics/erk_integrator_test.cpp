// ErkIntegrator (ARKODE explicit Runge–Kutta) against problems with exact solutions.
#include "furuta/runtime/numerics/erk_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace furuta {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ErkIntegrator, OscillatorOverTenPeriodsWithRestartsEverySample) {
  // x'' = −ω² x, x(0) = 1, x'(0) = 0: x = cos ωt. Restarted every 10 ms, as the plant does.
  const double w = 2 * kPi;
  ErkIntegrator erk(2, [&](double, const double* x, double* xd) {
    xd[0] = x[1];
    xd[1] = -w * w * x[0];
  });
  double x[2] = {1, 0};
  double worst = 0;
  for (int k = 1; k <= 1000; ++k) {
    erk.reset(0.01 * (k - 1), x);
    erk.advance_to(0.01 * k, x);
    worst = std::max(worst, std::fabs(x[0] - std::cos(w * 0.01 * k)));
  }
  EXPECT_DOUBLE_EQ(erk.time(), 10.0);
  EXPECT_LT(worst, 1e-6);  // rtol 1e-8 per sample, 1000 samples
  const ErkStats s = erk.stats();
  EXPECT_GE(s.steps, 1000);  // at least one step per sample
  EXPECT_LT(s.steps, 5000);  // the step size carried over: few steps per sample
  EXPECT_GE(s.rhs_evals, 6 * s.steps);  // six stages per step
}

TEST(ErkIntegrator, PiecewiseConstantForcingIsExact) {
  // x' = u(t), u held per sample: x is the sum of u T.
  double u = 0;
  ErkIntegrator erk(1, [&](double, const double*, double* xd) { xd[0] = u; });
  double x = 0, expected = 0;
  for (int k = 0; k < 50; ++k) {
    u = std::sin(0.7 * k);
    erk.reset(0.02 * k, &x);
    erk.advance_to(0.02 * (k + 1), &x);
    expected += u * 0.02;
  }
  EXPECT_NEAR(x, expected, 1e-12);
}

TEST(ErkIntegrator, ErrorsThrow) {
  EXPECT_THROW(ErkIntegrator(0, [](double, const double*, double*) {}), std::invalid_argument);
  EXPECT_THROW(ErkIntegrator(1, ErkIntegrator::Rhs{}), std::invalid_argument);
  EXPECT_THROW(ErkIntegrator(1, [](double, const double*, double*) {}, ErkOptions{0, 1e-10, 10}),
               std::invalid_argument);
  // An exception from the right-hand side comes out of advance_to.
  ErkIntegrator bad(1, [](double, const double*, double*) { throw std::domain_error("bad rhs"); });
  double x = 1;
  bad.reset(0, &x);
  EXPECT_THROW(bad.advance_to(1, &x), std::domain_error);
  // A derivative that is never finite ends in a runtime_error naming ARKODE's failure.
  ErkIntegrator nan(1, [](double, const double*, double* xd) { xd[0] = NAN; });
  nan.reset(0, &x);
  EXPECT_THROW(nan.advance_to(1, &x), std::runtime_error);
}

}  // namespace
}  // namespace furuta
