// libFuzzer harness: any bytes given to the scenario loader give a Scenario
// or a ScenarioError with at least one message; a Scenario read back from its
// own JSON gives the same JSON (scenario_loader.h promises the round trip).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "scenarios/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace plume::scenarios;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  try {
    s = parse_scenario(text, "fuzz.json");
  } catch (const ScenarioError& e) {
    if (e.messages().empty()) std::abort();  // an error must say what is wrong
    return 0;
  }
  const std::string once = scenario_to_json(s).dump();
  const std::string twice = scenario_to_json(parse_scenario(once, "round-trip.json")).dump();
  if (once != twice) std::abort();
  return 0;
}
