// libFuzzer target: the scenario parsers, strider-scenario's (load_scenario) and the plant's
// part (load_plant_scenario, strider-plant --scenario), on the same file. Each accepts it or
// throws a std::runtime_error naming the file; the two agree on the plant's part.
#include <cstddef>
#include <cstdint>

#include "sim_plant/app/plant_scenario.h"
#include "tests/fuzz/fuzz_input_file.h"
#include "tools/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = strider::fuzz::write_input(data, size, "scenario.yaml");
  bool scenario_ok = false, plant_ok = false;
  strider::fuzz::expect_clean_rejection(path, [&](const std::string& p) {
    strider::scenario::load_scenario(p);
    scenario_ok = true;
  });
  strider::fuzz::expect_clean_rejection(path, [&](const std::string& p) {
    strider::plant::load_plant_scenario(p);
    plant_ok = true;
  });
  // strider-scenario reads the plant's part through the same function: it cannot accept a
  // file whose plant part the plant rejects.
  FUZZ_CHECK(!scenario_ok || plant_ok, "load_scenario accepted a file load_plant_scenario rejects");
  return 0;
}
