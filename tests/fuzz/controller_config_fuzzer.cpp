// libFuzzer target: controller config text (YAML, controller_config.hpp) → the config. A
// SpecError (or another std::exception) is the expected answer to a bad file; a config that
// parses satisfies the ranges its reader promises (checked here; a violation traps).
// Corpus: corpus/controller_config (tests/tools/controller/*.yaml and the regression inputs).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "furuta/tools/controller_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const furuta::ControllerConfig c = furuta::parse_controller_config(text, "fuzz.yaml");
    if (!(std::isfinite(c.sample_period) && c.sample_period > 0)) __builtin_trap();
    if (!std::isfinite(c.r) || !std::isfinite(c.max_speed)) __builtin_trap();
    if (c.dead_band_counts < 0 || c.dead_band_counts > (1 << 30)) __builtin_trap();
    for (double q : c.q_diag)
      if (!std::isfinite(q)) __builtin_trap();
    for (double z : c.zero_angles)
      if (!std::isfinite(z)) __builtin_trap();
  } catch (const furuta::SpecError&) {
  } catch (const std::exception&) {
  }
  return 0;
}
