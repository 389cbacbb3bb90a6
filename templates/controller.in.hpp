{{BANNER}}
//
// The controller of {{NAME}} for a microcontroller: the constants of this model and config
// for the header-only controller of furuta/firmware/controller.hpp (written beside this file:
// an extended Kalman filter on the nonlinear model, energy swing-up, the switch to LQR and the
// rig's safety, dependency-free C++17, no heap, no exceptions, no RTTI), and its interface.
// {{HEADER_SOURCE}} instantiates it for the model {{MODEL_HEADER}}.
//
// Each sample, step(c, counts, dt, stop): counts → angles (dead band |counts| < {{DEAD_BAND}}),
// EKF correction, the supervisor's command (swing-up, catch, balance; saturated at ±U_max),
// EKF prediction with it; see furuta/firmware/controller.hpp.
// Safety: the operator stop latches the motor off on the sample it is seen, whatever else that
// sample brings (until reset()); the counts are read as a wrapping 32-bit counter (modular
// differences, accumulated in 64 bits), so any int32 reading is safe; a non-finite or too fast
// estimate, or an impossible jump of the counts, commands zero for the sample, restarts the
// filter from the readings and is reported in `faults`. A bad sample never produces a
// command outside ±U_max.
//
// Data baked in at generation (from the spec and the controller config):
{{CONSTANTS_SUMMARY}}
#ifndef {{GUARD}}
#define {{GUARD}}

#include <cstdint>

#include "furuta/firmware/state.hpp"
#include "furuta/firmware/supervisor.hpp"
#include "furuta/firmware/swingup.hpp"

namespace {{NAMESPACE}} {

using Scalar = {{SCALAR}};

inline constexpr int kNumStates = {{NX}};
inline constexpr int kNumInputs = 1;
inline constexpr int kNumSensors = {{NY}};
inline constexpr Scalar kSamplePeriod = {{DT}};   ///< nominal T, s
inline constexpr std::int32_t kCountsPerRev[kNumSensors] = { {{COUNTS}} };  ///< N_j in [1, 2^30]
inline constexpr Scalar kTorqueLimit = {{UMAX}};  ///< N·m

using Mode = furuta::firmware::Mode;
/// Fault bits of Command::faults (furuta/firmware/safety.hpp).
using Fault = furuta::firmware::Fault;
using furuta::firmware::kNoFault;
using furuta::firmware::kOperatorStop;
using furuta::firmware::kLeftWindow;
using furuta::firmware::kBadEstimate;
using furuta::firmware::kBadInput;
using furuta::firmware::kBadPeriod;

using Command = furuta::firmware::Command<Scalar>;

/// Everything the controller remembers between samples (plain data, fixed size).
struct Controller : furuta::firmware::ControllerState<Scalar, kNumStates, kNumSensors> {};

/// The constants of furuta::firmware::Controller<Model, Constants>.
struct Constants {
  static constexpr int kNumSensors = {{NY}};
  static constexpr Scalar kSamplePeriod = {{DT}};
  static constexpr std::int32_t kCountsPerRev[kNumSensors] = { {{COUNTS}} };
  static constexpr Scalar kTorqueLimit = {{UMAX}};
  static constexpr Scalar kK[kNumStates] = { {{K}} };                  ///< LQR gain, u = −K (x − x_ref)
  static constexpr int kMeasuredJoint[kNumSensors] = { {{MEASURED}} };  ///< joint read by each encoder
  static constexpr Scalar kZeroAngle[kNumSensors] = { {{ZERO_ANGLES}} };  ///< joint angle at count 0, rad
  static constexpr Scalar kV[kNumSensors] = { {{V_DIAG}} };             ///< sensor noise variances (σ² + Δ²/12)
  static constexpr Scalar kW = {{W}};                                   ///< actuator noise variance, N²·m²
  static constexpr Scalar kP0 = {{P0}};                                 ///< initial variance
  /// law, gain, a_max, ω_c², 2ζ_cω_c, U_max, U_h, E_d, sgn κ
  static constexpr furuta::firmware::SwingUpTerms<Scalar> kSwingUp{
      {{ASTROM_LAW}}, {{SWING_GAIN}}, {{ACCEL_LIMIT}}, {{CENTER_K}}, {{CENTER_D}}, {{UMAX}},
      {{U_H}}, {{E_D}}, {{PUMP_SIGN}}};
  /// catch angle, catch speed, release angle, smoothing time
  static constexpr furuta::firmware::BasicSupervisorConfig<Scalar> kSupervisor{
      {{CATCH_ANGLE}}, {{CATCH_SPEED}}, {{RELEASE_ANGLE}}, {{SMOOTHING}}};
  static constexpr bool kOffOnLeavingWindow = {{OFF_ON_LEAVING}};
  static constexpr int kDeadBand = {{DEAD_BAND}};
  static constexpr Scalar kMaxSpeed = {{MAX_SPEED}};
  static constexpr bool kHasMotor = {{HAS_MOTOR}};
  static constexpr Scalar kResistance = {{R}}, kKt = {{KT}}, kKe = {{KE}}, kSupply = {{SUPPLY}};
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
