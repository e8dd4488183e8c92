#pragma once
// Validation of operator commands received on DDS strider/command (telemetry thread):
// finite values within the configured limits, a known mode, a sane time and deadline.
// Anything else is rejected with the reason (the caller reports it as a kCommandRejected
// fault). Pure function, no allocation: also the fuzz target of the command handler.
#include <cstddef>

#include "daemon/supervisor/operator_command.h"
#include "daemon/telemetry/operator_command.h"

namespace strider::daemon {

struct CommandLimits {
  double max_vx_mps = 3.0;     ///< |vx| accepted, heading frame
  double max_vy_mps = 0.6;
  double max_wz_radps = 1.0;
  double max_deadline_s = 10.0;
};

/// True and `out` filled if `in` is acceptable; else false with the reason in why[0..n).
bool validate_command(const dds::OperatorCommandMsg& in, const CommandLimits& limits, OperatorCommand& out,
                      char* why, std::size_t n);

}  // namespace strider::daemon
