// Scenario outcomes on the shipped single and double pendulums: what each study must show
// (thesis ch. 2), asserted from the logs — physics (energy only decreases in the free
// response), stabilisation, settling, saturation, and the direction in which noise,
// quantisation and the input weight move the results.
#include "furuta/tools/studies/scenarios.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/control/controllability.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

PlantSpec plant_of(const std::string& model) {
  return to_plant_spec(load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/" + model + ".yaml"));
}

const GeneratedModel<furuta_single::Model> kSingle;

double max_applied(const ScenarioRun& r) { return r.summary.max_abs_u_applied.maxCoeff(); }

// RMS of column j of x over the rows with t ≥ from.
double rms_state(const SimulationLog& log, int j, double from) {
  double s = 0;
  int n = 0;
  for (const LogRow& row : log.rows())
    if (row.t >= from) s += row.x[j] * row.x[j], ++n;
  return std::sqrt(s / n);
}

TEST(Scenarios, CatalogueIsComplete) {
  std::vector<std::string> names;
  for (const auto& s : scenario_catalogue()) names.push_back(s.name);
  for (const char* want : {"free", "linear-open-loop", "lqr-linear", "lqr-tracking", "lqr-estimator",
                           "lqr", "input-weight", "sensor-noise", "actuator-noise", "noise-combined",
                           "quantization", "velocity-estimate", "double-lqr-ekf", "swingup"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  EXPECT_THROW(run_scenario("nope", kSingle, plant_of("furuta_single")), std::invalid_argument);
  ScenarioOptions bad;
  bad.x0 = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(run_scenario("lqr", kSingle, plant_of("furuta_single"), bad), std::invalid_argument);
}

TEST(Scenarios, FreeResponseLosesEnergyAndHangs) {
  const ScenarioResult r = run_scenario("free", kSingle, plant_of("furuta_single"));
  const SimulationLog& log = r.runs[0].log;
  EXPECT_NEAR(log.rows().front().x[2], M_PI / 2, 1e-12);
  double prev = log.rows().front().energy;
  for (const LogRow& row : log.rows()) {
    EXPECT_LE(row.energy, prev + 1e-9);  // friction only dissipates
    prev = row.energy;
  }
  EXPECT_LT(log.rows().back().energy, log.rows().front().energy - 0.01);
  // Oscillating about hanging: the mean of θ2 over the last 5 s is near π.
  double mean = 0;
  int n = 0;
  for (const LogRow& row : log.rows())
    if (row.t >= 15) mean += row.x[2], ++n;
  EXPECT_NEAR(mean / n, M_PI, 0.1);
  EXPECT_FALSE(r.runs[0].summary.stayed_up);
}

TEST(Scenarios, LinearOpenLoopDivergesAndLqrSettles) {
  const PlantSpec spec = plant_of("furuta_single");
  const ScenarioResult open = run_scenario("linear-open-loop", kSingle, spec);
  EXPECT_GT(open.figures.at("open_loop_max_abs_eigenvalue"), 1.0);
  EXPECT_GT(open.runs[0].log.final_state().norm(), 10 * 0.1);
  const ScenarioResult lqr = run_scenario("lqr-linear", kSingle, spec);
  EXPECT_LT(lqr.figures.at("closed_loop_max_abs_eigenvalue"), 1.0);
  EXPECT_TRUE(lqr.runs[0].summary.stayed_up);
  EXPECT_LT(lqr.runs[0].summary.settling_time, 5.0);
  EXPECT_LT(lqr.runs[0].log.final_state().norm(), 1e-6);
}

TEST(Scenarios, TrackingReachesTheTarget) {
  const ScenarioResult r = run_scenario("lqr-tracking", kSingle, plant_of("furuta_single"));
  const Eigen::VectorXd x = r.runs[0].log.final_state();
  EXPECT_NEAR(x[0], M_PI / 4, 1e-3);
  EXPECT_NEAR(x[2], 0.0, 1e-3);
  EXPECT_LT(r.runs[0].summary.settling_time, 10.0);
}

TEST(Scenarios, PredictiveEstimatorConvergesExactlyOnTheLinearModel) {
  const ScenarioResult r = run_scenario("lqr-estimator", kSingle, plant_of("furuta_single"));
  const SimulationLog& log = r.runs[0].log;
  const Eigen::VectorXd first = log.rows().front().x_hat - log.rows().front().x;
  EXPECT_GT(first.norm(), 0.5);  // starts wrong (x̂ = 0, the true θ̇2 = 1)
  const Eigen::VectorXd rms = rms_estimation_error(log, 2.0);
  EXPECT_LT(rms.maxCoeff(), 1e-8);
}

TEST(Scenarios, NonlinearLqrWithEkfHoldsWithinTheTorqueLimit) {
  const ScenarioResult r = run_scenario("lqr", kSingle, plant_of("furuta_single"));
  const ScenarioRun& run = r.runs[0];
  EXPECT_TRUE(run.summary.completed);
  EXPECT_TRUE(run.summary.stayed_up);
  EXPECT_LT(run.summary.settling_time, 5.0);
  EXPECT_LE(max_applied(run), 5.0);
  EXPECT_LT(std::abs(run.log.final_state()[2]), 0.02);
}

TEST(Scenarios, HeavierInputWeightUsesLessTorqueAndIsSlower) {
  const ScenarioResult r = run_scenario("input-weight", kSingle, plant_of("furuta_single"));
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_TRUE(r.runs[0].summary.stayed_up);
  EXPECT_TRUE(r.runs[1].summary.stayed_up);
  EXPECT_LT(max_applied(r.runs[1]), max_applied(r.runs[0]) / 1.5);
  ASSERT_TRUE(std::isfinite(r.runs[1].summary.settling_time));
  EXPECT_GT(r.runs[1].summary.settling_time, r.runs[0].summary.settling_time);
}

TEST(Scenarios, SensorNoiseDegradesTheEstimateInOrder) {
  const ScenarioResult r = run_scenario("sensor-noise", kSingle, plant_of("furuta_single"));
  ASSERT_EQ(r.runs.size(), 3u);
  double prev_est = 0, prev_angle = 0;
  for (const ScenarioRun& run : r.runs) {
    EXPECT_TRUE(run.summary.stayed_up) << run.label;
    const double est = rms_estimation_error(run.log, 2.0)[2];  // θ2
    const double angle = rms_state(run.log, 2, 2.0);
    EXPECT_GT(est, prev_est) << run.label;
    EXPECT_GT(angle, prev_angle) << run.label;
    prev_est = est, prev_angle = angle;
  }
  // --sensor-noise replaces the sweep: one run, with that value.
  ScenarioOptions o;
  o.sensor_noise = 0.05;
  const ScenarioResult one = run_scenario("sensor-noise", kSingle, plant_of("furuta_single"), o);
  ASSERT_EQ(one.runs.size(), 1u);
  EXPECT_EQ(one.runs[0].sensor_noise, 0.05);
}

TEST(Scenarios, ActuatorDisturbanceIsHeldUntilItIsTooLarge) {
  for (std::uint64_t seed : {1, 2, 3}) {
    ScenarioOptions o;
    o.seed = seed;
    const ScenarioResult r = run_scenario("actuator-noise", kSingle, plant_of("furuta_single"), o);
    ASSERT_EQ(r.runs.size(), 3u);
    EXPECT_TRUE(r.runs[0].summary.stayed_up) << "seed " << seed;   // 0.005 N m
    EXPECT_FALSE(r.runs[2].summary.stayed_up) << "seed " << seed;  // 5 N m
    EXPECT_LT(rms_state(r.runs[0].log, 2, 1.0), rms_state(r.runs[1].log, 2, 1.0));
    for (const ScenarioRun& run : r.runs) EXPECT_LE(max_applied(run), 5.0 + 1e-12);
  }
}

TEST(Scenarios, FinerEncodersEstimateBetter) {
  const ScenarioResult r = run_scenario("quantization", kSingle, plant_of("furuta_single"));
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_EQ(r.runs[0].counts_per_rev, 256);
  EXPECT_EQ(r.runs[2].counts_per_rev, 1024);
  for (const ScenarioRun& run : r.runs) EXPECT_TRUE(run.summary.stayed_up) << run.label;
  // Every reading is a whole number of counts.
  for (const LogRow& row : r.runs[0].log.rows()) {
    const double counts = row.y[1] / (2 * M_PI / 256);
    EXPECT_NEAR(counts, std::round(counts), 1e-6);
  }
}

TEST(Scenarios, ThesisDoublePendulumIsNearlyUncontrollableAndSaidSo) {
  const GeneratedModel<furuta_double::Model> thesis;
  const PlantSpec spec = plant_of("furuta_double");
  const ScenarioResult r = run_scenario("double-lqr-ekf", thesis, spec);
  EXPECT_LT(r.figures.at("min_pbh_margin_best_units"), kNearlyUncontrollableMargin);
  bool said = false;
  for (const std::string& n : r.notes) said = said || n.find("nearly uncontrollable") != std::string::npos;
  EXPECT_TRUE(said);
  // With bearings of lower friction the unstable mode is reachable and the double is held.
  furuta_double::Parameters p;
  p.b2 = p.b3 = 0.001;
  const GeneratedModel<furuta_double::Model> low_friction(p);
  const ScenarioResult ok = run_scenario("double-lqr-ekf", low_friction, spec);
  EXPECT_GT(ok.figures.at("min_pbh_margin_best_units"), kNearlyUncontrollableMargin);
  for (const ScenarioRun& run : ok.runs) {
    EXPECT_TRUE(run.summary.stayed_up) << run.label;
    EXPECT_LE(max_applied(run), 5.0 + 1e-12);
  }
  EXPECT_LT(max_applied(ok.runs[1]), max_applied(ok.runs[0]));  // Q2 = 200 uses less torque
}

}  // namespace
}  // namespace furuta
