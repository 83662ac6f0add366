// libFuzzer target: the scenario parser (YAML, the schema, the stage tree) on arbitrary text.
// The robot model path is resolved but not loaded here, so what is fuzzed is the parser.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_common.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    graspsim::scenario::parseScenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const graspsim::scenario::ScenarioError&) {
  } catch (const std::exception& e) {
    graspsim::fuzz::unexpected(e);
  }
  return 0;
}
