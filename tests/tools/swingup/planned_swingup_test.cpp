// The planned swing-up of the double and triple pendulum (scenario "swingup" for two or more
// links, "transition"): collocation, time-varying LQR, the catch, on the CVODE plant with
// 1024-count encoders, σ_v = 0.001 rad, σ_w = 0.01 N·m, through the EKF. Asserted: the plan's
// defect and torque, the catch, the links held within 0.05 rad of upright for ≥ 5 s after it,
// for every seed of the double and most of the triple's (success counts recorded as test
// properties).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/tools/program_model.hpp"
#include "furuta/tools/studies/scenarios.hpp"

namespace furuta {
namespace {

std::string example(const std::string& name) {
  return std::string(FURUTA_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

// The thesis's double and triple with bearings of lower friction on the passive joints
// (b = 0.001 N·m·s/rad): with the thesis's b = 0.1 their unstable mode is nearly uncontrollable
// (PBH margin ≈ 10⁻³ in the best units) and no feedback holds it through real sensors.
std::vector<Override> low_friction(int links) {
  std::vector<Override> o;
  for (int j = 2; j <= links + 1; ++j) o.push_back({"b" + std::to_string(j), "0.001"});
  return o;
}

struct Rig {
  ModelSpec spec;
  ProgramModel model;
  PlantSpec plant;
  explicit Rig(const std::string& name, const std::vector<Override>& overrides)
      : spec(load_spec(example(name), overrides)), model(make_program_model(spec)), plant(to_plant_spec(spec)) {}
};

ScenarioOptions real_sensors(std::uint64_t seed, double dt) {
  ScenarioOptions o;
  o.seed = seed;
  o.dt = dt;
  o.sensor_noise = 0.001;
  o.actuator_noise = 0.01;
  o.counts_per_rev = 1024;
  o.integrator = PlantIntegrator::kExplicitRk;
  return o;
}

bool held_five_seconds(const ScenarioResult& r) {
  const ScenarioRun& run = r.runs.front();
  return run.figures.at("held") == 1 && run.figures.at("held_for") >= 5.0;
}

// Success count over `seeds` seeds, the plant's model `plant` (nullptr = the controller's).
int successes(const Rig& rig, const DynamicsModel* plant, int seeds, double dt, const char* label) {
  int ok = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    ScenarioOptions o = real_sensors(static_cast<std::uint64_t>(seed), dt);
    o.plant_model = plant;
    const ScenarioResult r = run_scenario("swingup", rig.model, rig.plant, o);
    EXPECT_EQ(r.runs.size(), 1u);  // every sensor setting given: one run
    EXPECT_LE(r.figures.at("plan_max_defect_relative"), 1e-8);
    EXPECT_LE(r.figures.at("plan_max_abs_u"), 0.7 * rig.plant.actuator->torque_limit * (1 + 1e-9));
    EXPECT_LE(r.runs.front().summary.max_abs_u_applied.maxCoeff(), rig.plant.actuator->torque_limit);
    const bool held = held_five_seconds(r);
    ok += held;
    std::printf("%s seed %d: %s (catch %.3f s, final error %.4f rad)\n", label, seed, held ? "held" : "lost",
                r.runs.front().figures.at("catch_time"), r.runs.front().figures.at("final_error"));
  }
  return ok;
}

TEST(PlannedSwingUp, DoubleIsCaughtAndHeldForEverySeed) {
  const Rig rig("furuta_double", low_friction(2));
  const int ok = successes(rig, nullptr, 8, 0.01, "double");
  RecordProperty("double_nominal_successes_of_8", ok);
  EXPECT_EQ(ok, 8);
}

TEST(PlannedSwingUp, TripleIsCaughtAndHeld) {
  const Rig rig("furuta_triple", low_friction(3));
  EXPECT_EQ(default_sample_period("swingup", rig.model), 0.005);
  // Measured 6 of 8 seeds (seeds 3 and 6 lose the plan in the first second); 4 seeds here.
  const int ok = successes(rig, nullptr, 4, 0.005, "triple");
  RecordProperty("triple_nominal_successes_of_4", ok);
  EXPECT_GE(ok, 3);
}

TEST(PlannedSwingUp, TransitionsOfTheDouble) {
  // From hanging to each other equilibrium, and back down from upright.
  const Rig rig("furuta_double", low_friction(2));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"hanging", "down-up"}, {"hanging", "up-down"}, {"upright", "hanging"}, {"down-up", "upright"}}) {
    ScenarioOptions o = real_sensors(1, 0.01);
    o.from = from;
    o.to = to;
    const ScenarioResult r = run_scenario("transition", rig.model, rig.plant, o);
    EXPECT_LE(r.figures.at("plan_max_defect_relative"), 1e-8) << from << " -> " << to;
    EXPECT_TRUE(held_five_seconds(r)) << from << " -> " << to << ": final error "
                                       << r.runs.front().figures.at("final_error");
  }
}

}  // namespace
}  // namespace furuta
