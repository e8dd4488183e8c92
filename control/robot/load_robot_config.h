#pragma once
// Loads config/robot/strider.yaml (and checks it against the URDF it names).
#include <string>

#include "control/robot/robot_config.h"

namespace strider::robot {

/// Read the robot YAML at `path`. The URDF named by its `urdf:` key (relative to
/// the YAML's directory) is parsed for the joint names and limits.
/// Throws std::runtime_error "<file>: <key.path>: <expectation>" on a missing,
/// wrong-typed, out-of-range or unknown key, or a joint the URDF lacks. Not real-time.
RobotConfig load_robot_config(const std::string& path);

}  // namespace strider::robot
