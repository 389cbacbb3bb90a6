// furuta/firmware/safety.hpp: counts → angles, the dead band, the jump guard, the period
// guard, the plausibility of an estimate, angle wrapping.
#include "furuta/firmware/safety.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace fw = furuta::firmware;

struct Rig {
  static constexpr int kNumSensors = 2;
  static constexpr long kCountsPerRev[2] = {512, 1000};
  static constexpr double kZeroAngle[2] = {0.0, M_PI};
  static constexpr int kDeadBand = 2;
  static constexpr double kSamplePeriod = 0.01;
  static constexpr double kMaxSpeed = 100;
};

// One sample read from counters that have not wrapped since a reset at count 0: the
// accumulated position is the last reading itself.
void read_unwrapped(const std::int32_t* counts, std::int32_t* last, double* y, std::uint8_t& faults) {
  std::int64_t position[Rig::kNumSensors];
  for (int j = 0; j < Rig::kNumSensors; ++j) position[j] = last[j];
  fw::read_encoders<Rig>(counts, last, position, y, faults);
}

TEST(FirmwareSafety, CountsToAnglesWithDeadBandAndJumpGuard) {
  std::int32_t last[2] = {0, 0};
  double y[2];
  std::uint8_t faults = 0;
  const std::int32_t first[2] = {10, -250};
  read_unwrapped(first, last, y, faults);
  EXPECT_EQ(faults, 0);
  EXPECT_NEAR(y[0], 10 * 2 * M_PI / 512, 1e-15);
  EXPECT_NEAR(y[1], M_PI - 250 * 2 * M_PI / 1000, 1e-15);
  EXPECT_EQ(last[0], 10);
  // Unchanged and within the dead band: read as 0; changed: as counted.
  std::int32_t l2[2] = {1, 0};
  const std::int32_t small[2] = {1, 1};
  read_unwrapped(small, l2, y, faults);
  EXPECT_EQ(y[0], 0.0);                                     // still at 1 count: 0
  EXPECT_NEAR(y[1], M_PI + 2 * M_PI / 1000, 1e-15);         // moved to 1: 1 count
  // A jump beyond a quarter turn holds the last count and is reported.
  std::int32_t l3[2] = {0, 0};
  const std::int32_t jump[2] = {129, 250};
  read_unwrapped(jump, l3, y, faults);
  EXPECT_EQ(faults, fw::kBadInput);
  EXPECT_EQ(l3[0], 0);       // 129 > 512/4: held
  EXPECT_EQ(l3[1], 250);     // 250 = 1000/4: accepted
}

TEST(FirmwareSafety, PeriodGuard) {
  std::uint8_t faults = 0;
  EXPECT_EQ(fw::guard_period<Rig>(0.02, faults), 0.02);
  EXPECT_EQ(faults, 0);
  EXPECT_EQ(fw::guard_period<Rig>(0.1, faults), 0.1);  // 10 T: accepted
  for (double bad : {0.0, -0.01, 0.11, std::nan(""), double(INFINITY)}) {
    faults = 0;
    EXPECT_EQ(fw::guard_period<Rig>(bad, faults), 0.01) << bad;
    EXPECT_EQ(faults, fw::kBadPeriod) << bad;
  }
}

TEST(FirmwareSafety, OperatorStopLatches) {
  std::uint8_t latched = fw::kLeftWindow;
  EXPECT_FALSE(fw::latch_stop(false, latched));
  EXPECT_TRUE(fw::latch_stop(true, latched));
  EXPECT_TRUE(fw::latch_stop(false, latched));  // stays until reset
  EXPECT_EQ(latched, fw::kLeftWindow | fw::kOperatorStop);
}

TEST(FirmwareSafety, PlausibleStateAndWrap) {
  const double ok[4] = {1, 99, -3, -99};
  EXPECT_TRUE((fw::plausible_state<Rig, 4>(ok)));
  const double fast[4] = {1, 0, 0, 101};
  EXPECT_FALSE((fw::plausible_state<Rig, 4>(fast)));
  const double nan[4] = {0, 0, std::nan(""), 0};
  EXPECT_FALSE((fw::plausible_state<Rig, 4>(nan)));
  const double far_angle[4] = {1e6, 0, 0, 0};  // angles are not limited
  EXPECT_TRUE((fw::plausible_state<Rig, 4>(far_angle)));
  EXPECT_NEAR(fw::wrap(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(fw::wrap(-3 * M_PI / 2), M_PI / 2, 1e-15);
  EXPECT_NEAR(fw::wrap(M_PI), M_PI, 1e-15);  // (−π, π]
  EXPECT_NEAR(fw::wrap(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(fw::wrap(0.25f), 0.25f, 1e-7f);
  EXPECT_NEAR(fw::wrap(7.0), 7.0 - 2 * M_PI, 1e-14);
}

}  // namespace
