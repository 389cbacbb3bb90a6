// Runs the exported float controller (the firmware's, built for the host) for a number of
// samples on fixed encoder counts, for counting instructions per step with callgrind
// (scripts/controller_callgrind.sh: the difference between N and 2N steps, divided by N):
//   furuta_controller_steps balance|swingup N
// swingup  the pendulum hanging at rest (counts 0, 0): the swing-up law stays active;
// balance  the counts walk from hanging to upright (θ2 = 0, at most 64 counts a sample, below
//          the controller's jump guard), then stay there: the supervisor catches (|θ2| below
//          the catch angle, speeds below the catch speed) and balances; the N steps counted
//          start only once it is in Balance mode.
// Exit status 0 if the controller is in the expected mode at the end.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "furuta_single_controller.hpp"

namespace ctl = furuta_single_controller;

namespace {

volatile float sink;  // keeps the commands alive

ctl::Command run_step(ctl::Controller& c, const std::int32_t* counts) {
  const ctl::Command cmd = ctl::step(c, counts, ctl::kSamplePeriod, false);
  sink = cmd.torque;
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "balance") != 0 && std::strcmp(argv[1], "swingup") != 0)) {
    std::fprintf(stderr, "usage: furuta_controller_steps balance|swingup N\n");
    return 2;
  }
  const bool balance = std::strcmp(argv[1], "balance") == 0;
  const long n = std::atol(argv[2]);
  ctl::Controller c;
  ctl::reset(c);
  std::int32_t counts[ctl::kNumSensors] = {0, 0};
  ctl::Command cmd{};
  if (balance) {
    // Upright: θ2 = counts·2π/N + π = 0 at counts = −N/2.
    const std::int32_t upright = static_cast<std::int32_t>(-ctl::kCountsPerRev[1] / 2);
    while (counts[1] != upright) {
      counts[1] = counts[1] - 64 < upright ? upright : counts[1] - 64;
      cmd = run_step(c, counts);
    }
    long warm = 0;
    while (cmd.mode != ctl::Mode::kBalance && warm < 100000) cmd = run_step(c, counts), ++warm;
    if (cmd.mode != ctl::Mode::kBalance) {
      std::fprintf(stderr, "never reached Balance mode\n");
      return 1;
    }
  }
  for (long k = 0; k < n; ++k) cmd = run_step(c, counts);
  const ctl::Mode expected = balance ? ctl::Mode::kBalance : ctl::Mode::kSwingUp;
  std::printf("%s: %ld steps, final mode %d, torque %.6g, faults %d\n", argv[1], n,
              static_cast<int>(cmd.mode), static_cast<double>(cmd.torque), cmd.faults);
  return cmd.mode == expected ? 0 : 1;
}
