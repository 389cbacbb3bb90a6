// Study files: what they say, and every kind of mistake reported at its file:line:column with
// the key, what was expected and what was found.
#include <gtest/gtest.h>

#include <string>

#include "furuta/tools/sweep/run_plan.hpp"
#include "furuta/tools/sweep/study.hpp"

namespace furuta::sweep {
namespace {

// A study file placed in tests/tools/sweep/ (so that the spec path resolves).
std::string path() { return std::string(FURUTA_SOURCE_DIR) + "/tests/tools/sweep/inline.yaml"; }

const std::string kHead =
    "name: s\n"
    "spec: ../../../examples/furuta_single.yaml\n";

Study parse(const std::string& body) { return parse_study(kHead + body, path()); }

// The message of the SpecError parsing `body` throws; fails the test if none.
std::string error_of(const std::string& body) {
  try {
    parse(body);
  } catch (const SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << body;
  return "";
}

TEST(StudyFile, ReadsEverySetting) {
  const Study s = parse(
      "controller: {kind: balance, q_diag: [1, 0, 2, 0], r: 3}\n"
      "duration: 4\nsample_period: 0.005\nintegrator: cvode\nseed: 11\nseeds: 3\n"
      "sensors: {noise: 0.002, counts: 1024}\nactuator: {noise: 0.02, torque_limit: 2}\n"
      "initial_state: [0, 0, 5deg, 0]\n"
      "axes:\n"
      "  - {set: counts, values: [256, 512]}\n"
      "  - {set: sensor_noise, range: {from: 0.001, to: 0.1, count: 3, scale: log}}\n"
      "  - {set: [m1, m2], name: mass_error, as: relative, values: [-0.1, 0.1]}\n"
      "  - {set: initial_state.theta2, values: [0.05, 0.1]}\n"
      "success: {band: 0.1, hold: 1, max_torque: 4, catch_before: 3}\n"
      "plot: {x: counts, y: sensor_noise, facet: mass_error}\n");
  EXPECT_EQ(s.q_diag, (std::vector<double>{1, 0, 2, 0}));
  EXPECT_EQ(s.r, 3);
  EXPECT_EQ(s.duration, 4);
  EXPECT_EQ(s.sample_period, 0.005);
  EXPECT_FALSE(s.explicit_rk);
  EXPECT_EQ(s.seed, 11u);
  EXPECT_EQ(s.seeds, 3);
  EXPECT_EQ(*s.counts, 1024);
  EXPECT_EQ(*s.torque_limit, 2);
  EXPECT_NEAR((*s.initial_state)[2], 5 * M_PI / 180, 1e-15);
  ASSERT_EQ(s.axes.size(), 4u);
  EXPECT_EQ(s.axes[0].target, AxisTarget::kCounts);
  // A log range of 3 values: the ends and the geometric mean.
  ASSERT_EQ(s.axes[1].values.size(), 3u);
  EXPECT_NEAR(s.axes[1].values[1], 0.01, 1e-15);
  EXPECT_EQ(s.axes[1].values[2], 0.1);
  EXPECT_EQ(s.axes[2].parameters, (std::vector<std::string>{"m1", "m2"}));
  EXPECT_TRUE(s.axes[2].relative);
  EXPECT_EQ(s.axes[3].state_index, 2);
  EXPECT_EQ(num_runs(s), 2 * 3 * 2 * 2 * 3);
  EXPECT_EQ(*s.success.catch_before, 3);
  EXPECT_EQ(s.plot.facet, "mass_error");
}

struct BadCase {
  const char* body;
  const char* where;    // "LINE:COLUMN" (the head is lines 1-2)
  const char* key;
  const char* expected;  // a part of the expectation
};

TEST(StudyFile, EachMistakeIsReportedWhereItIs) {
  const BadCase cases[] = {
      {"duration: -1\n", "3:11", "duration", "a number in (0"},
      {"duraton: 1\n", "3:1", "duraton", "did you mean"},
      {"controller: dance\n", "3:13", "controller", "balance, swingup or exported"},
      {"controller: {kind: balance, q_diag: [1, 2]}\n", "3:37", "controller.q_diag", "a list of 4 weights"},
      {"integrator: rk4\n", "3:13", "integrator", "erk or cvode"},
      {"seeds: 2.5\n", "3:8", "seeds", "a whole number"},
      {"sampling: {method: sobol, samples: 4}\n", "3:20", "sampling.method", "latin-hypercube"},
      {"sampling: {method: monte-carlo}\n", "3:1", "sampling.samples", "the number of random points"},
      {"initial_state: [0, 0, 0.1]\n", "3:16", "initial_state", "a list of 4 numbers"},
      {"axes:\n  - {set: m3, values: [1]}\n", "4:11", "axes[0].set", "an independent parameter"},
      {"axes:\n  - {set: counts, values: [1.5]}\n", "4:28", "axes[0].values[0]", "whole counts"},
      {"axes:\n  - {set: sensor_noise, values: [-1]}\n", "4:34", "axes[0].values[0]", "sigma_v >= 0"},
      {"axes:\n  - {set: m2, as: relative, values: [-1]}\n", "4:38", "axes[0].values[0]", "a relative error > -1"},
      {"axes:\n  - {set: sensor_noise, as: relative, values: [0.1]}\n", "4:25", "axes[0].as", "only on an axis of spec parameters"},
      {"axes:\n  - {set: counts}\n", "4:5", "axes[0].values", "either values"},
      {"axes:\n  - {set: counts, range: {from: 1, to: 10}}\n", "4:19", "axes[0].range.count", "a grid needs count"},
      {"axes:\n  - {set: dt, values: [0.01]}\n", "4:11", "axes[0].set", "a setting or an independent parameter"},
      {"axes:\n  - {set: initial_state.phi, values: [0.01]}\n", "4:11", "axes[0].set", "theta2_dot"},
      {"axes:\n  - {set: [m1, m2], values: [0.1]}\n", "4:5", "axes[0].name", "a name for an axis that sets several"},
      {"axes:\n  - {set: counts, values: [1]}\n  - {set: counts, values: [2]}\n", "5:5", "axes[1].name", "a name of its own"},
      {"axes:\n  - {set: counts, values: [1]}\nplot: {x: sensor_noise}\n", "5:11", "plot.x", "an axis's name (counts)"},
      {"success: {hold: 20}\n", "3:17", "success.hold", "at most the duration"},
      {"axes: [\n", "", "yaml", "valid YAML"},
  };
  for (const BadCase& c : cases) {
    const std::string msg = error_of(c.body);
    SCOPED_TRACE(c.body);
    if (*c.where) {
      EXPECT_NE(msg.find(path() + ":" + c.where + ": error: " + c.key + ": expected"), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
  }
}

TEST(StudyFile, TheSpecMustExistAndItsErrorsPointIntoIt) {
  try {
    parse_study("name: s\nspec: nowhere.yaml\n", path());
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find(path() + ":2:7: error: spec: expected a spec file"), std::string::npos) << e.what();
  }
  try {
    parse_study("name: 3x\nspec: ../../../examples/furuta_single.yaml\n", path());
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find(":1:7: error: name: expected an identifier"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace furuta::sweep
