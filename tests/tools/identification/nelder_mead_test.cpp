// The Nelder–Mead minimiser on functions with known minima: a convex quadratic, Rosenbrock's
// valley (minimum at (1, 1)), a refused region (+inf), the budget, determinism, bad input.
#include "furuta/tools/identification/nelder_mead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace furuta {
namespace {

TEST(NelderMead, Quadratic) {
  // f = Σ i (x_i − i)², minimum 0 at x = (1, 2, 3).
  int calls = 0;
  auto f = [&](const Eigen::VectorXd& x) {
    ++calls;
    double s = 0;
    for (int i = 0; i < 3; ++i) s += (i + 1) * std::pow(x[i] - (i + 1), 2);
    return s;
  };
  NelderMeadOptions o;
  o.max_evaluations = 2000;
  o.f_tolerance = o.x_tolerance = 1e-10;
  const NelderMeadResult r = nelder_mead(f, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Constant(3, 0.5), o);
  EXPECT_NEAR(r.x[0], 1, 1e-4);
  EXPECT_NEAR(r.x[1], 2, 1e-4);
  EXPECT_NEAR(r.x[2], 3, 1e-4);
  EXPECT_LT(r.f, 1e-8);
  EXPECT_DOUBLE_EQ(r.f0, 1 * 1 + 2 * 4 + 3 * 9);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_LE(r.evaluations, 2000);
}

TEST(NelderMead, Rosenbrock) {
  auto f = [](const Eigen::VectorXd& x) { return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2); };
  NelderMeadOptions o;
  o.max_evaluations = 3000;
  o.f_tolerance = o.x_tolerance = 1e-12;
  Eigen::VectorXd x0(2);
  x0 << -1.2, 1.0;
  const NelderMeadResult r = nelder_mead(f, x0, Eigen::VectorXd::Constant(2, 0.1), o);
  EXPECT_NEAR(r.x[0], 1, 1e-4);
  EXPECT_NEAR(r.x[1], 1, 1e-4);
  EXPECT_DOUBLE_EQ(r.f0, 24.2);  // 100 (1 − 1.44)² + 2.2²
}

TEST(NelderMead, RefusedRegionAndBudget) {
  // Minimum of (x − 2)² on x ≤ 1.5 (+inf beyond, NaN far beyond): the best is at the edge.
  auto f = [](const Eigen::VectorXd& x) {
    if (x[0] > 3) return std::numeric_limits<double>::quiet_NaN();
    if (x[0] > 1.5) return std::numeric_limits<double>::infinity();
    return std::pow(x[0] - 2, 2);
  };
  NelderMeadOptions o;
  o.max_evaluations = 200;
  const NelderMeadResult r = nelder_mead(f, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0), o);
  EXPECT_LE(r.x[0], 1.5);
  EXPECT_NEAR(r.x[0], 1.5, 1e-3);
  EXPECT_LE(r.evaluations, 200);
  o.max_evaluations = 7;
  const NelderMeadResult few = nelder_mead(f, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0), o);
  EXPECT_EQ(few.evaluations, 7);
  EXPECT_LT(few.f, 4.0);  // better than x0's value
}

TEST(NelderMead, Deterministic) {
  auto f = [](const Eigen::VectorXd& x) { return std::sin(3 * x[0]) + std::cos(2 * x[1]) + 0.1 * x.squaredNorm(); };
  NelderMeadOptions o;
  o.max_evaluations = 300;
  o.seed = 7;
  const NelderMeadResult a = nelder_mead(f, Eigen::VectorXd::Ones(2), Eigen::VectorXd::Constant(2, 0.3), o);
  const NelderMeadResult b = nelder_mead(f, Eigen::VectorXd::Ones(2), Eigen::VectorXd::Constant(2, 0.3), o);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_GE(a.runs, 2);  // the restarts ran
}

TEST(NelderMead, BadInput) {
  auto f = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  EXPECT_THROW(nelder_mead(f, Eigen::VectorXd(), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(nelder_mead(f, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(3)), std::invalid_argument);
  EXPECT_THROW(nelder_mead(f, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)), std::invalid_argument);
  NelderMeadOptions o;
  o.max_evaluations = 0;
  EXPECT_THROW(nelder_mead(f, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2), o), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
