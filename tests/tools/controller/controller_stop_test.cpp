// The operator stop of the exported controller latches on the sample it is seen, whatever else
// that sample brings: a rejected estimate (kBadEstimate, the filter restarted), a bad period,
// a bad input. In every variant: the default controller, the rig's "motor off on leaving the
// window", the thesis's swing-up law and the double pendulum. From that sample on, until
// reset(), every command is mode Off, torque 0, amplifier 2.5 V, with kOperatorStop.
//
// The bad-estimate sample is found as the fault was first reproduced: from reset(), the arm
// counts rise by a quarter turn per sample (the largest step the jump guard accepts; 128 counts
// at 512 per revolution), an arm rate beyond the plausible speed. Each sample is first tried on
// a copy of the controller (plain data; step() is deterministic) without the stop; the stop is
// given on the first sample whose command reports kBadEstimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "furuta_double_fw_controller.hpp"
#include "furuta_single_fw_controller.hpp"
#include "furuta_single_off_controller.hpp"
#include "furuta_single_thesis_controller.hpp"

namespace {

// The interface every exported controller has (namespace NS): Controller, Command, Scalar,
// kNumSensors, kCountsPerRev, reset(), step(), the fault bits.
#define FURUTA_CONTROLLER_API(NS)                                                            \
  struct NS##_api {                                                                          \
    using Controller = NS::Controller;                                                       \
    using Command = NS::Command;                                                             \
    using Scalar = NS::Scalar;                                                               \
    using Mode = NS::Mode;                                                                   \
    static constexpr int kNumSensors = NS::kNumSensors;                                      \
    static std::int32_t counts_per_rev(int j) { return NS::kCountsPerRev[j]; }               \
    static void reset(Controller& c) { NS::reset(c); }                                       \
    static Command step(Controller& c, const std::int32_t* n, Scalar dt, bool stop) {        \
      return NS::step(c, n, dt, stop);                                                       \
    }                                                                                        \
  }

FURUTA_CONTROLLER_API(furuta_single_fw_controller);
FURUTA_CONTROLLER_API(furuta_single_off_controller);
FURUTA_CONTROLLER_API(furuta_single_thesis_controller);
FURUTA_CONTROLLER_API(furuta_double_fw_controller);

constexpr std::uint8_t kOperatorStop = furuta::firmware::kOperatorStop;
constexpr std::uint8_t kBadEstimate = furuta::firmware::kBadEstimate;
constexpr std::uint8_t kBadPeriod = furuta::firmware::kBadPeriod;
constexpr std::uint8_t kBadInput = furuta::firmware::kBadInput;

template <class Api>
void expect_stopped(const typename Api::Command& cmd, const char* what, int k) {
  EXPECT_EQ(cmd.mode, Api::Mode::kOff) << what << ", sample " << k;
  EXPECT_EQ(cmd.torque, typename Api::Scalar(0)) << what << ", sample " << k;
  EXPECT_EQ(cmd.amplifier, typename Api::Scalar(2.5)) << what << ", sample " << k;
  EXPECT_TRUE(cmd.faults & kOperatorStop) << what << ", sample " << k;
}

// What the stop sample also brings besides the rejected estimate.
enum class Extra { kNone, kBadPeriod, kBadInput };

template <class Api>
void stop_on_a_bad_estimate(Extra extra) {
  using S = typename Api::Scalar;
  const S T = S(0.01);
  typename Api::Controller c;
  Api::reset(c);
  std::vector<std::int32_t> counts(Api::kNumSensors, 0);
  const std::int32_t rise = Api::counts_per_rev(0) / 4;  // a quarter turn: accepted, too fast
  int stop_at = -1;
  for (int k = 0; k < 200 && stop_at < 0; ++k) {
    counts[0] += rise;
    typename Api::Controller trial = c;
    const typename Api::Command probe = Api::step(trial, counts.data(), T, false);
    if (probe.faults & kBadEstimate) {
      // The sample with the rejected estimate: now with the stop (and the extra fault).
      std::vector<std::int32_t> n = counts;
      S dt = T;
      if (extra == Extra::kBadPeriod) dt = S(-1);
      if (extra == Extra::kBadInput) n[Api::kNumSensors - 1] += Api::counts_per_rev(Api::kNumSensors - 1);
      const typename Api::Command cmd = Api::step(c, n.data(), dt, true);
      EXPECT_TRUE(cmd.faults & kBadEstimate) << "the sample still rejects the estimate";
      if (extra == Extra::kBadPeriod) { EXPECT_TRUE(cmd.faults & kBadPeriod); }
      if (extra == Extra::kBadInput) { EXPECT_TRUE(cmd.faults & kBadInput); }
      expect_stopped<Api>(cmd, "the stop sample", k);
      stop_at = k;
    } else {
      Api::step(c, counts.data(), T, false);
    }
  }
  ASSERT_GE(stop_at, 0) << "no sample rejected the estimate";
  // Every later sample, whatever it reads (still rising, then at rest), stays off.
  for (int k = 1; k <= 300; ++k) {
    if (k < 20) counts[0] += Api::counts_per_rev(0) / 4;
    expect_stopped<Api>(Api::step(c, counts.data(), T, false), "after the stop", stop_at + k);
  }
  // Only reset() re-arms it.
  Api::reset(c);
  std::vector<std::int32_t> rest(Api::kNumSensors, 0);
  const typename Api::Command again = Api::step(c, rest.data(), T, false);
  EXPECT_EQ(again.mode, Api::Mode::kSwingUp);
  EXPECT_FALSE(again.faults & kOperatorStop);
}

template <class Api>
void all_cases() {
  stop_on_a_bad_estimate<Api>(Extra::kNone);
  stop_on_a_bad_estimate<Api>(Extra::kBadPeriod);
  stop_on_a_bad_estimate<Api>(Extra::kBadInput);
}

TEST(ControllerStopLatch, DefaultController) { all_cases<furuta_single_fw_controller_api>(); }
TEST(ControllerStopLatch, MotorOffOnLeavingTheWindow) { all_cases<furuta_single_off_controller_api>(); }
TEST(ControllerStopLatch, ThesisSwingUpLaw) { all_cases<furuta_single_thesis_controller_api>(); }
TEST(ControllerStopLatch, DoublePendulum) { all_cases<furuta_double_fw_controller_api>(); }

// The reproduction as first seen: without the latch before the estimate's check, the sample
// after the stop was back in swing-up with a torque.
TEST(ControllerStopLatch, TheSampleAfterTheStopIsOff) {
  using Api = furuta_single_fw_controller_api;
  Api::Controller c;
  Api::reset(c);
  std::int32_t counts[2] = {0, 0};
  for (int k = 0; k < 200; ++k) {
    counts[0] += 128;
    Api::Controller trial = c;
    if (Api::step(trial, counts, 0.01f, false).faults & kBadEstimate) {
      Api::step(c, counts, 0.01f, true);
      counts[0] += 128;
      const Api::Command next = Api::step(c, counts, 0.01f, false);
      EXPECT_EQ(next.mode, Api::Mode::kOff);
      EXPECT_EQ(next.torque, 0.0f);
      return;
    }
    Api::step(c, counts, 0.01f, false);
  }
  FAIL() << "no sample rejected the estimate";
}

}  // namespace
