{{BANNER}}
//
// The controller of {{NAME}} for a microcontroller: an extended Kalman filter on the
// nonlinear model, energy swing-up, the switch to LQR, and the rig's safety — in fixed-size
// arrays, dependency-free C++17 (<cmath>, <cstdint>), no heap, no exceptions, no RTTI.
//
// Each sample, step(c, counts, dt, stop):
//   1. encoder counts → joint angles  θ_j = counts_j · 2π / N_j + θ_j(count 0)
//      (a dead band reads |counts| < {{DEAD_BAND}} with no change as 0);
//   2. EKF correction with y = the measured angles (Joseph form);
//   3. the supervisor's command on the estimate x̂ = [θ1, θ̇1, θ2, θ̇2, …]:
//        swing-up  pumping p = (E − E_d)/E_d · sgn(κ cos θ2 θ̇2), E = T + U − U_h, κ = H21(0);
//                  Åström–Furuta: arm acceleration a = sat(gain p) − ω²θ1 − 2ζωθ̇1 with E the
//                  pendulum's energy (arm at rest), torque from the model's θ̈1(x, τ);
//                  thesis §2.4: u = gain p (total energy), minus 2 U_max θ1/π beyond
//                  |θ1| > π/2 (end of travel);
//        catch     a blend from the swing-up to the LQR command over the smoothing time;
//        balance   u = −K (x̂ − x_ref), θ2 wrapped to (−π, π];
//      switching to catch when |θ2| < catch angle and |θ̇1|, |θ̇2| < catch speed, back (or
//      off) when |θ2| > release angle; u saturated at ±U_max;
//   4. EKF prediction over dt with that command: F̂ = ∂f/∂x, Ĝ = ∂f/∂u at x̂ (generated
//      analytic Jacobians), exp([F̂ Ĝ f; 0 0 0] dt) → Φ̂, Γ̂, Γ̂0 f (Taylor series with scaling
//      and squaring), x̄ = x̂ + Γ̂0 f(x̂, u), P̄ = Φ̂ P̂ Φ̂ᵀ + Γ̂ W Γ̂ᵀ (thesis §2.1.2).
// The motor (when driven; off and fault modes give 0 V): V = R τ / Kt + Ke θ̇1, amplifier command 2.5 V + 2.5 V · V / V_supply in [0, 5] V.
// Safety: the operator stop latches the motor off (until reset()); a non-finite or too fast
// estimate, or an impossible jump of the counts, commands zero for the sample, restarts the
// filter from the readings and is reported in `faults`. A bad sample never produces a
// command outside ±U_max.
//
// Data baked in at generation (from the spec and the controller config):
{{CONSTANTS_SUMMARY}}
#ifndef {{GUARD}}
#define {{GUARD}}

#include <cstdint>

namespace {{NAMESPACE}} {

using Scalar = {{SCALAR}};

inline constexpr int kNumStates = {{NX}};
inline constexpr int kNumInputs = 1;
inline constexpr int kNumSensors = {{NY}};
inline constexpr Scalar kSamplePeriod = {{DT}};   ///< nominal T, s
inline constexpr long kCountsPerRev[kNumSensors] = { {{COUNTS}} };
inline constexpr Scalar kTorqueLimit = {{UMAX}};  ///< N·m

enum class Mode : std::uint8_t { kOff = 0, kSwingUp = 1, kCatch = 2, kBalance = 3, kFault = 4 };

/// Fault bits of Command::faults.
enum Fault : std::uint8_t {
  kNoFault = 0,
  kOperatorStop = 1,   ///< stop requested: motor off until reset()
  kLeftWindow = 2,     ///< the pendulum left the balance window (motor off if so configured)
  kBadEstimate = 4,    ///< non-finite or too fast estimate: filter restarted this sample
  kBadInput = 8,       ///< counts jumped by more than a quarter turn in one sample: held
  kBadPeriod = 16,     ///< dt not in (0, 10 T]: the nominal period was used
};

struct Command {
  Scalar torque;     ///< N·m, |torque| ≤ kTorqueLimit
  Scalar voltage;    ///< V across the motor (R τ / Kt + Ke θ̇1), 0 without motor data
  Scalar amplifier;  ///< amplifier command in [0, 5] V, 2.5 V = stopped
  Mode mode;
  std::uint8_t faults;
};

/// Everything the controller remembers between samples (plain data, fixed size).
struct Controller {
  Scalar x_hat[kNumStates];              ///< corrected estimate x̂(k)
  Scalar x_bar[kNumStates];              ///< prediction x̄(k+1)
  Scalar P[kNumStates * kNumStates];     ///< predicted covariance P̄ (row-major)
  std::int32_t last_counts[kNumSensors];
  Scalar x_ref[kNumStates];              ///< LQR reference (the arm angle at the catch)
  Scalar mode_time;                      ///< s in the current mode
  Mode mode;
  std::uint8_t latched;                  ///< latched faults (operator stop, window)
  bool started;
};

/// The pendulum hanging at rest with the encoders reading 0 there; swing-up mode.
void reset(Controller& c) noexcept;

/// One sample: counts of each encoder (kNumSensors, spec order), the time since the last
/// sample dt (s; kSamplePeriod if unknown) and the operator stop input.
Command step(Controller& c, const std::int32_t counts[kNumSensors], Scalar dt,
             bool operator_stop) noexcept;

/// The estimate the last command was computed from (kNumStates).
inline const Scalar* estimate(const Controller& c) noexcept { return c.x_hat; }

}  // namespace {{NAMESPACE}}

#endif  // {{GUARD}}
