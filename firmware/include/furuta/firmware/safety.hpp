// The rig's safety around the controller: encoder counts to angles with a dead band and a
// guard against impossible jumps, the sample-period guard, the operator stop latch, the
// plausibility of an estimate, angle wrapping. Dependency-free C++17 (<cmath>, <cstdint>).
//
// Constants C: C::kNumSensors (ny), C::kCountsPerRev[ny] (N_j), C::kZeroAngle[ny] (rad at
// count 0), C::kDeadBand (counts), C::kSamplePeriod (T, s), C::kMaxSpeed (rad/s).
#ifndef FURUTA_FIRMWARE_SAFETY_HPP_
#define FURUTA_FIRMWARE_SAFETY_HPP_

#include <cmath>
#include <cstdint>

#include "conventions.hpp"

namespace furuta {
namespace firmware {

/// Fault bits of a command.
enum Fault : std::uint8_t {
  kNoFault = 0,
  kOperatorStop = 1,   ///< stop requested: motor off until reset()
  kLeftWindow = 2,     ///< the pendulum left the balance window (motor off if so configured)
  kBadEstimate = 4,    ///< non-finite or too fast estimate: filter restarted this sample
  kBadInput = 8,       ///< counts jumped by more than a quarter turn in one sample: held
  kBadPeriod = 16,     ///< dt not in (0, 10 T]: the nominal period was used
};

/// a wrapped to (−π, π].
template <class S>
S wrap(S a) noexcept {
  a = std::fmod(a + kPi<S>, 2 * kPi<S>);
  if (a <= 0) a += 2 * kPi<S>;
  return a - kPi<S>;
}

/// dt if in (0, 10 T], else T with kBadPeriod set in faults.
template <class C, class S>
S guard_period(S dt, std::uint8_t& faults) noexcept {
  if (!(dt > 0 && dt <= 10 * C::kSamplePeriod)) dt = C::kSamplePeriod, faults |= kBadPeriod;
  return dt;
}

/// Counts (ny) → angles y (ny): y_j = n_j 2π/N_j + zero_j. A jump of more than N_j/4 from
/// last_counts holds the last value (kBadInput); unchanged counts with |n| < dead band read
/// as 0. last_counts is updated.
template <class C, class S>
void read_encoders(const std::int32_t* counts, std::int32_t* last_counts, S* y,
                   std::uint8_t& faults) noexcept {
  for (int j = 0; j < C::kNumSensors; ++j) {
    std::int32_t raw = counts[j];
    const long jump = static_cast<long>(raw) - static_cast<long>(last_counts[j]);
    if (jump > C::kCountsPerRev[j] / 4 || -jump > C::kCountsPerRev[j] / 4) raw = last_counts[j], faults |= kBadInput;
    const bool still = raw == last_counts[j];
    last_counts[j] = raw;
    const std::int32_t n = (still && raw < C::kDeadBand && -raw < C::kDeadBand) ? 0 : raw;
    y[j] = S(n) * (2 * kPi<S> / S(C::kCountsPerRev[j])) + C::kZeroAngle[j];
  }
}

/// The operator stop latch: a stop request sets kOperatorStop in latched, which only a reset
/// clears; true while latched (the motor stays off).
inline bool latch_stop(bool operator_stop, std::uint8_t& latched) noexcept {
  if (operator_stop) latched |= kOperatorStop;
  return (latched & kOperatorStop) != 0;
}

/// Every entry finite and every joint rate within ±kMaxSpeed (x of NX entries).
template <class C, int NX, class S>
bool plausible_state(const S* x) noexcept {
  for (int i = 0; i < NX; ++i)
    if (!std::isfinite(x[i])) return false;
  for (int k = 0; k < NX / 2; ++k)
    if (std::fabs(x[rate_index(k)]) > C::kMaxSpeed) return false;
  return true;
}

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_SAFETY_HPP_
