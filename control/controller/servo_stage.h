#pragma once
// The 1 kHz servo layer: the hydraulic torque servo law per joint (desired
// torque -> spool with chamber-pressure feedback and flow compensation) and the
// foot-pitch motors (level in swing, limp in stance). Real-time safe.
#include <array>
#include <vector>

#include "control/controller/controller_settings.h"
#include "control/controller/stage_types.h"
#include "control/controller/supply_pressure_estimator.h"
#include "control/hydraulics/servo_law.h"
#include "control/robot/robot_config.h"

namespace strider::controller {

class ServoStage {
 public:
  /// `command_delay_ticks`: servo periods from this tick's sensor sample to its command acting
  /// at the valves. 1 on the CAN cycle (docs/can-protocol.md: the nodes apply the leg command at
  /// the next SYNC): the servo law then runs on the joint state predicted for the next sample,
  /// when its command starts to act: chamber pressures integrated over the period with the
  /// command in effect (chamber_pressure_prediction.h), joint velocity extrapolated with the
  /// last two samples' difference, angle with the velocity. 0: the command acts at once (the
  /// measured state). Throws std::invalid_argument for other values.
  ServoStage(const robot::RobotConfig& robot, const ControllerSettings& settings, int command_delay_ticks = 1);

  /// Clear the servo integrators (activation). Real-time safe.
  void reset();

  /// One servo period. `torque` is the latest THOC output delivered to this tick; the joints of a
  /// leg it marks as swinging get settings.swing_friction_compensation, and their flow
  /// compensation runs settings.swing_flow_reference of the way to the leg's reference velocity
  /// (torque.qd_ref_rad_s, where torque.qd_ref_valid); a stance leg's runs
  /// settings.stance_flow_reference of the way to its reference. Real-time safe.
  const ActuatorCommand& update(const TorqueCommand& torque, const SensorFrame& s, const EstimatedState& est,
                                double dt_s);

  const ActuatorCommand& command() const { return out_; }
  /// The supply pressure the servo laws and the prediction use: settings.supply_pressure's
  /// estimate, or the robot config's (gain 0, or the estimate within its deadband).
  double supply_pressure_Pa() const { return supply_.supply_pressure_Pa(); }
  int saturated_count() const { return saturated_; }

 private:
  ControllerSettings settings_;
  int command_delay_ticks_;
  std::vector<robot::HydraulicActuatorParams> actuators_;  // sized in the constructor
  JointVector qd_prev_rad_s_ = JointVector::Zero();        ///< last tick's measured velocity (prediction)
  std::array<bool, kNumJoints> extrapolate_velocity_{};    ///< per joint, robot servo_law
  std::array<double, kNumJoints> stance_friction_compensation_{};  ///< per joint, robot servo_law
  bool have_prev_ = false;
  std::vector<hydraulics::HydraulicServoLaw> servo_;       // sized in the constructor
  SupplyPressureEstimator supply_;
  JointVector spool_before_ = JointVector::Zero();         ///< the command before out_'s (the bus's hold)
  ActuatorCommand out_;
  int saturated_ = 0;
};

}  // namespace strider::controller
