#include "daemon/telemetry/robot_state_msg.h"

namespace strider::dds {

const char* to_string(RobotMode m) {
  switch (m) {
    case RobotMode::kInit: return "init";
    case RobotMode::kWaitNodes: return "wait_nodes";
    case RobotMode::kStandUp: return "stand_up";
    case RobotMode::kStand: return "stand";
    case RobotMode::kWalk: return "walk";
    case RobotMode::kDamp: return "damp";
    case RobotMode::kEstop: return "estop";
  }
  return "?";
}

}  // namespace strider::dds
