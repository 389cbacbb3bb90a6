// identify() on simulated logs of the single pendulum (furuta_single_friction.yaml, every
// base parameter non-zero): the identified base parameters against their values at the
// spec's parameters (the modeler's base combinations, BaseParameter::value), which the
// simulation, run with the spec's own model, must reproduce:
//  - noise-free, ideal sensors, 1 kHz, angles only (differentiated): 1e-6 relative;
//  - the same with the logged (true) rates: 1e-4 (what they allow, see below);
//  - 512-count encoders, σ_v = 0.001 rad, σ_w = 0.01 N·m, two 120 s logs: 2 % (the
//    pendulum's Coulomb friction 5 %, see there);
// and the identified spec: its own base parameters (regressor of the written file, loaded
// again) equal the identified ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "furuta/tools/identification/identified_spec.hpp"
#include "furuta/tools/identification/identify.hpp"
#include "simulated_log.hpp"

namespace furuta::test {
namespace {

const std::string kSpec =
    std::string(FURUTA_SOURCE_DIR) + "/tests/tools/identification/furuta_single_friction.yaml";

struct Fixture {
  ModelSpec spec = load_spec(kSpec);
  Regressor r = derive_regressor(spec);
  BaseParameters b = find_base_parameters(r);
  std::vector<std::string> joints;
  Fixture() {
    for (int row : spec.joint_rows()) joints.push_back(spec.rows[row].name);
  }
};

Fixture& setup() {
  static Fixture s;
  return s;
}

std::filesystem::path temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "furuta_identify_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Identifies from one simulated log and returns the worst relative error, printing each.
double worst_error(const std::string& label, const PlantConfig& config, double duration,
                   const IdentifyOptions& options, double each_bound,
                   IdentificationResult* out = nullptr, int runs = 1,
                   const std::map<std::string, double>& loose_bounds = {}) {
  Fixture& s = setup();
  std::vector<IdentificationLog> logs;
  for (int k = 0; k < runs; ++k) {
    const auto path = temp(label + std::to_string(k) + ".csv");
    PlantConfig c = config;
    c.seed = config.seed + static_cast<std::uint64_t>(k);
    write_simulated_log(s.spec, c, default_sines(), duration, path);
    logs.push_back(read_identification_log(path.string(), s.joints, 1, options.logged_rates));
  }
  const IdentificationResult res = identify(s.spec, s.r, s.b, logs, options);
  double worst = 0;
  std::printf("%s: cut-off %.4g Hz, %ld samples, condition %.3g, residual RMS %.3g / %.3g N·m\n",
              label.c_str(), res.logs[0].cutoff, res.logs[0].samples, res.condition,
              res.residual_rms[0], res.residual_rms[1]);
  for (size_t j = 0; j < res.parameters.size(); ++j) {
    const IdentifiedParameter& p = res.parameters[j];
    const double truth = s.b.base[j].value;
    const double err = std::abs(p.value - truth) / std::abs(truth);
    std::printf("  %-45s true %-14.8g identified %-14.8g rel. error %.2e (std/|value| %.2e)\n",
                p.name.c_str(), truth, p.value, err, p.relative);
    const auto loose = loose_bounds.find(p.name);
    EXPECT_LE(err, loose == loose_bounds.end() ? each_bound : loose->second) << label << ": " << p.name;
    if (loose == loose_bounds.end()) worst = std::max(worst, err);
  }
  std::printf("  worst relative error %.2e%s\n", worst, loose_bounds.empty() ? "" : " (the others)");
  if (out) *out = res;
  return worst;
}

TEST(Identify, EveryBaseParameterIsNonZero) {
  for (const BaseParameter& p : setup().b.base) EXPECT_GT(std::abs(p.value), 1e-5);
  EXPECT_EQ(setup().b.base.size(), 14u);
}

TEST(Identify, NoiseFreeAnglesOnly) {
  IdentifyOptions o;
  const double worst = worst_error("noise_free_angles", ideal_config(), 20, o, 1e-6);
  EXPECT_LE(worst, 1e-6);
}

TEST(Identify, NoiseFreeLoggedRates) {
  IdentifyOptions o;
  o.logged_rates = true;
  // The logged rates are the true rates at the sample instants, which carry the hold's
  // ripple (O(T²) in q̇, against O(T³) in q): less accurate than the angles.
  const double worst = worst_error("noise_free_rates", ideal_config(), 20, o, 1e-4);
  EXPECT_LE(worst, 1e-4);
}

TEST(Identify, QuantisedNoisyWithinTwoPercent) {
  PlantConfig c = ideal_config();
  c.counts_per_rev = 512;
  c.sensor_sigma = 0.001;
  c.actuator_sigma = 0.01;
  c.seed = 7;
  IdentificationResult res;
  // The pendulum's Coulomb friction is the exception: its column tanh(q̇ / v) is steepest at
  // the velocity reversals, where the 512-count staircase is coarsest in time, and the
  // estimate is biased by about 3 % (more data does not shrink it: 2.1 % from one 120 s
  // log, 3.2 % from two).
  const double worst = worst_error("noisy", c, 120, IdentifyOptions{}, 0.02, &res, 2,
                                   {{"fc_theta2", 0.05}});
  EXPECT_LE(worst, 0.02);
}

TEST(Identify, IdentifiedSpecReproducesTheBaseParameters) {
  Fixture& s = setup();
  PlantConfig c = ideal_config();
  IdentifyOptions o;
  IdentificationResult res;
  worst_error("noise_free_spec", c, 20, o, 1e-6, &res);
  const IdentifiedStandardParameters sp = identified_standard_parameters(s.r, s.b, res.theta);
  ASSERT_TRUE(sp.problems.empty()) << sp.problems.front();
  const auto path = temp("identified.yaml");
  std::ofstream(path) << identified_spec_yaml(s.r, sp.pi, "test");
  const ModelSpec again = load_spec(path.string());
  const Regressor r2 = derive_regressor(again);
  const BaseParameters b2 = find_base_parameters(r2);
  ASSERT_EQ(b2.base.size(), s.b.base.size());
  for (size_t j = 0; j < b2.base.size(); ++j) {
    EXPECT_EQ(b2.combination(r2, static_cast<int>(j)), s.b.combination(s.r, static_cast<int>(j)));
    EXPECT_NEAR(b2.base[j].value, res.theta(static_cast<long>(j)),
                1e-12 * std::max(1.0, std::abs(res.theta(static_cast<long>(j)))));
  }
  // The directions the dynamics do not see keep the spec's values: the arm's mcy, mcz and
  // Ixx about its frame origin are absent, so its centre of mass stays on its x axis and its
  // I_xx about the centre of mass is the spec's.
  const ModelSpec& spec = s.spec;
  EXPECT_EQ(again.evaluate(again.rows[0].body->com[1]), 0.0);
  EXPECT_EQ(again.evaluate(again.rows[0].body->com[2]), 0.0);
  EXPECT_NEAR(again.evaluate(again.rows[0].body->inertia[0][0]),
              spec.evaluate(spec.rows[0].body->inertia[0][0]), 1e-15);
}

}  // namespace
}  // namespace furuta::test
