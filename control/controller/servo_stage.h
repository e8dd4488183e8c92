#pragma once
// The 1 kHz servo layer: the hydraulic torque servo law per joint (desired
// torque -> spool with chamber-pressure feedback and flow compensation) and the
// foot-pitch motors (level in swing, limp in stance). Real-time safe.
#include <vector>

#include "control/controller/controller_settings.h"
#include "control/controller/stage_types.h"
#include "control/hydraulics/servo_law.h"
#include "control/robot/robot_config.h"

namespace strider::controller {

class ServoStage {
 public:
  ServoStage(const robot::RobotConfig& robot, const ControllerSettings& settings);

  /// Clear the servo integrators (activation). Real-time safe.
  void reset();

  /// One servo period. `torque` is the latest THOC output. Real-time safe.
  const ActuatorCommand& update(const TorqueCommand& torque, const SensorFrame& s, const EstimatedState& est,
                                double dt_s);

  const ActuatorCommand& command() const { return out_; }
  int saturated_count() const { return saturated_; }

 private:
  ControllerSettings settings_;
  std::vector<hydraulics::HydraulicServoLaw> servo_;  // sized in the constructor
  ActuatorCommand out_;
  int saturated_ = 0;
};

}  // namespace strider::controller
