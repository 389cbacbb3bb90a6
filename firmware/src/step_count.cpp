// Instructions per controller step on the target: runs the controller on fixed encoder
// counts in swing-up mode (hanging at rest) and in balance mode (counts walked to upright,
// then held until the supervisor has caught and balances), kSteps steps each, between calls
// of the empty marker functions furuta_fw_count_begin/end. `scripts/firmware.sh icount`
// runs it under QEMU with one instruction per translation block and an execution trace, and
// counts the instructions executed between the markers. Exit status 0 if both scenarios
// ended in the expected mode.
#include <cstdint>

#include FURUTA_FW_CONTROLLER_HEADER

namespace ctl = FURUTA_FW_CONTROLLER_NS;

#ifndef FURUTA_FW_COUNT_STEPS
#define FURUTA_FW_COUNT_STEPS 100
#endif

extern "C" {
__attribute__((noinline)) void furuta_fw_count_begin() { asm volatile(""); }
__attribute__((noinline)) void furuta_fw_count_end() { asm volatile(""); }
volatile float furuta_fw_torque;
ctl::Controller furuta_fw_controller;
}

namespace {

ctl::Command run_step(const std::int32_t* counts) {
  const ctl::Command cmd = ctl::step(furuta_fw_controller, counts, ctl::kSamplePeriod, false);
  furuta_fw_torque = cmd.torque;
  return cmd;
}

}  // namespace

int main() {
  constexpr int kSteps = FURUTA_FW_COUNT_STEPS;
  int status = 0;
  // Swing-up: hanging at rest.
  std::int32_t counts[ctl::kNumSensors] = {};
  ctl::reset(furuta_fw_controller);
  ctl::Command cmd = run_step(counts);
  furuta_fw_count_begin();
  for (int k = 0; k < kSteps; ++k) cmd = run_step(counts);
  furuta_fw_count_end();
  if (cmd.mode != ctl::Mode::kSwingUp) status |= 1;
  // Balance: θ2 = counts·2π/N + π = 0 at counts = −N/2; at most 64 counts a sample.
  ctl::reset(furuta_fw_controller);
  const std::int32_t upright = static_cast<std::int32_t>(-ctl::kCountsPerRev[1] / 2);
  while (counts[1] != upright) {
    counts[1] = counts[1] - 64 < upright ? upright : counts[1] - 64;
    cmd = run_step(counts);
  }
  for (int k = 0; k < 10000 && cmd.mode != ctl::Mode::kBalance; ++k) cmd = run_step(counts);
  furuta_fw_count_begin();
  for (int k = 0; k < kSteps; ++k) cmd = run_step(counts);
  furuta_fw_count_end();
  if (cmd.mode != ctl::Mode::kBalance) status |= 2;
  return status;
}
