#pragma once
// An operator command as the servo thread's supervisor receives it: validated by the
// command intake (telemetry thread), queued through a lock-free ring. Fixed size.
#include <cstdint>

#include "control/controller/stage_types.h"

namespace strider::daemon {

struct OperatorCommand {
  std::uint32_t seq = 0;
  double vx_mps = 0.0;        ///< heading frame
  double vy_mps = 0.0;
  double wz_radps = 0.0;
  controller::Mode mode = controller::Mode::kStand;
  double t_apply_s = -1.0;    ///< daemon time at which it takes effect; < 0: on receipt
  double deadline_s = 0.0;    ///< stays fresh this long (0: command.deadman_s)
  char sender[32] = {};
};

}  // namespace strider::daemon
