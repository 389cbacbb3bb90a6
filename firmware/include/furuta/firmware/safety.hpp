// The rig's safety around the controller: encoder counts to angles with a dead band and a
// guard against impossible jumps (modular count differences, a 64-bit accumulated count), the sample-period guard, the operator stop latch, the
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
  kBadInput = 8,       ///< counts jumped by more than a quarter turn in one sample: ignored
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

/// The signed step from the counter reading `before` to `now` of a wrapping two's-complement
/// counter of Signed's width: (now − before) mod 2^w computed in Unsigned (defined wrap-around)
/// and read back as the representative in [−2^(w−1), 2^(w−1)) (w = bits of Signed): a counter that
/// wraps from the largest to the smallest reading moves by +1, and no operation overflows for
/// any pair of readings. Signed/Unsigned: a signed integer type and its unsigned counterpart
/// (std::int32_t/std::uint32_t for the encoders; sizes fixed, so the same arithmetic on a
/// host with 64-bit long and on the Cortex-M4 with 32-bit long).
template <class Signed, class Unsigned>
constexpr Signed count_difference(Signed now, Signed before) noexcept {
  static_assert(sizeof(Signed) == sizeof(Unsigned), "a signed type and its unsigned counterpart");
  static_assert(Signed(-1) < Signed(0) && Unsigned(0) < Unsigned(-1), "signed, then unsigned");
  const Unsigned d = static_cast<Unsigned>(static_cast<Unsigned>(now) - static_cast<Unsigned>(before));
  const Unsigned half = static_cast<Unsigned>(Unsigned(1) << (8 * sizeof(Unsigned) - 1));  // 2^(w−1)
  // d < 2^(w−1): d itself; else d − 2^w = (d − 2^(w−1)) − 2^(w−1), both terms representable.
  if (d < half) return static_cast<Signed>(d);
  const Signed high = static_cast<Signed>(static_cast<Unsigned>(d - half));  // in [0, 2^(w−1))
  const Signed min = static_cast<Signed>(-static_cast<Signed>(half - 1) - 1);  // −2^(w−1)
  return static_cast<Signed>(high + min);
}

/// The largest accumulated count kept (±2^62): the position saturates there instead of
/// overflowing (some 10^10 samples of a quarter turn at the largest counts_per_rev).
inline constexpr std::int64_t kMaxPosition = std::int64_t(1) << 62;

/// Counts (ny) → angles y (ny). Each encoder's step d_j = count_difference(counts_j,
/// last_counts_j) (modular, so a hardware counter wrapping at ±2^31 is a small step); a step of
/// more than N_j/4 counts in one sample is impossible: the reading is ignored (last_counts and
/// the position held, kBadInput). Otherwise position_j += d_j (64 bits, saturated at
/// ±kMaxPosition) and last_counts_j = counts_j. y_j = n_j 2π/N_j + zero_j with n_j = position_j,
/// or 0 when the encoder did not move (d_j = 0 or held) and |position_j| < dead band.
/// From reset() (counts 0, position 0) and while the counter does not wrap, position_j equals
/// the reading itself. N_j = C::kCountsPerRev[j] in [1, 2^30] (checked at export).
template <class C, class S>
void read_encoders(const std::int32_t* counts, std::int32_t* last_counts, std::int64_t* position,
                   S* y, std::uint8_t& faults) noexcept {
  for (int j = 0; j < C::kNumSensors; ++j) {
    const std::int32_t quarter = static_cast<std::int32_t>(C::kCountsPerRev[j] / 4);
    std::int32_t d = count_difference<std::int32_t, std::uint32_t>(counts[j], last_counts[j]);
    if (d > quarter || d < -quarter) {
      d = 0, faults |= kBadInput;
    } else {
      last_counts[j] = counts[j];
      const std::int64_t next = position[j] + d;  // |position| ≤ 2^62, |d| ≤ 2^31: no overflow
      position[j] = next > kMaxPosition ? kMaxPosition : next < -kMaxPosition ? -kMaxPosition : next;
    }
    const std::int64_t p = position[j];
    const std::int64_t n = (d == 0 && p < C::kDeadBand && -p < C::kDeadBand) ? 0 : p;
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
