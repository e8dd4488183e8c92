#pragma once
// The cascade controller of the paper run in one thread, stage by stage at the
// configured rates (SIL and tests), with the hand-offs of striderd's rate groups
// (below). striderd runs the same stages in its threads. Everything is allocated
// in the constructor; tick() is real-time safe.
//
// Latency chain (docs/controller.md "Latency chain", docs/can-protocol.md "Cycle").
// Servo tick k is SYNC k; k counts from reset(), 1 servo period each.
//   servo  (every tick k):  sensors sampled at SYNC k -> EstimationStage (stance trust from
//          THOC's latest gait state, i.e. the last release before k) -> ServoStage on the
//          latest delivered TorqueCommand -> actuator command, applied by the nodes at SYNC
//          k + 1 (that hold is the plant side's: run_sil / the valve nodes; ServoStage closes its
//          loop on the state predicted for t_(k+1), CascadeTiming::command_delay_ticks).
//   THOC   (k % thoc_divider == 0): estimate and operator command of tick k, the latest
//          delivered plan, gait state as the servo saw it -> TorqueCommand delivered to servo
//          tick k + 1.
//   MPC    (k % mpc_divider == 0): estimate, operator command and gait state of tick k ->
//          MpcPlan delivered to the first THOC release after k (k + thoc_divider).
// So a sensor sample at t_k moves the valves over [t_(k+1), t_(k+2)] through the servo,
// over [t_(k+1+d), ...] through THOC, d = 1 .. thoc_divider, and through the MPC one THOC
// period later again. THOC waits for the first delivered plan after reset (before it the
// servo gets no valid TorqueCommand: zero torque, ServoStage). CascadeTiming::same_tick()
// is the earlier zero-computation-time sequence (every output used in the tick that made
// it), kept for comparison only: it is not what striderd does.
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

/// When a rate group's output reaches the next stage. The defaults are striderd's hand-offs.
struct CascadeTiming {
  /// true: a THOC release at tick k feeds the servo from tick k + 1 (striderd); false: from tick k.
  bool torque_at_next_tick = true;
  /// true: an MPC release at tick k feeds the THOC release after k (striderd); false: the one at k.
  bool plan_at_next_release = true;
  /// Servo periods from a tick's sensor sample to its command acting at the valves, as the servo
  /// compensates it (ServoStage): 1 on the CAN cycle (the nodes apply it at the next SYNC), 0: at once.
  int command_delay_ticks = 1;

  /// Every output used in the tick that computed it, commands acting at once (not striderd).
  static constexpr CascadeTiming same_tick() { return {false, false, 0}; }
};

class CascadeController {
 public:
  /// Keeps references to `model` and `robot`: they must outlive the controller.
  CascadeController(const model::Model& model, const robot::RobotConfig& robot, const ControllerSettings& settings,
                    const CascadeTiming& timing = {});

  /// Start-up from the first sensor frame with the robot standing at `height_m`; the next tick is tick 0.
  void reset(const SensorFrame& s, double height_m);

  /// One servo period (settings.servo_period_s), servo tick ticks(): estimation and servo every
  /// tick, THOC every thoc_divider ticks, MPC every mpc_divider ticks, with the hand-offs of
  /// timing() (chain above). Returns the actuator command for the nodes to apply at the next
  /// SYNC. Real-time safe.
  /// `base_override`: see EstimationStage::update (simulation debugging only).
  const ActuatorCommand& tick(const SensorFrame& s, const MotionCommand& cmd,
                              const estimation::BaseState* base_override = nullptr);

  const EstimatedState& estimate() const { return estimation_.state(); }
  /// Latest MPC output (after a tick with an MPC release: that release's, delivered to the next THOC release).
  const MpcPlan& plan() const { return planner_.plan(); }
  /// Latest THOC output (after a tick with a THOC release: that release's, used by the servo from the next tick).
  const TorqueCommand& torque() const { return wbc_.command(); }
  /// The plan the next THOC release uses, the torque command the next servo tick uses.
  const MpcPlan& delivered_plan() const { return delivered_plan_; }
  const TorqueCommand& delivered_torque() const { return delivered_torque_; }
  const WbcStage& wbc() const { return wbc_; }
  const PlannerStage& planner() const { return planner_; }
  const ControllerSettings& settings() const { return settings_; }
  const CascadeTiming& timing() const { return timing_; }
  /// Servo ticks since reset (the number of the next tick).
  long ticks() const { return tick_; }
  /// MPC and THOC releases run since reset.
  long mpc_runs() const { return mpc_runs_; }
  long thoc_runs() const { return thoc_runs_; }

 private:
  ControllerSettings settings_;
  CascadeTiming timing_;
  EstimationStage estimation_;
  PlannerStage planner_;
  WbcStage wbc_;
  ServoStage servo_;
  // Hand-off buffers (striderd: the MpcPlan and TorqueCommand single-writer buffers).
  MpcPlan delivered_plan_;
  TorqueCommand delivered_torque_;
  bool plan_delivered_ = false;  ///< a plan reached THOC since reset
  long tick_ = 0;
  long mpc_runs_ = 0, thoc_runs_ = 0;
};

}  // namespace strider::controller
