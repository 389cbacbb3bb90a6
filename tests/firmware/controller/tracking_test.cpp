// furuta/firmware/tracking.hpp: the phases of the planned swing-up, the wrapped errors and the
// time-varying feedback.
#include "furuta/firmware/tracking.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace fw = furuta::firmware;
using fw::TrackPhase;

TEST(FirmwareTracking, ErrorsWrapThePendulumAnglesOnly) {
  // x = [θ1, θ̇1, θ2, θ̇2, θ3, θ̇3]: the arm angle is not a pendulum angle.
  const double x[6] = {5.0, 0, 2 * M_PI + 0.1, 0, -0.2, 0}, r[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_NEAR(fw::pendulum_error(x, r, 6), 0.2, 1e-12);
  const double nan[6] = {0, 0, NAN, 0, 0, 0};
  EXPECT_FALSE(fw::pendulum_error(nan, r, 6) < 1.0);
  EXPECT_TRUE(fw::all_slow(r, 6, 0.5));
  const double fast[6] = {0, 0, 0, 0, 0, -0.6};
  EXPECT_FALSE(fw::all_slow(fast, 6, 0.5));
  // u = u_ref − Σ K_i e_i, e_2 wrapped: 2π + 0.1 − 0 → 0.1.
  const double K[6] = {1, 2, 3, 4, 5, 6};
  EXPECT_NEAR(fw::feedback(K, x, r, 0.5, 6), 0.5 - (1 * 5.0 + 3 * 0.1 + 5 * -0.2), 1e-12);
}

TEST(FirmwareTracking, TracksThePlanThenCatchesWithHysteresis) {
  const fw::SupervisorConfig c;  // catch 0.1 rad, 0.5 rad/s; release 0.3 rad; smoothing 0.1 s
  // Mid-plan, far from the target, near the reference: track.
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kTrack, 10, 200, 0.2, 2.0, false, 0.1, c).phase, TrackPhase::kTrack);
  // Lost: a pendulum angle beyond π/2 from the reference.
  const fw::TrackTransition lost = fw::next_track_phase(TrackPhase::kTrack, 10, 200, 1.7, 2.0, false, 0.1, c);
  EXPECT_EQ(lost.phase, TrackPhase::kReleased);
  EXPECT_TRUE(lost.released);
  // Inside the catch window and slow: catch, before or after the plan's end.
  const fw::TrackTransition caught = fw::next_track_phase(TrackPhase::kTrack, 199, 200, 0.05, 0.05, true, 2.0, c);
  EXPECT_EQ(caught.phase, TrackPhase::kCatch);
  EXPECT_TRUE(caught.caught);
  // Plan over, between the catch and release angles: hold (hysteresis); beyond release: off.
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kTrack, 200, 200, 0.2, 0.2, true, 2.0, c).phase, TrackPhase::kHold);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kHold, 250, 200, 0.2, 0.2, false, 0.5, c).phase, TrackPhase::kHold);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kHold, 250, 200, 0.35, 0.35, false, 0.5, c).phase,
            TrackPhase::kReleased);
  // Catch → balance after the smoothing time; balance stays below release; released is latched.
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kCatch, 300, 200, 0.2, 0.2, false, 0.05, c).phase, TrackPhase::kCatch);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kCatch, 300, 200, 0.2, 0.2, false, 0.1, c).phase, TrackPhase::kBalance);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kBalance, 300, 200, 0.29, 0.29, false, 9.0, c).phase,
            TrackPhase::kBalance);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kBalance, 300, 200, 0.31, 0.31, false, 9.0, c).phase,
            TrackPhase::kReleased);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kReleased, 300, 200, 0.0, 0.0, true, 9.0, c).phase,
            TrackPhase::kReleased);
  // No smoothing: straight to balance. A NaN error is never inside a window.
  fw::SupervisorConfig now = c;
  now.smoothing_time = 0;
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kHold, 250, 200, 0.05, 0.05, true, 0.0, now).phase,
            TrackPhase::kBalance);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kBalance, 300, 200, double(NAN), double(NAN), true, 1.0, c).phase,
            TrackPhase::kReleased);
  EXPECT_EQ(fw::next_track_phase(TrackPhase::kTrack, 10, 200, double(NAN), double(NAN), true, 1.0, c).phase,
            TrackPhase::kReleased);
}

}  // namespace
