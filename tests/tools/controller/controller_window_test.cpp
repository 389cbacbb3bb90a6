// The balance window of the exported controller (config safety.on_leaving_window: off, as
// on the thesis's rig): caught from upright, then pushed beyond the release angle, the motor
// goes off and stays off, even back inside the window, until reset().
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "furuta_single_off_controller.hpp"

namespace {

namespace ctl = furuta_single_off_controller;

static_assert(std::is_same_v<ctl::Scalar, double>, "the config asks for double");

constexpr double kCount = 2 * M_PI / 512;

// Counts for θ2 (pendulum count 0 is hanging, θ2 = π), arm at 0.
std::int32_t pendulum_counts(double theta2) {
  return static_cast<std::int32_t>(std::lround((theta2 - M_PI) / kCount));
}

// Moves the reading to θ2 in steps of 8 counts (no impossible jumps), then holds it.
ctl::Command go_to(ctl::Controller& c, std::int32_t& now, double theta2, int hold) {
  const std::int32_t target = pendulum_counts(theta2);
  ctl::Command cmd{};
  while (now != target) {
    now += std::max(-8, std::min(8, target - now));
    const std::int32_t counts[2] = {0, now};
    cmd = ctl::step(c, counts, 0.01, false);
    EXPECT_FALSE(cmd.faults & ctl::kBadInput);
  }
  for (int k = 0; k < hold; ++k) {
    const std::int32_t counts[2] = {0, now};
    cmd = ctl::step(c, counts, 0.01, false);
  }
  return cmd;
}

TEST(ControllerWindow, LeavingTheWindowTurnsTheMotorOffUntilReset) {
  ctl::Controller c;
  ctl::reset(c);
  std::int32_t now = 0;
  ctl::Command cmd = go_to(c, now, 0.0, 100);  // held upright and still: caught
  ASSERT_EQ(cmd.mode, ctl::Mode::kBalance);
  cmd = go_to(c, now, 0.05, 20);  // inside the window: balancing, pushing back
  EXPECT_EQ(cmd.mode, ctl::Mode::kBalance);
  EXPECT_NE(cmd.torque, 0.0);
  cmd = go_to(c, now, 0.45, 30);  // beyond the 0.3 rad release angle
  EXPECT_EQ(cmd.mode, ctl::Mode::kFault);
  EXPECT_TRUE(cmd.faults & ctl::kLeftWindow);
  EXPECT_EQ(cmd.torque, 0.0);
  EXPECT_EQ(cmd.amplifier, 2.5);  // stopped
  cmd = go_to(c, now, 0.0, 50);  // back inside: still off (latched)
  EXPECT_EQ(cmd.mode, ctl::Mode::kFault);
  EXPECT_EQ(cmd.torque, 0.0);
  ctl::reset(c);  // the operator re-arms it
  now = 0;
  const std::int32_t hanging[2] = {0, 0};
  EXPECT_EQ(ctl::step(c, hanging, 0.01, false).mode, ctl::Mode::kSwingUp);
}

}  // namespace
