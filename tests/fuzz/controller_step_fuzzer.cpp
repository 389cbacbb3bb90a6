// libFuzzer target: the exported controller's step() (firmware/include/furuta/firmware/
// controller.hpp) on any sequence of samples, for three exports of examples/furuta_single.yaml:
// double with the default constants, double with "motor off on leaving the window", and float
// on the float model. The input bytes decode as
//   byte 0: which controller (mod 3);
//   then 10 bytes a sample: counts[0], counts[1] (int32, little-endian), a period byte, a flag
//   byte. Flags: bit 0 the operator stop; bit 1 reset() before the sample; bits 2-3 how the
//   counts are read: 0 the raw int32 values, 1 the last counts plus the low byte as a signed
//   step (a turning encoder), 2 the last counts plus the low 16 bits as a step (wrapping at
//   ±2^31, the hardware counter), 3 INT32_MIN / INT32_MAX by the sign of the raw value.
//   Period byte: < 128 the nominal T; else one of 0, −T, NaN, ±inf, 1e9, 1e−30, a subnormal,
//   10 T, 10 T·(1 + ε), −0, T/1000, or the raw count bits read as a float.
// Invariants on every command (a violation traps): torque, voltage and amplifier finite,
// |torque| ≤ U_max, |voltage| ≤ V_supply, amplifier in [0, 5] V; Off and Fault give torque 0;
// the operator stop is latched on the sample it is seen (Off, torque 0, amplifier 2.5 V,
// kOperatorStop) until reset(), and kOperatorStop never shows without a stop; a Fault is left
// only through reset() (or for Off by the stop).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "furuta/firmware/controller.hpp"
#include "furuta_single.hpp"
#include "fw_float_model.hpp"
#include "fw_unit_double_controller.hpp"
#include "fw_unit_float_controller.hpp"
#include "fw_unit_off_controller.hpp"

namespace {

namespace fw = furuta::firmware;

#define FURUTA_FUZZ_CHECK(cond) \
  do {                          \
    if (!(cond)) __builtin_trap(); \
  } while (0)

constexpr std::size_t kSampleBytes = 10;

std::int32_t read_i32(const std::uint8_t* p) {
  const std::uint32_t u = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
                          std::uint32_t(p[3]) << 24;
  std::int32_t v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

template <class M, class C>
void run(const std::uint8_t* data, std::size_t size) {
  using Ctl = fw::Controller<M, C>;
  using S = typename Ctl::S;
  static_assert(Ctl::NY == 2, "the single pendulum's two encoders");
  typename Ctl::State c{};
  Ctl::reset(c);
  bool stop_latched = false, in_fault = false;
  for (std::size_t at = 0; at + kSampleBytes <= size; at += kSampleBytes) {
    const std::uint8_t* s = data + at;
    const std::int32_t raw[2] = {read_i32(s), read_i32(s + 4)};
    const std::uint8_t period = s[8], flags = s[9];
    const bool stop = flags & 1;
    if (flags & 2) Ctl::reset(c), stop_latched = false, in_fault = false;
    std::int32_t counts[2];
    for (int j = 0; j < 2; ++j) {
      switch ((flags >> 2) & 3) {
        case 0: counts[j] = raw[j]; break;
        case 1:
          counts[j] = fw::count_difference<std::int32_t, std::uint32_t>(
              c.last_counts[j], static_cast<std::int32_t>(-static_cast<std::int8_t>(raw[j] & 0xff)));
          break;
        case 2:
          counts[j] = fw::count_difference<std::int32_t, std::uint32_t>(
              c.last_counts[j], static_cast<std::int32_t>(-static_cast<std::int16_t>(raw[j] & 0xffff)));
          break;
        default:
          counts[j] = raw[j] < 0 ? std::numeric_limits<std::int32_t>::min()
                                 : std::numeric_limits<std::int32_t>::max();
      }
    }
    const S T = static_cast<S>(C::kSamplePeriod);
    S dt = T;
    if (period >= 128) {
      const S table[] = {S(0), -T, std::numeric_limits<S>::quiet_NaN(),
                         std::numeric_limits<S>::infinity(), -std::numeric_limits<S>::infinity(),
                         S(1e9), S(1e-30), std::numeric_limits<S>::denorm_min(), 10 * T,
                         10 * T * (1 + std::numeric_limits<S>::epsilon()), -S(0), T / 1000};
      constexpr unsigned n = sizeof table / sizeof table[0];
      const unsigned k = period - 128u;
      if (k < n) {
        dt = table[k];
      } else {
        float f;
        std::memcpy(&f, s, sizeof f);
        dt = static_cast<S>(f);
      }
    }
    const typename Ctl::Command cmd = Ctl::step(c, counts, dt, stop);
    FURUTA_FUZZ_CHECK(std::isfinite(cmd.torque) && std::isfinite(cmd.voltage) && std::isfinite(cmd.amplifier));
    FURUTA_FUZZ_CHECK(std::fabs(cmd.torque) <= C::kTorqueLimit);
    FURUTA_FUZZ_CHECK(std::fabs(cmd.voltage) <= C::kSupply);
    FURUTA_FUZZ_CHECK(cmd.amplifier >= S(0) && cmd.amplifier <= S(5));
    if (stop) stop_latched = true;
    if (stop_latched) {
      FURUTA_FUZZ_CHECK(cmd.mode == fw::Mode::kOff && cmd.torque == S(0) && cmd.amplifier == S(2.5));
      FURUTA_FUZZ_CHECK((cmd.faults & fw::kOperatorStop) != 0);
    } else {
      FURUTA_FUZZ_CHECK((cmd.faults & fw::kOperatorStop) == 0);
      if (in_fault) FURUTA_FUZZ_CHECK(cmd.mode == fw::Mode::kFault);
    }
    if (cmd.mode == fw::Mode::kFault) in_fault = true;
    if (cmd.mode == fw::Mode::kOff || cmd.mode == fw::Mode::kFault) FURUTA_FUZZ_CHECK(cmd.torque == S(0));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  switch (data[0] % 3) {
    case 0: run<furuta_single::Model, fw_unit_double_controller::Constants>(data + 1, size - 1); break;
    case 1: run<furuta_single::Model, fw_unit_off_controller::Constants>(data + 1, size - 1); break;
    default: run<fw_float_model::Model, fw_unit_float_controller::Constants>(data + 1, size - 1); break;
  }
  return 0;
}
