// furuta simulate: the JSON summary, CSV log and plot files, seeded reproducibility, and
// bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace furuta::test {
namespace {

TEST(Simulate, ListsTheScenarios) {
  const CliRun r = furuta("simulate --list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"free", "lqr-tracking", "sensor-noise", "quantization", "double-lqr-ekf"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Simulate, WritesSummaryCsvAndPlot) {
  const auto dir = fresh_dir("simulate");
  const std::string csv = (dir / "lqr.csv").string(), svg = (dir / "lqr.svg").string();
  const CliRun r = furuta("simulate '" + example("furuta_single") + "' --scenario lqr --duration 3 --json --csv '" +
                          csv + "' --plot '" + svg + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"scenario", "settling_time", "max_abs_u", "rms_estimation_error", "stayed_up", "runs"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["stayed_up"].get<bool>());
  EXPECT_LE(j["runs"][0]["max_abs_u_applied"][0].get<double>(), 5.0);
  EXPECT_TRUE(j["rms_estimation_error"].contains("theta2_dot"));
  const std::string log = slurp(csv);
  EXPECT_EQ(log.rfind("t,theta1,theta1_dot,theta2,theta2_dot,theta1_hat", 0), 0u) << log.substr(0, 120);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 300);  // header + 3 s / 0.01 s
  const std::string plot = slurp(svg);
  EXPECT_NE(plot.find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Simulate, SwingUpSummaryGivesCatchTimeSwingsTorqueAndOutcome) {
  const CliRun r = furuta("simulate '" + example("furuta_single") + "' --scenario swingup --json --integrator erk");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["integrator"], "erk");
  for (const char* key : {"catch_time", "swings", "max_abs_u", "stayed_up"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_LT(j["catch_time"].get<double>(), 10.0);
  EXPECT_GE(j["swings"].get<double>(), 1.0);
  EXPECT_TRUE(j["stayed_up"].get<bool>());
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_TRUE(j["runs"][2]["catch_time"].is_null());  // the thesis's law on the correct model
  EXPECT_FALSE(j["notes"].empty());
  // A plant integrator that does not exist is a usage error.
  EXPECT_EQ(furuta("simulate '" + example("furuta_single") + "' --scenario swingup --integrator rk4").exit_code, 2);
}

// A sensor option applies to every run of the swing-up (ideal and noisy Åström–Furuta, the
// thesis's law), never to one of them; runs it makes identical are one.
TEST(Simulate, SwingUpSensorOptionsApplyToEveryRun) {
  const std::string single = "'" + example("furuta_single") + "' --scenario swingup --json --integrator erk --duration 4";
  const auto counts = nlohmann::json::parse(furuta("simulate " + single + " --counts-per-rev 1024").out);
  ASSERT_EQ(counts["runs"].size(), 3u);
  for (const auto& run : counts["runs"]) EXPECT_EQ(run["counts_per_rev"], 1024) << run["label"];
  EXPECT_EQ(counts["runs"][1]["sensor_noise"], 0.001);  // the noisy run keeps its own noise
  EXPECT_EQ(counts["runs"][0]["sensor_noise"], 0.0);
  const auto all = nlohmann::json::parse(
      furuta("simulate " + single + " --counts-per-rev 512 --sensor-noise 0.002 --actuator-noise 0.01").out);
  ASSERT_EQ(all["runs"].size(), 2u);  // the ideal and the noisy Åström–Furuta run are the same run
  for (const auto& run : all["runs"]) {
    EXPECT_EQ(run["counts_per_rev"], 512) << run["label"];
    EXPECT_EQ(run["sensor_noise"], 0.002) << run["label"];
    EXPECT_EQ(run["actuator_noise"], 0.01) << run["label"];
    EXPECT_NE(run["label"].get<std::string>().find("512 counts"), std::string::npos) << run["label"];
  }
}

TEST(Simulate, SeededRunsAreReproducible) {
  const auto dir = fresh_dir("simulate_seed");
  auto run = [&](const std::string& name, int seed) {
    const std::string csv = (dir / name).string();
    const CliRun r = furuta("simulate '" + example("furuta_single") +
                            "' --scenario velocity-estimate --duration 2 --seed " + std::to_string(seed) +
                            " --csv '" + csv + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return slurp(csv);
  };
  const std::string a = run("a.csv", 7), b = run("b.csv", 7), c = run("c.csv", 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::filesystem::remove_all(dir);
}

TEST(Simulate, SweepsWriteOneCsvPerRun) {
  const auto dir = fresh_dir("simulate_sweep");
  const CliRun r = furuta("simulate '" + example("furuta_single") + "' --scenario quantization --duration 1 --json --csv '" +
                          (dir / "q.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 3u);
  for (const auto& run : j["runs"]) EXPECT_TRUE(std::filesystem::exists(run["csv"].get<std::string>()));
  EXPECT_EQ(j["runs"][0]["counts_per_rev"], 256);
  std::filesystem::remove_all(dir);
}

TEST(Simulate, BadInputExitsWithTwo) {
  const std::string spec = example("furuta_single");
  EXPECT_EQ(furuta("simulate '" + spec + "' --scenario nope").exit_code, 2);
  EXPECT_EQ(furuta("simulate '" + spec + "'").exit_code, 2);  // no scenario
  EXPECT_EQ(furuta("simulate --scenario lqr").exit_code, 2);  // no spec
  const CliRun x0 = furuta("simulate '" + spec + "' --scenario lqr --x0 0,0,0.1");
  EXPECT_EQ(x0.exit_code, 2);
  EXPECT_NE(x0.err.find("expected 4"), std::string::npos) << x0.err;
  EXPECT_EQ(furuta("simulate '" + spec + "' --scenario lqr --dt -1").exit_code, 2);
}

}  // namespace
}  // namespace furuta::test
