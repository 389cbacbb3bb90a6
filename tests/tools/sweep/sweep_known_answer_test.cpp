// A known answer: success must fall from every run to none across the torque limit.
//
// The single pendulum (thesis parameters) balanced from θ2 = 0.1 rad. Holding the pendulum
// there needs the arm to accelerate under it: about the pendulum's pivot, gravity's torque
// m2 g l1 sin θ2 must be matched by the arm's reaction, which takes an arm torque of the order
// of (J_arm / (m2 l1 a0)) · m2 g l1 sin θ2 ≈ 0.1 N·m and more (the arm's inertia, see below):
// with 0.003 N·m no controller can stop the fall, with the motor's 5 N·m the LQR holds it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "furuta/tools/sweep/sweep_files.hpp"

namespace furuta::sweep {
namespace {
namespace fs = std::filesystem;

TEST(SweepKnownAnswer, SuccessFallsFromAllToNoneAcrossTheTorqueLimit) {
  const std::string file = std::string(FURUTA_SWEEP_TEST_DIR) + "/torque_limit_study.yaml";
  const Study s = load_study(file);
  // The lower bound argued above, from the spec: J_arm about the motor axis (arm of length
  // 2 a0 and mass m1, balanced, plus the pendulum's mass at a0) over the coupling m2 l1 a0,
  // times the gravity torque at 0.1 rad.
  const GiNaC::exmap v = s.spec.parameter_values();
  auto p = [&](const char* n) { return evaluate_with(s.spec.find_parameter(n)->value, v); };
  const double m1 = p("m1"), m2 = p("m2"), a0 = p("a0"), l1 = p("l1"), g = 9.81;
  const double j_arm = m1 * (2 * a0) * (2 * a0) / 12 + m2 * a0 * a0;
  const double needed = j_arm / (m2 * l1 * a0) * m2 * g * l1 * std::sin(0.1);
  ASSERT_GT(needed, 0.003);
  ASSERT_LT(needed, 5.0);

  SweepOptions o;
  o.dir = (fs::temp_directory_path() / ("furuta_sweep_torque_" + std::to_string(::getpid()))).string();
  fs::remove_all(o.dir);
  o.threads = 2;
  o.plots = false;
  const SweepReport r = run_sweep(s, o);
  ASSERT_TRUE(r.complete);
  std::map<double, std::pair<int, int>> by_limit;  // limit → (successes, runs)
  for (const RunRow& row : r.rows) {
    by_limit[row.values[0]].first += row.success;
    by_limit[row.values[0]].second += 1;
  }
  ASSERT_EQ(by_limit.size(), 6u);
  EXPECT_EQ(by_limit.begin()->second.first, 0) << "limit " << by_limit.begin()->first;
  EXPECT_EQ(by_limit.rbegin()->second.first, by_limit.rbegin()->second.second) << "limit " << by_limit.rbegin()->first;
  // Every limit below the bound fails every run; the rate never falls as the limit grows by
  // more than the seeds' noise (one run of the eight).
  double last = 0;
  for (const auto& [limit, c] : by_limit) {
    const double rate = double(c.first) / c.second;
    if (limit < needed) {
      EXPECT_EQ(c.first, 0) << "limit " << limit << " below " << needed;
    }
    EXPECT_GE(rate, last - 1.0 / 8 - 1e-12) << "limit " << limit;
    last = rate;
  }
}

}  // namespace
}  // namespace furuta::sweep
