// The controller alone on the target, for its footprint: reset() and step() on counts read
// from volatile inputs, the command written to volatile outputs (a stand-in for the encoder
// interface and the amplifier's DAC). The difference between this image and
// baseline.cpp's is what the controller costs in flash and static RAM, with the libm and
// libgcc functions it pulls in.
#include <cstdint>

#include FURUTA_FW_CONTROLLER_HEADER

namespace ctl = FURUTA_FW_CONTROLLER_NS;

extern "C" {
volatile std::int32_t furuta_fw_counts[ctl::kNumSensors];
volatile float furuta_fw_command[3];
volatile std::uint32_t furuta_fw_status;
ctl::Controller furuta_fw_controller;  // the controller's state, in .bss
}

int main() {
  ctl::reset(furuta_fw_controller);
  for (int k = 0; k < 100; ++k) {
    std::int32_t counts[ctl::kNumSensors];
    for (int j = 0; j < ctl::kNumSensors; ++j) counts[j] = furuta_fw_counts[j];
    const ctl::Command cmd = ctl::step(furuta_fw_controller, counts, ctl::kSamplePeriod, false);
    furuta_fw_command[0] = cmd.torque;
    furuta_fw_command[1] = cmd.voltage;
    furuta_fw_command[2] = cmd.amplifier;
    furuta_fw_status = static_cast<std::uint32_t>(cmd.mode) | std::uint32_t{cmd.faults} << 8;
  }
  return 0;
}
