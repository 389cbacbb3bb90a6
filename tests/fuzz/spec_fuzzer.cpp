// libFuzzer target: spec file text (YAML) → parse_spec (parsing and validation, thesis §2.1)
// → to_plant_spec (the runtime's plant description). A SpecError or another std::exception is
// the expected answer to a bad spec; anything else (a crash, a sanitizer report, a hang) is a
// bug. Corpus: corpus/spec (the examples and the regression inputs, docs/testing.md).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/plant_from_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const furuta::ModelSpec spec = furuta::parse_spec(text, "fuzz.yaml");
    (void)furuta::to_plant_spec(spec);
  } catch (const furuta::SpecError&) {
  } catch (const std::exception&) {
  }
  return 0;
}
