// furuta/firmware/supervisor.hpp: the switching state machine and the catch blend.
#include "furuta/firmware/supervisor.hpp"

#include <gtest/gtest.h>

namespace {

namespace fw = furuta::firmware;
using fw::Phase;

TEST(FirmwareSupervisor, CatchNeedsAngleAndSpeed) {
  const fw::SupervisorConfig c;  // 0.1 rad, 0.5 rad/s, 0.3 rad, 0.1 s
  EXPECT_EQ(fw::next_phase(Phase::kSwingUp, 0.2, true, 5.0, c).phase, Phase::kSwingUp);
  EXPECT_EQ(fw::next_phase(Phase::kSwingUp, 0.05, false, 5.0, c).phase, Phase::kSwingUp);
  const fw::Transition t = fw::next_phase(Phase::kSwingUp, 0.05, true, 5.0, c);
  EXPECT_EQ(t.phase, Phase::kCatch);
  EXPECT_TRUE(t.caught);
  EXPECT_FALSE(t.released);
  // No smoothing: straight to balance.
  fw::SupervisorConfig now = c;
  now.smoothing_time = 0;
  EXPECT_EQ(fw::next_phase(Phase::kSwingUp, 0.05, true, 0.0, now).phase, Phase::kBalance);
  // Swinging up, a large angle is not a release.
  EXPECT_FALSE(fw::next_phase(Phase::kSwingUp, 3.0, true, 0.0, c).released);
}

TEST(FirmwareSupervisor, CatchTimesOutIntoBalanceAndTheWindowReleases) {
  const fw::BasicSupervisorConfig<float> c{0.1f, 0.5f, 0.3f, 0.1f};
  EXPECT_EQ(fw::next_phase(Phase::kCatch, 0.2f, false, 0.05f, c).phase, Phase::kCatch);
  EXPECT_EQ(fw::next_phase(Phase::kCatch, 0.2f, false, 0.1f, c).phase, Phase::kBalance);
  // Hysteresis: between catch and release angle, balance stays.
  EXPECT_EQ(fw::next_phase(Phase::kBalance, 0.29f, false, 9.f, c).phase, Phase::kBalance);
  for (Phase p : {Phase::kCatch, Phase::kBalance}) {
    const fw::Transition t = fw::next_phase(p, 0.31f, true, 0.f, c);
    EXPECT_EQ(t.phase, Phase::kSwingUp);
    EXPECT_TRUE(t.released);
    EXPECT_FALSE(t.caught);
  }
}

TEST(FirmwareSupervisor, Blend) {
  EXPECT_EQ(fw::blend(2.0, -1.0, 0.0), 2.0);
  EXPECT_EQ(fw::blend(2.0, -1.0, 1.0), -1.0);
  EXPECT_DOUBLE_EQ(fw::blend(2.0, -1.0, 0.25), 1.25);
}

}  // namespace
