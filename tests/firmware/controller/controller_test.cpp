// furuta/firmware/controller.hpp as a whole: instantiated on the shipped double model with
// the constants of the exported double controller, and on a float model (parameters not
// baked) with the exported float controller's constants, it runs in the runtime's closed
// loop (FirmwareController, run_closed_loop) against the CVODE plant with 512-count encoders
// and swings the pendulum up and holds it; its safety on a bad sample; and on the same
// readings it commands what the exported controller (baked model) commands.
#include "furuta/firmware/controller.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/simulation/firmware_controller.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/runtime/simulation/simulation_log.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta_single.hpp"
#include "fw_float_model.hpp"
#include "fw_unit_double_controller.hpp"
#include "fw_unit_float_controller.hpp"

namespace {

namespace fw = furuta::firmware;
using DoubleController = fw::Controller<furuta_single::Model, fw_unit_double_controller::Constants>;
using FloatController = fw::Controller<fw_float_model::Model, fw_unit_float_controller::Constants>;

template <class Ctl>
furuta::SimulationLog swing_up(Ctl& controller, double sigma_v, std::uint64_t seed) {
  const furuta::PlantSpec spec = furuta::to_plant_spec(
      furuta::load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml"));
  const furuta::GeneratedModel<furuta_single::Model> model;
  furuta::PlantConfig config;
  config.sensor_sigma = sigma_v;
  config.seed = seed;
  furuta::Plant plant(model, spec, config);
  Eigen::VectorXd x0(4);
  x0 << 0, 0, M_PI, 0;
  return furuta::run_closed_loop(plant, controller, x0, 12.0);
}

void expect_swung_up_and_held(const furuta::SimulationLog& log) {
  ASSERT_TRUE(log.stop_reason().empty()) << log.stop_reason();
  double caught = -1;
  int changes = 0, last = furuta::kModeSwingUp;
  for (const furuta::LogRow& r : log.rows()) {
    EXPECT_LE(std::fabs(r.u[0]), 5.0);
    if (r.mode != last) ++changes, last = r.mode;
    if (r.mode == furuta::kModeBalance && caught < 0) caught = r.t;
    if (caught >= 0) {
      EXPECT_LT(std::fabs(furuta::wrap_angle(r.x[2])), 0.3) << "t = " << r.t;
    }
  }
  ASSERT_GE(caught, 0) << "never caught";
  EXPECT_LT(caught, 10.0);
  EXPECT_LE(changes, 4);
  EXPECT_EQ(log.rows().back().mode, furuta::kModeBalance);
  EXPECT_LT(std::fabs(furuta::wrap_angle(log.final_state()[2])), 0.05);
  // The logged estimate is the firmware's.
  EXPECT_NEAR(log.rows().back().x_hat[2], log.rows().back().x[2], 0.05);
}

TEST(FirmwareController, DoubleOnTheShippedModelSwingsUpInTheRuntimeLoop) {
  furuta::FirmwareController<furuta_single::Model, fw_unit_double_controller::Constants> controller;
  expect_swung_up_and_held(swing_up(controller, 0.0, 1));
  furuta::FirmwareController<furuta_single::Model, fw_unit_double_controller::Constants> noisy;
  expect_swung_up_and_held(swing_up(noisy, 0.001, 3));
}

TEST(FirmwareController, FloatModelSwingsUpInTheRuntimeLoop) {
  furuta::FirmwareController<fw_float_model::Model, fw_unit_float_controller::Constants> controller;
  expect_swung_up_and_held(swing_up(controller, 0.0, 1));
}

TEST(FirmwareController, CommandsWhatTheExportedControllerCommands) {
  // The same readings into the header-only controller on the shipped model (parameters as
  // Parameters{}) and into the exported one (parameters baked into its own model copy):
  // the two differ only in the rounding of the model's kernels.
  DoubleController::State a{};
  fw_unit_double_controller::Controller b{};
  DoubleController::reset(a);
  fw_unit_double_controller::reset(b);
  for (int k = 0; k < 400; ++k) {
    const std::int32_t counts[2] = {static_cast<std::int32_t>(20 * std::sin(0.05 * k)),
                                    static_cast<std::int32_t>(60 * std::sin(0.11 * k))};
    const auto ca = DoubleController::step(a, counts, 0.01, false);
    const auto cb = fw_unit_double_controller::step(b, counts, 0.01, false);
    ASSERT_EQ(ca.mode, cb.mode) << k;
    EXPECT_NEAR(ca.torque, cb.torque, 1e-9) << k;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.x_hat[i], b.x_hat[i], 1e-9) << k;
  }
}

TEST(FirmwareController, SafetyOnBadSamples) {
  FloatController::State c{};
  FloatController::reset(c);
  const std::int32_t rest[2] = {0, 3};
  auto cmd = FloatController::step(c, rest, 0.01f, false);
  EXPECT_EQ(cmd.mode, fw::Mode::kSwingUp);
  EXPECT_NE(cmd.torque, 0.0f);
  // A bad period is flagged and replaced; a jump is held and flagged.
  cmd = FloatController::step(c, rest, -1.0f, false);
  EXPECT_TRUE(cmd.faults & fw::kBadPeriod);
  const std::int32_t jump[2] = {0, 300};
  cmd = FloatController::step(c, jump, 0.01f, false);
  EXPECT_TRUE(cmd.faults & fw::kBadInput);
  // Garbage: never beyond the torque limit, amplifier within [0, 5] V.
  for (std::int32_t g : {INT_MAX, INT_MIN, 12345, -999}) {
    // −g modulo 2^32 (INT_MIN stays INT_MIN): negating INT_MIN as an int32 is undefined.
    const std::int32_t counts[2] = {g, static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(g))};
    cmd = FloatController::step(c, counts, 1e-30f, false);
    EXPECT_LE(std::fabs(cmd.torque), fw_unit_float_controller::kTorqueLimit);
    EXPECT_GE(cmd.amplifier, 0.0f);
    EXPECT_LE(cmd.amplifier, 5.0f);
  }
  // The operator stop latches off until reset.
  cmd = FloatController::step(c, rest, 0.01f, true);
  EXPECT_EQ(cmd.mode, fw::Mode::kOff);
  EXPECT_EQ(cmd.torque, 0.0f);
  cmd = FloatController::step(c, rest, 0.01f, false);
  EXPECT_EQ(cmd.mode, fw::Mode::kOff);
  EXPECT_TRUE(cmd.faults & fw::kOperatorStop);
  FloatController::reset(c);
  EXPECT_EQ(FloatController::step(c, rest, 0.01f, false).mode, fw::Mode::kSwingUp);
}

}  // namespace
