// furuta plan: the thesis double from hanging to upright (JSON summary, trajectory files read
// back), an infeasible request (exit 1, the active bound named, nothing written), bad options
// (exit 2).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>
#include <vector>

#include "cli_test_util.hpp"

namespace furuta::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Plan, SwingsTheThesisDoubleUpAndWritesTheTrajectory) {
  const auto dir = fresh_dir("plan");
  const std::string out = (dir / "traj.json").string();
  const CliRun r = furuta("plan '" + example("furuta_double") + "' --from hanging --to upright --json -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out.substr(0, 2000);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["status"], "Solve_Succeeded");
  EXPECT_EQ(j["knots"], 101);
  EXPECT_DOUBLE_EQ(j["duration"].get<double>(), 2.0);  // 1 s + 0.5 s per link
  EXPECT_DOUBLE_EQ(j["torque_limit"].get<double>(), 5.0);  // the spec's tau_max
  EXPECT_LE(j["max_defect_relative"].get<double>(), 1e-8);
  EXPECT_LE(j["max_abs_u"].get<double>(), 5.0 * (1 + 1e-12));
  EXPECT_GT(j["iterations"].get<int>(), 0);
  EXPECT_LT(j["replay_error"].get<double>(), 0.05);
  for (const char* key : {"solve_seconds", "objective", "replay_open_loop_error", "replay_open_loop_horizon", "trajectory"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The file: 101 knots from hanging (θ2 = π) to upright, 100 midpoint inputs.
  const auto f = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(f["format"], "furuta-trajectory");
  ASSERT_EQ(f["x"].size(), 101u);
  EXPECT_EQ(f["u_mid"].size(), 100u);
  EXPECT_EQ(f["state_names"][2], "theta2");
  EXPECT_NEAR(f["x"][0][2].get<double>(), kPi, 1e-15);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(f["x"][100][i].get<double>(), 0.0, 1e-12) << i;
  for (const auto& u : f["u"]) EXPECT_LE(std::abs(u[0].get<double>()), 5.0 * (1 + 1e-12));
  std::filesystem::remove_all(dir);
}

TEST(Plan, TextOutputAndCsvForTheSingle) {
  const auto dir = fresh_dir("plan_csv");
  const std::string out = (dir / "traj.csv").string();
  const CliRun r = furuta("plan '" + example("furuta_single") + "' --duration 1.5 --knots 61 -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  for (const char* text : {"status Solve_Succeeded", "max collocation defect", "replay error", "wrote "})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  const std::string csv = slurp(out);
  EXPECT_EQ(csv.rfind("t,theta1,theta1_dot,theta2,theta2_dot,u0,u0_mid,d_theta1", 0), 0u) << csv.substr(0, 100);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 61);
  std::filesystem::remove_all(dir);
}

TEST(Plan, InfeasibleTorqueLimitFailsNamingTheBound) {
  const auto dir = fresh_dir("plan_infeasible");
  const std::string out = (dir / "traj.json").string();
  const CliRun r = furuta("plan '" + example("furuta_double") +
                          "' --torque-limit 0.2 --duration 1 --knots 41 -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("no trajectory from hanging to upright within |u| <= 0.2 N·m in T = 1 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at the torque limit"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST(Plan, BadOptionsExitWithCode2) {
  const std::string spec = "'" + example("furuta_double") + "'";
  // Each bad input with what its message must name.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {spec + " --knots 2", "--knots"},
      {spec + " --duration nan", "--duration"},
      {spec + " --duration 0", "--duration"},
      {spec + " --torque-limit -1", "--torque-limit"},
      {spec + " --arm-limit 0", "--arm-limit"},
      {spec + " --from sideways", "--from"},
      {spec + " --to up-up-up", "--to"},
      {spec + " --from 1,2,3", "--from"},
      {spec + " -o traj.txt", "-o"},
      {spec + " --set nosuch=1", "nosuch"},
      {"/nonexistent.yaml", "nonexistent"},
  };
  for (const auto& [args, names] : cases) {
    const CliRun r = furuta("plan " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << args << "\n" << r.err;
  }
  const CliRun r = furuta("plan " + spec + " --from sideways");
  EXPECT_NE(r.err.find("down-up"), std::string::npos) << r.err;  // names the accepted forms
}

}  // namespace
}  // namespace furuta::test
