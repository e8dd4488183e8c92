#pragma once
// The cascade controller of the paper run in one thread, stage by stage at the
// configured rates (SIL and tests). striderd runs the same stages in its rate
// groups. Everything is allocated in the constructor; tick() is real-time safe.
#include <memory>

#include "control/controller/controller_settings.h"
#include "control/controller/estimation_stage.h"
#include "control/controller/planner_stage.h"
#include "control/controller/servo_stage.h"
#include "control/controller/stage_types.h"
#include "control/controller/wbc_stage.h"
#include "control/model/model.h"
#include "control/robot/robot_config.h"

namespace strider::controller {

/// The controller model of a robot: the URDF with the passive ankles locked (docs/model.md).
model::Model load_controller_model(const robot::RobotConfig& robot);

class CascadeController {
 public:
  /// Keeps references to `model` and `robot`: they must outlive the controller.
  CascadeController(const model::Model& model, const robot::RobotConfig& robot, const ControllerSettings& settings);

  /// Start-up from the first sensor frame with the robot standing at `height_m`.
  void reset(const SensorFrame& s, double height_m);

  /// One servo period (settings.servo_period_s): estimation and servo every tick,
  /// THOC every thoc_divider ticks, MPC every mpc_divider ticks. Real-time safe.
  /// `base_override`: see EstimationStage::update (simulation debugging only).
  const ActuatorCommand& tick(const SensorFrame& s, const MotionCommand& cmd,
                              const estimation::BaseState* base_override = nullptr);

  const EstimatedState& estimate() const { return estimation_.state(); }
  const MpcPlan& plan() const { return planner_.plan(); }
  const TorqueCommand& torque() const { return wbc_.command(); }
  const WbcStage& wbc() const { return wbc_; }
  const PlannerStage& planner() const { return planner_; }
  const ControllerSettings& settings() const { return settings_; }
  long ticks() const { return tick_; }

 private:
  ControllerSettings settings_;
  EstimationStage estimation_;
  PlannerStage planner_;
  WbcStage wbc_;
  ServoStage servo_;
  long tick_ = 0;
};

}  // namespace strider::controller
