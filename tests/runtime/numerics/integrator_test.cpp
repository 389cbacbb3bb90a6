// CvodeIntegrator against problems with exact solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include "furuta/runtime/numerics/integrator.hpp"

namespace furuta {
namespace {

using Method = CvodeIntegrator::Method;
constexpr double kPi = 3.14159265358979323846;

// (method, analytic Jacobian?)
class Oscillator : public ::testing::TestWithParam<std::tuple<Method, bool>> {};

TEST_P(Oscillator, TenPeriodsMatchTheExactSolution) {
  // ẍ = −ω² x, x(0) = 1, ẋ(0) = 0  →  x = cos ωt, ẋ = −ω sin ωt.
  const auto [method, with_jac] = GetParam();
  const double w = 2.0;
  int jac_calls = 0;
  CvodeIntegrator::Jacobian jac;
  if (with_jac)
    jac = [&](double, const double*, double* J) {
      J[0] = 0;       // ∂f0/∂x0
      J[1] = -w * w;  // ∂f1/∂x0
      J[2] = 1;       // ∂f0/∂x1
      J[3] = 0;       // ∂f1/∂x1
      ++jac_calls;
    };
  // Adams meets 1e-8 over ten periods at rtol 1e-10 (measured ~5e-9). BDF (numerically
  // dissipative on an undamped oscillation) accumulates ~3e-8 at rtol 1e-10 and ~2e-8 at
  // 1e-11, so it is held to the same bound at rtol 1e-12 (measured ~3e-9).
  CvodeIntegrator::Options opt;
  opt.rtol = method == Method::Adams ? 1e-10 : 1e-12;
  opt.atol = 1e-12;
  opt.method = method;
  CvodeIntegrator ode(
      2, [&](double, const double* x, double* xd) { xd[0] = x[1], xd[1] = -w * w * x[0]; },
      jac, opt);
  const double x0[2] = {1.0, 0.0};
  ode.reset(0.0, x0);
  double x[2];
  const double period = 2 * kPi / w;
  double err = 0;
  for (int k = 1; k <= 100; ++k) {
    const double t = 10 * period * k / 100;
    ode.advance_to(t, x);
    err = std::max({err, std::abs(x[0] - std::cos(w * t)), std::abs(x[1] / w + std::sin(w * t))});
  }
  EXPECT_LT(err, 1e-8);
  EXPECT_DOUBLE_EQ(ode.time(), 10 * period);
  const CvodeIntegrator::Stats s = ode.stats();
  EXPECT_GT(s.steps, 100);
  EXPECT_GT(s.rhs_evals, s.steps);
  EXPECT_GT(s.jac_evals, 0);
  if (with_jac) {
    EXPECT_EQ(jac_calls, s.jac_evals);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Methods, Oscillator,
    ::testing::Combine(::testing::Values(Method::BDF, Method::Adams), ::testing::Bool()),
    [](const ::testing::TestParamInfo<Oscillator::ParamType>& info) {
      return std::string(std::get<0>(info.param) == Method::BDF ? "BDF" : "Adams") +
             (std::get<1>(info.param) ? "_jacobian" : "_difference_quotients");
    });

TEST(Integrator, ExponentialDecay) {
  // ẋ_i = −λ_i x_i, a mildly stiff set of rates; relative error at each output.
  const double lambda[3] = {0.5, 20.0, 500.0};
  for (Method method : {Method::BDF, Method::Adams}) {
    CvodeIntegrator::Options opt;
    opt.rtol = 1e-9;
    opt.atol = 1e-14;
    opt.method = method;
    CvodeIntegrator ode(
        3, [&](double, const double* x, double* xd) {
          for (int i = 0; i < 3; ++i) xd[i] = -lambda[i] * x[i];
        },
        opt);
    const double x0[3] = {1.0, 2.0, 3.0};
    ode.reset(0.0, x0);
    double x[3];
    for (double t : {0.01, 0.1, 0.5, 1.0, 2.0}) {
      ode.advance_to(t, x);
      for (int i = 0; i < 3; ++i) {
        const double exact = x0[i] * std::exp(-lambda[i] * t);
        EXPECT_NEAR(x[i], exact, 1e-7 * exact + 1e-12) << "t " << t << " component " << i;
      }
    }
  }
}

TEST(Integrator, ResetWithPiecewiseConstantForcing) {
  // ẋ = −a x + u_k on [kT, (k+1)T): exactly x_{k+1} = e^{−aT} x_k + (1 − e^{−aT}) u_k / a.
  const double a = 3.0, T = 0.1;
  double u = 0.0;
  CvodeIntegrator::Options opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-13;
  CvodeIntegrator ode(
      1, [&](double, const double* x, double* xd) { xd[0] = -a * x[0] + u; },
      [&](double, const double*, double* J) { J[0] = -a; }, opt);
  double x = 0.5, exact = 0.5;
  long steps_before = 0;
  for (int k = 0; k < 40; ++k) {
    u = std::sin(0.7 * k) * 2 + (k % 3 == 0 ? 1.0 : -0.5);  // a new held input
    ode.reset(k * T, &x);
    EXPECT_DOUBLE_EQ(ode.time(), k * T);
    ode.advance_to((k + 1) * T, &x);
    exact = std::exp(-a * T) * exact + (1 - std::exp(-a * T)) * u / a;
    ASSERT_NEAR(x, exact, 1e-9) << "sample " << k;
    // Counters accumulate over resets.
    EXPECT_GT(ode.stats().steps, steps_before);
    steps_before = ode.stats().steps;
  }
  // advance_to the current time returns the current state without stepping.
  double y = 0;
  ode.advance_to(40 * T, &y);
  EXPECT_EQ(y, x);
  EXPECT_EQ(ode.stats().steps, steps_before);
}

TEST(Integrator, MaxStepIsHonoured) {
  CvodeIntegrator::Options opt;
  opt.max_step = 0.01;
  CvodeIntegrator ode(1, [](double, const double*, double* xd) { xd[0] = 1.0; }, opt);
  const double x0 = 0;
  ode.reset(0, &x0);
  double x;
  ode.advance_to(1.0, &x);
  EXPECT_NEAR(x, 1.0, 1e-10);
  EXPECT_GE(ode.stats().steps, 100);
}

TEST(Integrator, ErrorsThrow) {
  EXPECT_THROW(CvodeIntegrator(0, [](double, const double*, double*) {}), std::invalid_argument);
  EXPECT_THROW(CvodeIntegrator(1, CvodeIntegrator::Rhs{}), std::invalid_argument);
  CvodeIntegrator::Options bad;
  bad.rtol = -1;
  EXPECT_THROW(CvodeIntegrator(1, [](double, const double*, double*) {}, bad),
               std::invalid_argument);

  // Too much work: CV_TOO_MUCH_WORK from CVode, reported by name.
  CvodeIntegrator::Options few;
  few.max_num_steps = 5;
  CvodeIntegrator ode(
      2, [](double, const double* x, double* xd) { xd[0] = x[1], xd[1] = -100 * x[0]; }, few);
  const double x0[2] = {1, 0};
  ode.reset(0, x0);
  double x[2];
  try {
    ode.advance_to(100.0, x);
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CVode"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_TOO_MUCH_WORK"), std::string::npos) << what;
  }

  // A bad output time (far behind the current time) is reported, too.
  CvodeIntegrator back(1, [](double, const double* x, double* xd) { xd[0] = -x[0]; });
  back.reset(10.0, x0);
  back.advance_to(10.1, x);
  try {
    back.advance_to(-50.0, x);
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("CV_ILL_INPUT"), std::string::npos) << e.what();
  }

  // An exception thrown by the right-hand side is propagated unchanged.
  struct Boom : std::exception {};
  int calls = 0;
  CvodeIntegrator boom(1, [&](double, const double*, double* xd) {
    if (++calls > 3) throw Boom();
    xd[0] = 1;
  });
  const double z = 0;
  boom.reset(0, &z);
  double y;
  EXPECT_THROW(boom.advance_to(1.0, &y), Boom);
  // and from the Jacobian
  CvodeIntegrator badjac(
      1, [](double, const double* x, double* xd) { xd[0] = -x[0]; },
      [](double, const double*, double*) { throw std::domain_error("jac"); });
  badjac.reset(0, &z);
  EXPECT_THROW(badjac.advance_to(1.0, &y), std::domain_error);
}

TEST(Integrator, MoveOnly) {
  static_assert(!std::is_copy_constructible_v<CvodeIntegrator>);
  static_assert(std::is_nothrow_move_constructible_v<CvodeIntegrator>);
  double k = -1.0;
  CvodeIntegrator a(1, [&](double, const double* x, double* xd) { xd[0] = k * x[0]; });
  const double x0 = 1.0;
  a.reset(0, &x0);
  double x;
  a.advance_to(0.5, &x);
  CvodeIntegrator b(std::move(a));
  b.advance_to(1.0, &x);
  EXPECT_NEAR(x, std::exp(-1.0), 1e-6);
  EXPECT_EQ(b.size(), 1);
  EXPECT_THROW(a.advance_to(2.0, &x), std::logic_error);  // NOLINT(bugprone-use-after-move)
  CvodeIntegrator c(1, [](double, const double*, double* xd) { xd[0] = 0; });
  c = std::move(b);
  c.advance_to(2.0, &x);
  EXPECT_NEAR(x, std::exp(-2.0), 1e-6);
}

}  // namespace
}  // namespace furuta
