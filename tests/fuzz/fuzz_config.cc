// libFuzzer target: the configuration parsers. Byte 0 picks the loader (striderd.yaml, the
// controller settings, the CAN map, the robot YAML), the rest is the file. Each loader accepts
// the file or throws a std::runtime_error that names the file; nothing else may happen.
#include <cstddef>
#include <cstdint>

#include "control/controller/load_controller_settings.h"
#include "control/robot/load_robot_config.h"
#include "daemon/config/daemon_config.h"
#include "drivers/protocol/can_map.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using strider::fuzz::expect_clean_rejection;
  if (size < 1) return 0;
  const std::string path = strider::fuzz::write_input(data + 1, size - 1, "input.yaml");
  switch (data[0] % 4) {
    case 0: expect_clean_rejection(path, [](const std::string& p) { strider::daemon::load_daemon_config(p); }); break;
    case 1:
      expect_clean_rejection(path, [](const std::string& p) { strider::controller::load_controller_settings(p); });
      break;
    case 2: expect_clean_rejection(path, [](const std::string& p) { strider::protocol::load_can_map(p); }); break;
    default: expect_clean_rejection(path, [](const std::string& p) { strider::robot::load_robot_config(p); }); break;
  }
  return 0;
}
