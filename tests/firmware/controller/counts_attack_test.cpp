// The header-only controller (furuta/firmware/controller.hpp, safety.hpp) on hostile inputs:
// counts anywhere in int32 (jumps of ±2^31, INT32_MIN / INT32_MAX, −1 → INT32_MAX), a
// hardware counter wrapping INT32_MAX → INT32_MIN while the pendulum turns slowly, periods
// 0, negative, NaN, ±inf, 1e9, the operator stop toggling, and 10^6 random samples, on the
// double exports (default constants, window off) and the float export on the float model. Every
// command must be finite with |torque| ≤ U_max, |voltage| ≤ V_supply, amplifier in [0, 5] V;
// the stop latched on the sample it is seen; Fault left only through reset() (or to Off by
// the stop). This file is also built with -fsanitize=undefined -fno-sanitize-recover (the
// test firmware_counts_attack_ubsan_test), so any undefined arithmetic on the counts fails it.
#include "furuta/firmware/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>

#include "furuta_single.hpp"
#include "fw_float_model.hpp"
#include "fw_unit_double_controller.hpp"
#include "fw_unit_float_controller.hpp"
#include "fw_unit_off_controller.hpp"

namespace {

namespace fw = furuta::firmware;
using Default = fw::Controller<furuta_single::Model, fw_unit_double_controller::Constants>;
using WindowOff = fw::Controller<furuta_single::Model, fw_unit_off_controller::Constants>;

constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();

// ---- The count difference with the Cortex-M4's type sizes (long is 32 bits there; the
// helper is instantiated with the fixed-width 32-bit types only, as on the target).
static_assert(sizeof(std::int32_t) == 4 && sizeof(std::uint32_t) == 4, "32-bit counters");
static_assert(std::is_same_v<decltype(fw::count_difference<std::int32_t, std::uint32_t>(0, 0)),
                             std::int32_t>,
              "the difference of two 32-bit readings is a 32-bit step");
// Evaluated by the compiler: constant evaluation rejects any overflow.
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(kMin, kMax) == 1, "wrap up");
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(kMax, kMin) == -1, "wrap down");
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(kMax, -1) == kMin, "-1 -> MAX");
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(0, kMin) == kMin, "2^31 apart");
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(kMin, 0) == kMin, "2^31 apart");
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(kMax, 0) == kMax, "largest step");
static_assert(fw::count_difference<std::int32_t, std::uint32_t>(-5, 7) == -12, "plain");

// The exported constants and the controller's state hold counts in fixed-width types only, so
// the arithmetic on them is the same with the host's 64-bit long as with the Cortex-M4's
// 32-bit long (int is 32 bits on both; no `long` anywhere in the counts' path).
template <class T>
using Element = std::remove_cv_t<std::remove_extent_t<T>>;
static_assert(std::is_same_v<Element<decltype(fw_unit_double_controller::Constants::kCountsPerRev)>,
                             std::int32_t>, "counts per revolution: int32");
static_assert(std::is_same_v<Element<decltype(fw_unit_float_controller::Constants::kCountsPerRev)>,
                             std::int32_t>, "counts per revolution: int32");
static_assert(std::is_same_v<Element<decltype(fw::ControllerState<float, 4, 2>::last_counts)>,
                             std::int32_t>, "the last reading: int32");
static_assert(std::is_same_v<Element<decltype(fw::ControllerState<float, 4, 2>::position)>,
                             std::int64_t>, "the accumulated count: int64");
static_assert(sizeof(int) == 4, "int is 32 bits here as on the Cortex-M4");
static_assert(fw_unit_double_controller::Constants::kDeadBand <= (1 << 30) &&
                  fw_unit_double_controller::Constants::kCountsPerRev[0] <= (1 << 30) &&
                  fw_unit_double_controller::Constants::kCountsPerRev[1] <= (1 << 30),
              "the export's ranges (N, dead band ≤ 2^30)");
// The largest accumulated count plus the largest step fits the 64-bit position: no overflow.
static_assert(fw::kMaxPosition <= std::numeric_limits<std::int64_t>::max() - (std::int64_t(1) << 31),
              "saturated position + one step");

// The reference: the same difference in 64-bit arithmetic, reduced mod 2^32 into [−2^31, 2^31).
std::int64_t reference_difference(std::int32_t now, std::int32_t before) {
  std::int64_t d = (static_cast<std::int64_t>(now) - before) % (std::int64_t(1) << 32);
  if (d >= (std::int64_t(1) << 31)) d -= std::int64_t(1) << 32;
  if (d < -(std::int64_t(1) << 31)) d += std::int64_t(1) << 32;
  return d;
}

TEST(FirmwareCounts, DifferenceWithThirtyTwoBitTypesMatchesTheModularReference) {
  const std::int32_t edge[] = {kMin, kMin + 1, -2, -1, 0, 1, 2, kMax - 1, kMax, 1 << 30, -(1 << 30)};
  for (std::int32_t a : edge)
    for (std::int32_t b : edge)
      EXPECT_EQ((fw::count_difference<std::int32_t, std::uint32_t>(a, b)), reference_difference(a, b))
          << a << " - " << b;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> any(kMin, kMax);
  for (int k = 0; k < 100000; ++k) {
    const std::int32_t a = any(rng), b = any(rng);
    ASSERT_EQ((fw::count_difference<std::int32_t, std::uint32_t>(a, b)), reference_difference(a, b));
  }
  // The same helper on 16-bit types: the wrap logic does not depend on the width.
  EXPECT_EQ((fw::count_difference<std::int16_t, std::uint16_t>(-32768, 32767)), 1);
  EXPECT_EQ((fw::count_difference<std::int16_t, std::uint16_t>(32767, -1)), -32768);
}

// ---- read_encoders: jump guard and position across wraps. The constants read_encoders reads
// (safety.hpp), no more: Clang warns of unused ones.
struct Rig {
  static constexpr int kNumSensors = 2;
  static constexpr std::int32_t kCountsPerRev[2] = {4096, 1 << 30};
  static constexpr double kZeroAngle[2] = {0.0, M_PI};
  static constexpr int kDeadBand = 2;
};

TEST(FirmwareCounts, JumpGuardRejectsEveryJumpBeyondAQuarterTurn) {
  // From −1 to INT32_MAX (a difference of 2^31, negative in 32 bits), from 0 to ±2^31, from
  // INT32_MIN to INT32_MAX and back: all rejected on both encoders, even at N = 2^30.
  const std::int32_t pairs[][2] = {{-1, kMax}, {0, kMin}, {kMin, 0}, {kMax, -1}, {1, kMin + 1},
                                   {0, (1 << 28) + 1}, {0, -(1 << 28) - 1}};
  for (const auto& p : pairs) {
    std::int32_t last[2] = {p[0], p[0]};
    std::int64_t position[2] = {5, -5};
    const std::int32_t now[2] = {p[1], p[1]};
    double y[2];
    std::uint8_t faults = 0;
    fw::read_encoders<Rig>(now, last, position, y, faults);
    EXPECT_EQ(faults, fw::kBadInput) << p[0] << " -> " << p[1];
    EXPECT_EQ(last[0], p[0]);
    EXPECT_EQ(position[0], 5);
    EXPECT_EQ(position[1], -5);
  }
  // INT32_MIN → INT32_MAX and INT32_MAX → INT32_MIN + 2 are a wrapping counter's steps of −1
  // and +3: accepted.
  {
    std::int32_t last[2] = {kMin, kMax};
    std::int64_t position[2] = {5, -5};
    const std::int32_t now[2] = {kMax, kMin + 2};
    double y[2];
    std::uint8_t faults = 0;
    fw::read_encoders<Rig>(now, last, position, y, faults);
    EXPECT_EQ(faults, 0);
    EXPECT_EQ(position[0], 4);
    EXPECT_EQ(position[1], -2);
    EXPECT_EQ(last[0], kMax);
    EXPECT_EQ(last[1], kMin + 2);
  }
  // 2^28 = N/4 at N = 2^30 on the second encoder and 1024 = N/4 on the first: accepted.
  std::int32_t last[2] = {0, 0};
  std::int64_t position[2] = {0, 0};
  const std::int32_t quarter[2] = {1024, 1 << 28};
  double y[2];
  std::uint8_t faults = 0;
  fw::read_encoders<Rig>(quarter, last, position, y, faults);
  EXPECT_EQ(faults, 0);
  EXPECT_EQ(position[0], 1024);
  EXPECT_EQ(position[1], 1 << 28);
  EXPECT_NEAR(y[0], M_PI / 2, 1e-15);
  EXPECT_NEAR(y[1], M_PI + M_PI / 2, 1e-15);
}

TEST(FirmwareCounts, PositionContinuesAcrossCounterWraps) {
  // The counter turns on through INT32_MAX → INT32_MIN twice (2^33 counts, 1000 a sample;
  // the reading is the true count mod 2^32): never a bad input, the position is the true count.
  std::int32_t last[2] = {0, 0};
  std::int64_t position[2] = {0, 0};
  std::uint32_t reading = 0;
  std::int64_t truth = 0;
  int wraps = 0;
  for (std::int64_t k = 0; truth < (std::int64_t(1) << 33); ++k) {
    const std::int32_t before = static_cast<std::int32_t>(reading);
    reading += 1000u;
    truth += 1000;
    std::int32_t now[2];
    std::memcpy(&now[0], &reading, sizeof reading);  // the bits of a 32-bit hardware counter
    if (now[0] < before) ++wraps;
    now[1] = 0;
    double y[2];
    std::uint8_t faults = 0;
    fw::read_encoders<Rig>(now, last, position, y, faults);
    ASSERT_EQ(faults, 0) << k;
    ASSERT_EQ(position[0], truth) << k;
  }
  EXPECT_EQ(wraps, 2);
  // And backwards through INT32_MIN → INT32_MAX.
  for (int k = 0; k < 3000; ++k) {
    std::int32_t now[2] = {0, 0};
    now[0] = fw::count_difference<std::int32_t, std::uint32_t>(last[0], 997);  // last − 997 mod 2^32
    double y[2];
    std::uint8_t faults = 0;
    fw::read_encoders<Rig>(now, last, position, y, faults);
    ASSERT_EQ(faults, 0);
  }
  EXPECT_EQ(position[0], truth - 3000 * 997);
}

// ---- The whole controller.
template <class Ctl>
struct Checker {
  using S = typename Ctl::S;
  using C = typename Ctl::Constants;
  bool stop_latched = false;
  bool in_fault = false;
  void on_reset() { stop_latched = false, in_fault = false; }
  void check(const typename Ctl::Command& cmd, bool stop, long k) {
    ASSERT_TRUE(std::isfinite(cmd.torque)) << k;
    ASSERT_TRUE(std::isfinite(cmd.voltage)) << k;
    ASSERT_TRUE(std::isfinite(cmd.amplifier)) << k;
    ASSERT_LE(std::fabs(cmd.torque), C::kTorqueLimit) << k;
    ASSERT_LE(std::fabs(cmd.voltage), C::kSupply) << k;
    ASSERT_GE(cmd.amplifier, S(0)) << k;
    ASSERT_LE(cmd.amplifier, S(5)) << k;
    if (stop) stop_latched = true;
    if (stop_latched) {
      ASSERT_EQ(cmd.mode, fw::Mode::kOff) << k;
      ASSERT_EQ(cmd.torque, S(0)) << k;
      ASSERT_EQ(cmd.amplifier, S(2.5)) << k;
      ASSERT_TRUE(cmd.faults & fw::kOperatorStop) << k;
    } else {
      ASSERT_FALSE(cmd.faults & fw::kOperatorStop) << k;
    }
    if (in_fault && !stop_latched) {
      ASSERT_EQ(cmd.mode, fw::Mode::kFault) << k;
    }
    if (cmd.mode == fw::Mode::kFault) in_fault = true;
    if (cmd.mode == fw::Mode::kOff || cmd.mode == fw::Mode::kFault) {
      ASSERT_EQ(cmd.torque, S(0)) << k;
    }
  }
};

// The controller's Constants type, for the checker.
template <class M, class C>
struct Named : fw::Controller<M, C> {
  using Constants = C;
};
using DefaultN = Named<furuta_single::Model, fw_unit_double_controller::Constants>;
using WindowOffN = Named<furuta_single::Model, fw_unit_off_controller::Constants>;
// The float export on the float model (the Cortex-M4F's single precision).
using FloatN = Named<fw_float_model::Model, fw_unit_float_controller::Constants>;

template <class Ctl>
void run_edge_cases() {
  using S = typename Ctl::S;
  typename Ctl::State c{};
  Ctl::reset(c);
  Checker<Ctl> check;
  long k = 0;
  const std::int32_t values[] = {kMin, kMax, -1, 0, 1, kMin + 1, kMax - 1, 1 << 30, -(1 << 30)};
  const S periods[] = {S(0.01), S(0), S(-0.01), std::numeric_limits<S>::quiet_NaN(),
                       std::numeric_limits<S>::infinity(), -std::numeric_limits<S>::infinity(),
                       S(1e9), S(1e-30)};
  for (std::int32_t a : values)
    for (std::int32_t b : values)
      for (S dt : periods) {
        const std::int32_t counts[2] = {a, b};
        check.check(Ctl::step(c, counts, dt, false), false, k++);
        if (::testing::Test::HasFatalFailure()) return;
      }
  // −1 → INT32_MAX and ±2^31 jumps from a settled reading: rejected as inputs.
  Ctl::reset(c), check.on_reset();
  const std::int32_t minus_one[2] = {-1, -1};
  Ctl::step(c, minus_one, S(0.01), false);
  const std::int32_t glitch[2] = {kMax, kMax};
  EXPECT_TRUE(Ctl::step(c, glitch, S(0.01), false).faults & fw::kBadInput);
  EXPECT_EQ(c.last_counts[0], -1);
  Ctl::reset(c);
  const std::int32_t zero[2] = {0, 0}, far_down[2] = {kMin, kMin}, far_up[2] = {kMax, 1 << 30};
  Ctl::step(c, zero, S(0.01), false);
  EXPECT_TRUE(Ctl::step(c, far_down, S(0.01), false).faults & fw::kBadInput);  // −2^31
  EXPECT_TRUE(Ctl::step(c, far_up, S(0.01), false).faults & fw::kBadInput);    // 2^31 − 1, 2^30
  EXPECT_EQ(c.position[0], 0);
  EXPECT_EQ(c.position[1], 0);
  // The stop given first on a sample whose estimate is rejected (the arm counts rising a
  // quarter turn a sample, too fast to be plausible; each sample tried on a copy first).
  Ctl::reset(c), check.on_reset();
  {
    std::int32_t rising[2] = {0, 0};
    bool stopped = false;
    for (int j = 0; j < 200 && !stopped; ++j) {
      rising[0] += static_cast<std::int32_t>(Ctl::Constants::kCountsPerRev[0] / 4);
      typename Ctl::State trial = c;
      stopped = (Ctl::step(trial, rising, S(0.01), false).faults & fw::kBadEstimate) != 0;
      const auto cmd = Ctl::step(c, rising, S(0.01), stopped);
      check.check(cmd, stopped, k++);
      if (::testing::Test::HasFatalFailure()) return;
      if (stopped) {
        EXPECT_TRUE(cmd.faults & fw::kBadEstimate);
      }
    }
    ASSERT_TRUE(stopped) << "no sample rejected the estimate";
    for (int j = 0; j < 20; ++j) {
      rising[0] += 7;
      check.check(Ctl::step(c, rising, S(0.01), false), false, k++);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  Ctl::reset(c), check.on_reset();
  // The stop toggling: latched on the first sample with it, whatever follows.
  for (int j = 0; j < 50; ++j) {
    const bool stop = j == 7 || (j > 20 && j % 3 == 0);
    const std::int32_t counts[2] = {j % 2 ? kMax : kMin, j};
    check.check(Ctl::step(c, counts, j % 4 ? S(0.01) : std::numeric_limits<S>::quiet_NaN(), stop), stop, k++);
    if (::testing::Test::HasFatalFailure()) return;
  }
  ASSERT_TRUE(check.stop_latched);
  Ctl::reset(c), check.on_reset();
  const std::int32_t rest[2] = {0, 0};
  EXPECT_EQ(Ctl::step(c, rest, S(0.01), false).mode, fw::Mode::kSwingUp);
}

TEST(FirmwareCounts, EdgeCountsAndPeriodsDefault) { run_edge_cases<DefaultN>(); }
TEST(FirmwareCounts, EdgeCountsAndPeriodsWindowOff) { run_edge_cases<WindowOffN>(); }
TEST(FirmwareCounts, EdgeCountsAndPeriodsFloat) { run_edge_cases<FloatN>(); }

TEST(FirmwareCounts, CounterWrapWhileThePendulumTurnsSlowly) {
  // The pendulum's counter read INT32_MAX − 300 at reset (its origin); the pendulum turns
  // slowly (+3 counts a sample, 3.7 rad/s at 512 counts) through INT32_MAX → INT32_MIN: no
  // sample is a bad input, the accumulated count continues (3 k), and the controller does
  // exactly what a controller whose counter read 0 at reset does on the same motion (the
  // wrap is invisible: the same estimate and command, bit for bit).
  using S = typename DefaultN::S;
  DefaultN::State c{}, reference{};
  DefaultN::reset(c);
  DefaultN::reset(reference);
  const std::uint32_t origin = static_cast<std::uint32_t>(kMax) - 300u;
  std::memcpy(&c.last_counts[1], &origin, sizeof origin);
  Checker<DefaultN> check;
  int wrapped = -1;
  for (int k = 1; k <= 400; ++k) {
    const std::uint32_t reading = origin + 3u * static_cast<std::uint32_t>(k);
    std::int32_t counts[2] = {0, 0};
    std::memcpy(&counts[1], &reading, sizeof reading);
    if (counts[1] < 0 && wrapped < 0) wrapped = k;
    const auto cmd = DefaultN::step(c, counts, S(0.01), false);
    const std::int32_t plain[2] = {0, 3 * k};
    const auto expected = DefaultN::step(reference, plain, S(0.01), false);
    check.check(cmd, false, k);
    ASSERT_FALSE(cmd.faults & fw::kBadInput) << k;
    ASSERT_EQ(c.position[1], 3 * k) << k;
    ASSERT_EQ(cmd.mode, expected.mode) << k;
    ASSERT_EQ(cmd.torque, expected.torque) << k;
    ASSERT_EQ(cmd.faults, expected.faults) << k;
    for (int i = 0; i < 4; ++i) ASSERT_EQ(c.x_hat[i], reference.x_hat[i]) << k;
  }
  ASSERT_GT(wrapped, 0);
  ASSERT_LT(wrapped, 400);
}

template <class Ctl>
void run_random(long samples, std::uint32_t seed) {
  using S = typename Ctl::S;
  typename Ctl::State c{};
  Ctl::reset(c);
  Checker<Ctl> check;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::int32_t> any(kMin, kMax);
  std::uniform_int_distribution<int> small(-128, 128), pick(0, 999);  // up to N/4 at 512 counts
  std::uniform_real_distribution<double> period(-0.05, 0.2);
  std::int32_t counts[2] = {0, 0};
  for (long k = 0; k < samples; ++k) {
    const int p = pick(rng);
    for (std::int32_t& n : counts) {
      if (p < 20) n = any(rng);                                   // garbage
      else if (p < 25) n = n < 0 ? kMax : kMin;                   // rail to rail
      else n = fw::count_difference<std::int32_t, std::uint32_t>(n, small(rng));  // n + step, wrapping
    }
    S dt = S(0.01);
    const int q = pick(rng);
    if (q < 10) dt = std::numeric_limits<S>::quiet_NaN();
    else if (q < 20) dt = (q % 2 ? 1 : -1) * std::numeric_limits<S>::infinity();
    else if (q < 30) dt = S(1e9);
    else if (q < 40) dt = S(0);
    else if (q < 200) dt = static_cast<S>(period(rng));
    bool stop = pick(rng) == 0 && pick(rng) < 100;  // 1e-4 a sample
    if (!stop && pick(rng) < 2) {  // 2e-3 a sample: a stop if the sample rejects its estimate
      typename Ctl::State trial = c;
      stop = (Ctl::step(trial, counts, dt, false).faults & fw::kBadEstimate) != 0;
    }
    check.check(Ctl::step(c, counts, dt, stop), stop, k);
    if (::testing::Test::HasFatalFailure()) return;
    if (pick(rng) == 1 && pick(rng) < 50) Ctl::reset(c), check.on_reset(), counts[0] = counts[1] = 0;
  }
}

TEST(FirmwareCounts, RandomSamplesDefault) { run_random<DefaultN>(1000000, 1); }
TEST(FirmwareCounts, RandomSamplesWindowOff) { run_random<WindowOffN>(200000, 2); }
TEST(FirmwareCounts, RandomSamplesFloat) { run_random<FloatN>(200000, 3); }

}  // namespace
