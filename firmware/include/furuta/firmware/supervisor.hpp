// The supervisor's state machine of a swing-up (thesis §2.4): swing-up from hanging, the
// catch into LQR balance in the linear region, back to swing-up when the pendulum falls out.
// The one implementation, used by the exported controller and the runtime's
// SwingUpSupervisor. Dependency-free C++17.
//
//   swing-up → catch    when |wrap θ2| < catch_angle and the rates are below catch_speed
//                       (→ balance at once if smoothing_time = 0);
//   catch → balance     after smoothing_time in catch;
//   catch, balance → swing-up (released) when |wrap θ2| > release_angle (> catch_angle: the
//                       gap is the hysteresis that keeps the switch from chattering).
// In catch the command blends u = (1 − s) u_swing + s u_LQR, s = time in catch / smoothing_time.
#ifndef FURUTA_FIRMWARE_SUPERVISOR_HPP_
#define FURUTA_FIRMWARE_SUPERVISOR_HPP_

#include <cstdint>

namespace furuta {
namespace firmware {

/// The switching thresholds (the controller config's switch: section); S = double for the
/// config, the controller's scalar when baked in.
template <class S = double>
struct BasicSupervisorConfig {
  S catch_angle = S(0.1);     ///< rad
  S catch_speed = S(0.5);     ///< rad/s, on the joint velocities
  S release_angle = S(0.3);   ///< rad (> catch_angle)
  S smoothing_time = S(0.1);  ///< s, 0 = switch at once
};
using SupervisorConfig = BasicSupervisorConfig<double>;

enum class Phase : std::uint8_t { kSwingUp, kCatch, kBalance };

struct Transition {
  Phase phase;    ///< the phase after this sample
  bool caught;    ///< entered catch (or balance) from swing-up: the caller restarts the phase
                  ///< clock and takes the balance reference
  bool released;  ///< left the window from catch or balance
};

/// One sample of the state machine: the phase so far, |wrap θ2| of the estimate, whether the
/// rates are all below catch_speed, and the time in the current phase (s).
template <class S>
Transition next_phase(Phase phase, S abs_link_angle, bool slow, S time_in_phase,
                      const BasicSupervisorConfig<S>& c) noexcept {
  if (phase == Phase::kSwingUp) {
    if (abs_link_angle < c.catch_angle && slow)
      return {c.smoothing_time > 0 ? Phase::kCatch : Phase::kBalance, true, false};
    return {phase, false, false};
  }
  if (abs_link_angle > c.release_angle) return {Phase::kSwingUp, false, true};
  if (phase == Phase::kCatch && time_in_phase >= c.smoothing_time) return {Phase::kBalance, false, false};
  return {phase, false, false};
}

/// The catch's blend of the swing-up and LQR commands at s in [0, 1].
template <class S>
S blend(S swing_up, S lqr, S s) noexcept {
  return (1 - s) * swing_up + s * lqr;
}

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_SUPERVISOR_HPP_
