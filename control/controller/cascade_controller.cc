#include "control/controller/cascade_controller.h"

namespace strider::controller {

model::Model load_controller_model(const robot::RobotConfig& robot) {
  model::ModelOptions opt;
  for (const auto& name : robot::kFootMotorJointNames) opt.locked_joints.emplace_back(name);
  return model::load_model(robot.urdf_path, opt);
}

CascadeController::CascadeController(const model::Model& model, const robot::RobotConfig& robot,
                                     const ControllerSettings& settings)
    : settings_(settings),
      estimation_(model, robot, settings),
      planner_(model, settings),
      wbc_(model, settings),
      servo_(robot, settings) {}

void CascadeController::reset(const SensorFrame& s, double height_m) {
  estimation_.reset(s, height_m);
  planner_.reset(estimation_.state());
  wbc_.reset();
  servo_.reset();
  tick_ = 0;
}

const ActuatorCommand& CascadeController::tick(const SensorFrame& s, const MotionCommand& cmd,
                                               const estimation::BaseState* base_override) {
  const double dt = settings_.servo_period_s;
  const EstimatedState& est =
      estimation_.update(s, dt, gait::stance_ramp(wbc_.gait(), settings_.stance_trust), base_override);
  // Stand still until the estimator has settled after reset.
  MotionCommand c = cmd;
  if (tick_ * dt < settings_.walk_start_s && c.mode == Mode::kWalk) c.mode = Mode::kStand;
  if (tick_ % settings_.mpc_divider == 0) planner_.update(est, wbc_.gait(), c);
  if (tick_ % settings_.thoc_divider == 0) wbc_.update(est, planner_.plan(), c, dt * settings_.thoc_divider);
  ++tick_;
  return servo_.update(wbc_.command(), s, est, dt);
}

}  // namespace strider::controller
