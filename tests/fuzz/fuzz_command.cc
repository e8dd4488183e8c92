// libFuzzer target: the DDS command handler. The input fills the C sample idlc generates for
// strider/command byte for byte (any mode value, unterminated sender id, NaN and inf), which
// goes through the conversion the reader uses (dds::detail::from_c) and validate_command, as
// in the telemetry thread. A command it accepts must be within the configured limits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "daemon/striderd/command_intake.h"
#include "daemon/telemetry/detail/msg_convert.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  strider_msgs_OperatorCommand sample;
  std::memset(&sample, 0, sizeof sample);
  std::memcpy(&sample, data, size < sizeof sample ? size : sizeof sample);
  strider::dds::OperatorCommandMsg msg;
  if (!strider::dds::detail::from_c(sample, msg)) return 0;
  FUZZ_CHECK(std::memchr(msg.sender_id, '\0', sizeof msg.sender_id) != nullptr, "sender id must be terminated");
  const strider::daemon::CommandLimits limits;
  strider::daemon::OperatorCommand cmd;
  char why[160];
  if (!strider::daemon::validate_command(msg, limits, cmd, why, sizeof why)) {
    FUZZ_CHECK(std::strlen(why) > 0, "a rejected command must come with a reason");
    return 0;
  }
  FUZZ_CHECK(std::abs(cmd.vx_mps) <= limits.max_vx_mps && std::abs(cmd.vy_mps) <= limits.max_vy_mps &&
                 std::abs(cmd.wz_radps) <= limits.max_wz_radps,
             "accepted velocities within the limits");
  FUZZ_CHECK(cmd.deadline_s >= 0.0 && cmd.deadline_s <= limits.max_deadline_s && std::isfinite(cmd.t_apply_s),
             "accepted deadline and time finite and in range");
  FUZZ_CHECK(static_cast<unsigned>(cmd.mode) <= 3u, "accepted mode is stand, walk, damp or estop");
  return 0;
}
