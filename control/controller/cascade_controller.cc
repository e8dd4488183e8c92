#include "control/controller/cascade_controller.h"

namespace strider::controller {

model::Model load_controller_model(const robot::RobotConfig& robot) {
  model::ModelOptions opt;
  for (const auto& name : robot::kFootMotorJointNames) opt.locked_joints.emplace_back(name);
  return model::load_model(robot.urdf_path, opt);
}

CascadeController::CascadeController(const model::Model& model, const robot::RobotConfig& robot,
                                     const ControllerSettings& settings, const CascadeTiming& timing)
    : settings_(settings),
      timing_(timing),
      estimation_(model, robot, settings),
      planner_(model, settings),
      wbc_(model, settings),
      servo_(robot, settings, timing.command_delay_ticks) {
  for (Eigen::Vector3d& p : delivered_plan_.foothold_W) p.setZero();  // MpcPlan leaves them unset
}

void CascadeController::reset(const SensorFrame& s, double height_m) {
  estimation_.reset(s, height_m);
  planner_.reset(estimation_.state());
  wbc_.reset();
  servo_.reset();
  delivered_plan_.valid = false;  // not read before the first delivery
  delivered_torque_ = TorqueCommand{};
  plan_delivered_ = false;
  tick_ = 0;
  mpc_runs_ = thoc_runs_ = 0;
}

const ActuatorCommand& CascadeController::tick(const SensorFrame& s, const MotionCommand& cmd,
                                               const estimation::BaseState* base_override) {
  const double dt = settings_.servo_period_s;
  const bool mpc_release = tick_ % settings_.mpc_divider == 0;
  const bool thoc_release = tick_ % settings_.thoc_divider == 0;
  const auto deliver_plan = [&] {
    delivered_plan_ = planner_.plan();
    plan_delivered_ = true;
  };

  // Servo thread, estimation: the stance trust of THOC's gait state as of its last release
  // before this tick (this tick's THOC release runs below).
  const EstimatedState& est =
      estimation_.update(s, dt, gait::stance_ramp(wbc_.gait(), settings_.stance_trust), base_override);
  // Stand still until the estimator has settled after reset.
  MotionCommand c = cmd;
  if (tick_ * dt < settings_.walk_start_s && c.mode == Mode::kWalk) c.mode = Mode::kStand;

  // MPC release: this tick's estimate and the gait state the servo saw.
  if (mpc_release) {
    planner_.update(est, wbc_.gait(), c);
    ++mpc_runs_;
    if (!timing_.plan_at_next_release) deliver_plan();
  }
  // THOC release: the latest delivered plan (none yet after reset: THOC waits for it).
  const bool thoc_runs = thoc_release && plan_delivered_;
  if (thoc_runs) {
    wbc_.update(est, delivered_plan_, c, dt * settings_.thoc_divider);
    ++thoc_runs_;
    if (!timing_.torque_at_next_tick) delivered_torque_ = wbc_.command();
  }
  // Servo law on the latest delivered torque command.
  const ActuatorCommand& a = servo_.update(delivered_torque_, s, est, dt);

  // Hand-offs at the end of the tick: the next THOC release, the next servo tick.
  if (mpc_release && timing_.plan_at_next_release) deliver_plan();
  if (thoc_runs && timing_.torque_at_next_tick) delivered_torque_ = wbc_.command();
  ++tick_;
  return a;
}

}  // namespace strider::controller
