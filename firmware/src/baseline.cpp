// controller_only.cpp without the controller: the same start-up, volatile inputs and
// outputs. The reference for the controller's footprint.
#include <cstdint>

extern "C" {
volatile std::int32_t furuta_fw_counts[2];
volatile float furuta_fw_command[3];
volatile std::uint32_t furuta_fw_status;
}

int main() {
  for (int k = 0; k < 100; ++k) {
    furuta_fw_command[0] = static_cast<float>(furuta_fw_counts[0]);
    furuta_fw_command[1] = static_cast<float>(furuta_fw_counts[1]);
    furuta_fw_command[2] = 2.5f;
    furuta_fw_status = 1;
  }
  return 0;
}
