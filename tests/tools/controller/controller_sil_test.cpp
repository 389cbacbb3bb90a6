// Software in the loop: the exported controller (float, as on the microcontroller) swings
// the nonlinear CVODE plant (double, the generated model) up from hanging and holds it, with
// 512-count encoders, sensor noise and actuator noise, across seeds; and its safety: the
// operator stop, impossible count jumps, bad sample periods and garbage never produce a
// command beyond the torque limit.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/runtime/simulation/simulation_log.hpp"
#include "furuta_single.hpp"
#include "furuta_single_fw_controller.hpp"

namespace {

namespace ctl = furuta_single_fw_controller;

struct Outcome {
  double catch_time = -1;     ///< first entry into balance, s
  bool held = true;           ///< never beyond 0.3 rad after the catch
  double max_torque = 0;
  int mode_changes = 0;
  double final_angle = 0;     ///< |wrap θ2| at the end
};

Outcome run(std::uint64_t seed, double sigma_v, double sigma_w, double duration = 15.0) {
  const furuta::PlantSpec spec = furuta::to_plant_spec(
      furuta::load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml"));
  const furuta::GeneratedModel<furuta_single::Model> model;
  furuta::PlantConfig config;
  config.sensor_sigma = sigma_v;
  config.actuator_sigma = sigma_w;
  config.seed = seed;
  furuta::Plant plant(model, spec, config);
  Eigen::VectorXd x0(4);
  x0 << 0, 0, M_PI, 0;
  plant.reset(x0);
  ctl::Controller c;
  ctl::reset(c);
  Outcome o;
  ctl::Mode last = ctl::Mode::kSwingUp;
  const double zero[2] = {0.0, M_PI};
  for (long k = 0; k * 0.01 < duration; ++k) {
    const Eigen::VectorXd y = plant.measure();
    std::int32_t counts[2];
    for (int j = 0; j < 2; ++j) {
      const double delta = 2 * M_PI / ctl::kCountsPerRev[j];
      counts[j] = static_cast<std::int32_t>(std::lround((y[j] - zero[j]) / delta));
    }
    const ctl::Command cmd = ctl::step(c, counts, 0.01f, false);
    EXPECT_LE(std::fabs(cmd.torque), 5.0f);
    EXPECT_GE(cmd.amplifier, 0.0f);
    EXPECT_LE(cmd.amplifier, 5.0f);
    o.max_torque = std::max(o.max_torque, static_cast<double>(std::fabs(cmd.torque)));
    if (cmd.mode != last) ++o.mode_changes, last = cmd.mode;
    if (cmd.mode == ctl::Mode::kBalance && o.catch_time < 0) o.catch_time = plant.time();
    const double th2 = furuta::wrap_angle(plant.state()[2]);
    if (o.catch_time >= 0 && std::fabs(th2) > 0.3) o.held = false;
    Eigen::VectorXd u(1);
    u[0] = cmd.torque;
    plant.step(u);
  }
  o.final_angle = std::fabs(furuta::wrap_angle(plant.state()[2]));
  return o;
}

TEST(ControllerSil, SwingsUpAndHoldsWithQuantisedEncoders) {
  const Outcome o = run(1, 0.0, 0.0);
  ASSERT_GE(o.catch_time, 0) << "never caught";
  EXPECT_LT(o.catch_time, 10.0);
  EXPECT_TRUE(o.held);
  EXPECT_LT(o.final_angle, 0.05);
  EXPECT_LE(o.max_torque, 5.0);
  EXPECT_LE(o.mode_changes, 4);  // swing-up → catch → balance, no chatter
}

TEST(ControllerSil, SwingsUpAndHoldsWithNoiseAcrossSeeds) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Outcome o = run(seed, 0.001, 0.01);
    ASSERT_GE(o.catch_time, 0) << "seed " << seed << ": never caught";
    EXPECT_LT(o.catch_time, 10.0) << "seed " << seed;
    EXPECT_TRUE(o.held) << "seed " << seed;
    EXPECT_LT(o.final_angle, 0.1) << "seed " << seed;
    EXPECT_LE(o.mode_changes, 6) << "seed " << seed;
  }
}

TEST(ControllerSafety, OperatorStopLatchesTheMotorOff) {
  ctl::Controller c;
  ctl::reset(c);
  const std::int32_t counts[2] = {0, 3};
  ctl::Command cmd = ctl::step(c, counts, 0.01f, false);
  EXPECT_NE(cmd.torque, 0.0f);  // swinging up
  cmd = ctl::step(c, counts, 0.01f, true);
  EXPECT_EQ(cmd.torque, 0.0f);
  EXPECT_EQ(cmd.mode, ctl::Mode::kOff);
  EXPECT_TRUE(cmd.faults & ctl::kOperatorStop);
  EXPECT_FLOAT_EQ(cmd.amplifier, 2.5f);  // stopped
  cmd = ctl::step(c, counts, 0.01f, false);  // released: still off until reset
  EXPECT_EQ(cmd.torque, 0.0f);
  ctl::reset(c);
  EXPECT_NE(ctl::step(c, counts, 0.01f, false).torque, 0.0f);
}

TEST(ControllerSafety, BadInputsNeverGiveAWildCommand) {
  ctl::Controller c;
  ctl::reset(c);
  std::int32_t counts[2] = {0, 0};
  // An impossible jump (a glitch of the encoder interface) is held and reported.
  counts[1] = 300;
  ctl::Command cmd = ctl::step(c, counts, 0.01f, false);
  EXPECT_TRUE(cmd.faults & ctl::kBadInput);
  EXPECT_LE(std::fabs(cmd.torque), 5.0f);
  // A bad sample period is replaced by the nominal one.
  counts[1] = 0;
  cmd = ctl::step(c, counts, -1.0f, false);
  EXPECT_TRUE(cmd.faults & ctl::kBadPeriod);
  cmd = ctl::step(c, counts, std::nanf(""), false);
  EXPECT_TRUE(cmd.faults & ctl::kBadPeriod);
  // Garbage for a while: every command stays finite and within the limit.
  std::uint32_t s = 12345;
  for (int k = 0; k < 2000; ++k) {
    s ^= s << 13, s ^= s >> 17, s ^= s << 5;
    counts[0] = static_cast<std::int32_t>(s);
    counts[1] = (k % 3 == 0) ? INT32_MAX : INT32_MIN + static_cast<std::int32_t>(s % 7);
    cmd = ctl::step(c, counts, (k % 5 == 0) ? 1e6f : 0.01f, false);
    ASSERT_TRUE(std::isfinite(cmd.torque));
    ASSERT_LE(std::fabs(cmd.torque), 5.0f);
    ASSERT_TRUE(std::isfinite(cmd.voltage));
    ASSERT_GE(cmd.amplifier, 0.0f);
    ASSERT_LE(cmd.amplifier, 5.0f);
  }
}

TEST(ControllerSafety, DeadBandReadsTinyStillCountsAsZero) {
  // Motor off (operator stop) so that only the readings move the estimate.
  const double count = 2 * M_PI / 512;
  for (const std::int32_t n : {1, 5}) {
    ctl::Controller c;
    ctl::reset(c);
    const std::int32_t rest[2] = {0, 0}, moved[2] = {n, 0};
    ctl::step(c, rest, 0.01f, true);
    ctl::step(c, moved, 0.01f, true);  // a change: read as n counts
    for (int k = 0; k < 100; ++k) ctl::step(c, moved, 0.01f, true);  // then still
    // Below the dead band (2 counts) a still reading is 0; above it, it stays n counts.
    const double expected = n < 2 ? 0.0 : n * count;
    EXPECT_NEAR(ctl::estimate(c)[0], expected, count / 4) << n << " counts";
  }
}

}  // namespace
