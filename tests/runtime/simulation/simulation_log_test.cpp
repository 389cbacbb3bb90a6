// SimulationLog: CSV header and rows, NaN for a missing estimate, and the metrics on logs
// with known answers; @throws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "furuta/runtime/simulation/simulation_log.hpp"

namespace furuta {
namespace {

using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

SimulationLog make_log() {
  return SimulationLog({"theta1", "theta1_dot", "theta2", "theta2_dot"},
                       {"y_theta1", "y_theta2"}, 1);
}

LogRow row(double t, const VectorXd& x, const VectorXd& x_hat = VectorXd(), double u = 0.0) {
  LogRow r;
  r.t = t;
  r.x = x;
  r.x_hat = x_hat;
  r.y = (VectorXd(2) << x[0], x[2]).finished();
  r.u = VectorXd::Constant(1, u);
  r.u_applied = VectorXd::Constant(1, std::clamp(u, -5.0, 5.0));
  r.mode = 1;
  r.energy = 0.5;
  r.potential = 0.25;
  return r;
}

TEST(SimulationLog, CsvHasTheNamedColumnsAndOneLinePerRow) {
  SimulationLog log = make_log();
  log.append(row(0.0, VectorXd::Constant(4, 0.25), VectorXd::Constant(4, 0.125), 7.0));
  log.append(row(0.01, VectorXd::Constant(4, 0.5)));  // no estimate
  const std::string csv = log.csv();
  std::istringstream in(csv);
  std::string header, first, second, extra;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
            "t,theta1,theta1_dot,theta2,theta2_dot,theta1_hat,theta1_dot_hat,theta2_hat,"
            "theta2_dot_hat,y_theta1,y_theta2,u,u_applied,mode,energy,potential");
  EXPECT_EQ(first, "0,0.25,0.25,0.25,0.25,0.125,0.125,0.125,0.125,0.25,0.25,7,5,1,0.5,0.25");
  EXPECT_EQ(second, "0.01,0.5,0.5,0.5,0.5,nan,nan,nan,nan,0.5,0.5,0,0,1,0.5,0.25");

  const std::string path = std::string(FURUTA_BINARY_DIR) + "/simulation_log_test.csv";
  log.write_csv(path);
  std::ifstream f(path);
  std::stringstream content;
  content << f.rdbuf();
  EXPECT_EQ(content.str(), csv);
  std::remove(path.c_str());
  EXPECT_THROW(log.write_csv("/nonexistent-dir/x.csv"), std::runtime_error);
}

TEST(SimulationLog, SeveralInputsAreNumbered) {
  SimulationLog log({"a", "a_dot"}, {"y_a"}, 2);
  const std::vector<std::string> h = log.csv_header();
  EXPECT_EQ(h[6], "u0");
  EXPECT_EQ(h[7], "u1");
  EXPECT_EQ(h[8], "u0_applied");
  EXPECT_EQ(h[9], "u1_applied");
}

TEST(SettlingTime, IsTheFirstSampleAfterWhichTheStateStaysInTheBand) {
  // θ2 = 0.1 e^{−t}: inside |θ2| ≤ 0.002 from
  // t = ln 50 ≈ 3.912 s on, the first sample at or after that is 3.92 s.
  SimulationLog log = make_log();
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.01 * k;
    log.append(row(t, (VectorXd(4) << 0, 0, 0.1 * std::exp(-t), 0).finished()));
  }
  log.set_final(6.01, VectorXd::Zero(4));
  const VectorXd band = (VectorXd(4) << 1, 1, 0.002, 1).finished();
  EXPECT_NEAR(settling_time(log, VectorXd::Zero(4), band), 3.92, 1e-12);
  // Never in the band at the end: NaN.
  log.set_final(6.01, VectorXd::Constant(4, 1.0));
  EXPECT_TRUE(std::isnan(settling_time(log, VectorXd::Zero(4), band)));
  EXPECT_THROW(settling_time(log, VectorXd::Zero(3), band), std::invalid_argument);
}

TEST(Metrics, MaxInputRmsErrorAndFinalState) {
  SimulationLog log = make_log();
  // x̂ − x = (0.1, −0.2, 0.3, 0) on the first two rows, (0.3, 0, 0, 0) on the third.
  const VectorXd x = VectorXd::Zero(4);
  log.append(row(0.0, x, (VectorXd(4) << -0.1, 0.2, -0.3, 0).finished(), -9.0));
  log.append(row(0.1, x, (VectorXd(4) << -0.1, 0.2, -0.3, 0).finished(), 2.0));
  log.append(row(0.2, x, (VectorXd(4) << -0.3, 0, 0, 0).finished(), 1.0));
  log.append(row(0.3, x));  // no estimate: skipped
  EXPECT_DOUBLE_EQ(max_abs_input(log)[0], 9.0);
  EXPECT_DOUBLE_EQ(max_abs_input(log, true)[0], 5.0);
  const VectorXd rms = rms_estimation_error(log);
  EXPECT_NEAR(rms[0], std::sqrt((0.01 + 0.01 + 0.09) / 3), 1e-15);
  EXPECT_NEAR(rms[1], std::sqrt(0.08 / 3), 1e-15);
  EXPECT_NEAR(rms[2], std::sqrt(0.18 / 3), 1e-15);
  EXPECT_EQ(rms[3], 0.0);
  EXPECT_NEAR(rms_estimation_error(log, 0.15)[0], 0.3, 1e-15);
  EXPECT_TRUE(std::isnan(rms_estimation_error(log, 0.25)[0]));
  EXPECT_EQ(log.final_state(), x);  // the last row's, without set_final
}

TEST(StayedUp, WrapsAnglesAndChecksLimitAndFinalWindow) {
  SimulationLog log = make_log();
  for (int k = 0; k < 10; ++k)
    log.append(row(0.01 * k, (VectorXd(4) << 3.0, 0, 2 * kPi + 0.2 - 0.02 * k, 0).finished()));
  log.set_final(0.1, (VectorXd(4) << 3.0, 0, -2 * kPi + 0.01, 0).finished());
  EXPECT_TRUE(stayed_up(log));  // the arm's 3 rad does not matter
  UprightCriteria strict;
  strict.limit = 0.1;
  EXPECT_FALSE(stayed_up(log, strict));  // 0.2 rad at the start
  UprightCriteria tight_end;
  tight_end.final_window = 0.005;
  EXPECT_FALSE(stayed_up(log, tight_end));
  UprightCriteria arm;
  arm.joints = {0};
  EXPECT_FALSE(stayed_up(log, arm));
  arm.joints = {2};
  EXPECT_THROW(stayed_up(log, arm), std::invalid_argument);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5), -0.5, 1e-15);
}

TEST(SimulationLog, ThrowsForBadSizes) {
  EXPECT_THROW(SimulationLog({"a"}, {}, 1), std::invalid_argument);
  EXPECT_THROW(SimulationLog({}, {}, 1), std::invalid_argument);
  EXPECT_THROW(SimulationLog({"a", "a_dot"}, {}, 0), std::invalid_argument);
  SimulationLog log = make_log();
  LogRow r = row(0, VectorXd::Zero(4));
  r.x = VectorXd::Zero(3);
  EXPECT_THROW(log.append(r), std::invalid_argument);
  r = row(0, VectorXd::Zero(4));
  r.y = VectorXd::Zero(3);
  EXPECT_THROW(log.append(r), std::invalid_argument);
  r = row(0, VectorXd::Zero(4), VectorXd::Zero(2));
  EXPECT_THROW(log.append(r), std::invalid_argument);
  r = row(0, VectorXd::Zero(4));
  r.u_applied = VectorXd::Zero(2);
  EXPECT_THROW(log.append(r), std::invalid_argument);
  EXPECT_THROW(log.set_final(0, VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
