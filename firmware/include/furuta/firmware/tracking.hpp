// The swing-up of a multi-link pendulum by a planned trajectory (furuta plan): follow the plan
// with time-varying LQR gains, then hand over to the LQR at the target. The one
// implementation, used by the exported controller and the runtime's TrajectorySupervisor.
// Dependency-free C++17.
//
// Tables at the controller's sample period T, sample k = 0..N−1: the reference x_k (nx), the
// feed-forward u_k, the gain K_k (1×nx). Phases:
//   track    k < N:  u = u_k − K_k e,  e = x̂ − x_k with the pendulum angles wrapped to (−π, π];
//   hold     k ≥ N (the plan is over) and not yet caught: the last row (x_{N−1}, u_{N−1},
//            K_{N−1}) held, close to the LQR at the target since the recursion's terminal cost is
//            the target's DARE solution;
//   catch    entered from track or hold when the pendulum angles are within catch_angle of the
//            target (wrapped) and every rate below catch_speed: u = (1 − s) u_track + s u_LQR,
//            s = time in catch / smoothing_time (BasicSupervisorConfig, supervisor.hpp);
//   balance  u = −K (x̂ − x_target), the target's arm angle replaced by the arm angle at the catch;
//   released from hold, catch or balance when a pendulum angle is beyond release_angle
//            (> catch_angle: the hysteresis) of the target — and from track, when a pendulum
//            angle is beyond π/2 of its reference (the plan is lost): the motor off, latched
//            until the controller is reset (a multi-link pendulum has no energy law to start
//            again from an arbitrary fall).
#ifndef FURUTA_FIRMWARE_TRACKING_HPP_
#define FURUTA_FIRMWARE_TRACKING_HPP_

#include <cmath>
#include <cstdint>

#include "furuta/firmware/conventions.hpp"
#include "furuta/firmware/safety.hpp"
#include "furuta/firmware/supervisor.hpp"

namespace furuta {
namespace firmware {

enum class TrackPhase : std::uint8_t { kTrack, kHold, kCatch, kBalance, kReleased };

/// Largest |wrap(x_i − r_i)| over the pendulum angles (state indices 2, 4, …).
template <class S>
S pendulum_error(const S* x, const S* r, int nx) noexcept {
  S worst = 0;
  for (int i = angle_index(kLinkJoint); i < nx; i += 2) {
    const S e = std::fabs(wrap(x[i] - r[i]));
    if (e != e) return e;  // NaN: in no window
    if (e > worst) worst = e;
  }
  return worst;
}

/// Every joint rate |x_i| below `speed`.
template <class S>
bool all_slow(const S* x, int nx, S speed) noexcept {
  for (int i = rate_index(kArmJoint); i < nx; i += 2)
    if (!(std::fabs(x[i]) < speed)) return false;
  return true;
}

/// u_ref − Σ K_i e_i, e = x − r with the pendulum angles wrapped (state order).
template <class S>
S feedback(const S* K, const S* x, const S* r, S u_ref, int nx) noexcept {
  S u = u_ref;
  for (int i = 0; i < nx; ++i) {
    S e = x[i] - r[i];
    if (i % 2 == 0 && i > kArmAngle) e = wrap(e);
    u -= K[i] * e;
  }
  return u;
}

/// One sample's phase decision: the phase so far, the sample index k into the tables (N rows),
/// the error to the current reference (track) and to the target (the others), whether the
/// rates are slow, and the time in the current phase.
struct TrackTransition {
  TrackPhase phase;
  bool caught;    ///< entered catch (or balance): restart the phase clock, take the arm angle
  bool released;  ///< the motor goes off, latched
};

template <class S>
TrackTransition next_track_phase(TrackPhase phase, long k, long N, S error_to_reference,
                                 S error_to_target, bool slow, S time_in_phase,
                                 const BasicSupervisorConfig<S>& c) noexcept {
  switch (phase) {
    case TrackPhase::kReleased:
      return {phase, false, false};
    case TrackPhase::kTrack:
    case TrackPhase::kHold: {
      if (phase == TrackPhase::kTrack && !(error_to_reference <= kPi<S> / 2))
        return {TrackPhase::kReleased, false, true};
      if (error_to_target < c.catch_angle && slow)
        return {c.smoothing_time > 0 ? TrackPhase::kCatch : TrackPhase::kBalance, true, false};
      if (k < N) return {TrackPhase::kTrack, false, false};
      if (!(error_to_target <= c.release_angle)) return {TrackPhase::kReleased, false, true};
      return {TrackPhase::kHold, false, false};
    }
    case TrackPhase::kCatch:
    case TrackPhase::kBalance:
      if (!(error_to_target <= c.release_angle)) return {TrackPhase::kReleased, false, true};
      if (phase == TrackPhase::kCatch && time_in_phase >= c.smoothing_time)
        return {TrackPhase::kBalance, false, false};
      return {phase, false, false};
  }
  return {TrackPhase::kReleased, false, true};
}

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_TRACKING_HPP_
