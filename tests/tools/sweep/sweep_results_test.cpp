// The results' rows, the Wilson interval against published values, and the summary.
#include <gtest/gtest.h>

#include <cmath>

#include "furuta/tools/sweep/results.hpp"

namespace furuta::sweep {
namespace {

TEST(Wilson, MatchesPublishedIntervals) {
  // Newcombe (1998), Statistics in Medicine 17:857, table I, method 3 (Wilson score, no
  // continuity correction): 81/263 → 0.2553–0.3662; 15/148 → 0.0624–0.1605; 0/20 → 0–0.1611;
  // 1/29 → 0.0061–0.1718.
  const struct { long k, n; double lo, hi; } cases[] = {
      {81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 20, 0.0, 0.1611}, {1, 29, 0.0061, 0.1718}};
  for (const auto& c : cases) {
    const auto [lo, hi] = wilson_interval(c.k, c.n);
    EXPECT_NEAR(lo, c.lo, 6e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(hi, c.hi, 6e-5) << c.k << "/" << c.n;
  }
  const auto [lo, hi] = wilson_interval(0, 0);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 1);
}

TEST(Rows, ReadBackExactly) {
  RunOutcome o;
  o.run.index = 17;
  o.run.point = 8;
  o.run.replicate = 1;
  o.run.seed = 18446744073709551557ULL;
  o.run.values = {0.1, 1.0 / 3.0};
  o.success = true;
  o.caught = true;
  o.catch_time = 2.0 / 3.0;
  o.settling_time = NAN;
  o.max_abs_u = 4.999999999999999;
  o.rms_est_angles = 1e-300;
  o.final_state = Eigen::Vector4d(M_PI, -0.0, 1e-17, 3);
  const std::string line = csv_row(o);
  const RunRow r = parse_row(line, 2);
  EXPECT_EQ(r.index, 17);
  EXPECT_EQ(r.point, 8);
  EXPECT_EQ(r.values[1], 1.0 / 3.0);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.catch_time, 2.0 / 3.0);
  EXPECT_TRUE(std::isnan(r.settling_time));
  EXPECT_EQ(r.max_abs_u, 4.999999999999999);
  EXPECT_EQ(r.rms_est_angles, 1e-300);
  EXPECT_NE(line.find(",18446744073709551557,"), std::string::npos);
  EXPECT_THROW(parse_row("1,2,3", 2), std::invalid_argument);
  EXPECT_THROW(parse_row("x" + line, 2), std::invalid_argument);
}

}  // namespace
}  // namespace furuta::sweep
