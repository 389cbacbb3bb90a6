// The controller exported for firmware: what a controller config file (YAML) may set, with
// the defaults of the thesis (§2.4). Every key is optional; an absent file means
// all defaults. Format (docs/firmware.md):
//
//   scalar: float                 # float (microcontrollers with a single-precision FPU) or double
//   sample_period: 0.01           # nominal T, s (step() takes the measured dt)
//   lqr: {q_diag: [1, 0, 1, 0], r: 1}          # u = −K x about upright, K from the DARE at T
//   estimator: {sensor_noise: 0.001, actuator_noise: 0.01, initial_variance: 0.01}
//   swing_up: {law: astrom, gain: 100, acceleration_limit: 15,
//              centering_frequency: 2, centering_damping: 0.7}
//       astrom: Åström–Furuta energy control of the pendulum energy (arm at rest), as an arm
//               acceleration a = sat(gain·(E_p − E_d)/E_d·sgn(κ cos θ2 θ̇2)) − ω²θ1 − 2ζωθ̇1
//               (rad/s²), turned into torque through the model; gain default 100 rad/s²
//       thesis: the thesis's torque law on the total energy (§2.4), gain k default 0.8 N·m
//   switch: {catch_angle: 0.1, catch_speed: 0.5, release_angle: 0.3, smoothing_time: 0.1}
//   safety: {on_leaving_window: swing_up, dead_band_counts: 2, max_speed: 100}
//   encoders: {zero_angles: [0, 180deg]}       # joint angle at count 0 (pendulum hanging)
//
// Numbers are spec expressions (deg/rad units, pi). Errors are SpecErrors with file, line,
// column, key, expected and found.
#pragma once

#include <string>
#include <vector>

#include "furuta/firmware/supervisor.hpp"
#include "furuta/firmware/swingup.hpp"
#include "furuta/modeler/spec.hpp"

namespace furuta {

struct ControllerConfig {
  bool single_precision = true;
  double sample_period = 0.01;
  std::vector<double> q_diag;      ///< empty: the thesis's weights for the model's size
  double r = 1.0;
  double sensor_noise = 0.001;     ///< σ_v, rad (encoder quantisation variance is added)
  double actuator_noise = 0.01;    ///< σ_w, N·m
  double initial_variance = 0.01;  ///< P̂(0) = this · I
  using SwingUpLaw = firmware::SwingUpConfig::Law;
  /// swing_up: law (astrom), gain (rad/s² for astrom, N·m for thesis:
  /// default_swing_up_gain), acceleration_limit (astrom: |pumping arm acceleration| ≤ it,
  /// rad/s²), centering_frequency and centering_damping (astrom: ω, ζ of the arm's return to
  /// θ1 = 0).
  firmware::SwingUpConfig swing_up;
  /// switch: catch_angle (rad, |wrap θ2| below it …), catch_speed (rad/s, … and |θ̇1|, |θ̇2|
  /// below it: balance), release_angle (rad: leaving this window while balancing …),
  /// smoothing_time (s of blend from swing-up to LQR after the catch, 0 = none).
  firmware::SupervisorConfig supervisor;
  bool off_on_leaving_window = false;  ///< leaving the window stops the motor (true) or swings up again
  int dead_band_counts = 2;        ///< |counts| below it with no change read as 0
  double max_speed = 100.0;        ///< rad/s: an estimate beyond it is a fault
  std::vector<double> zero_angles; ///< per sensor; empty: 0 for the arm, π for pendulum links
  std::string source;              ///< file name ("" = defaults)
  /// Where lqr.q_diag and encoders.zero_angles stand in the file, for errors found when the
  /// model is known (their sizes).
  SourceLocation q_diag_at, zero_angles_at;
};

/// Defaults only (no file).
ControllerConfig default_controller_config();

/// The swing-up gain of a law when the config does not give one: 100 rad/s² (astrom), 0.8 N·m
/// (thesis).
using firmware::default_swing_up_gain;

/// Reads a controller config file; throws SpecError on bad input (file, line, key).
ControllerConfig load_controller_config(const std::string& path);
ControllerConfig parse_controller_config(const std::string& text, const std::string& filename);

}  // namespace furuta
