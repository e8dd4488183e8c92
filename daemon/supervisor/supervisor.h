#pragma once
// Supervisor: striderd's safety state machine, run once per servo tick in the servo thread
// (docs/daemon.md has the diagram):
//
//   init -> wait_nodes -> stand_up -> stand <-> walk     (stand = stepping in place at zero velocity)
//   any controlled state --fault or operator damp--> damp;  any state --operator estop--> estop
//   (damp and estop both send the damping law to the valves; estop latches)
//   damp --operator stand (not walk), every fault clear for settings.stand_clear_s, the base
//          upright--> stand_up (otherwise a kStandRefused event, once per reason and request);
//   estop --operator damp--> damp
//   (settings.start_damped: wait_nodes -> damp, so standing up needs an operator stand)
//
// Faults are conditions reported each tick in a HealthReport; the supervisor raises a
// FaultEvent on each rising edge and clears it on the falling edge. Any active fault takes
// a controlled state (stand_up, stand, walk) to damp in the same tick, so the leg command
// sent in that tick already damps. Real-time safe: fixed-size state, no allocation.
#include <cstdint>

#include "control/controller/stage_types.h"
#include "daemon/rt/spsc_ring.h"
#include "daemon/supervisor/fault.h"
#include "daemon/supervisor/operator_command.h"

namespace strider::daemon {

enum class SupervisorState : std::uint8_t { kInit = 0, kWaitNodes, kStandUp, kStand, kWalk, kDamp, kEstop };
const char* to_string(SupervisorState s);

struct SupervisorSettings {
  double stand_up_s = 0.05;      ///< double support this long after the controller starts (estimator settling); then stepping in place
  double deadman_s = 0.5;        ///< walking stops without a fresh operator command for this long
  double boot_timeout_s = 5.0;   ///< every node must boot within this (else kBootTimeout, retried)
  double height_m = 0.75;        ///< commanded base height
  bool start_damped = false;     ///< nodes up -> damp (not stand_up): an operator stand is needed to stand
                                 ///< (striderd's default, --start-damped; --auto-stand clears it: a restart never resumes walking)
  double stand_clear_s = 0.2;    ///< an operator stand leaves damp only once every damping fault has been clear this long
                                 ///< (a joint resting against its stop flickers across the limit margin: no stand in a gap)
};

/// Fault conditions seen by the servo loop this tick (index -1 / false: none).
struct HealthReport {
  bool nodes_booted = false;       ///< boot-up seen from every node since the last reset
  bool feedback_complete = false;  ///< every node answered this cycle's SYNC
  int silent_node = -1;            ///< a node past safety.node_silent_periods
  const char* silent_reason = "";  ///< why its last frame was refused ("" if it sent none), static text
  int heartbeat_lost_node = -1;
  int emcy_node = -1;              ///< a node that sent an EMCY error (not "error reset") within the last 100 ms
  std::uint16_t emcy_error_code = 0; ///< its CiA 301 error code
  std::uint8_t emcy_fault_code = 0;  ///< its strider fault code (docs/can-protocol.md)
  bool imu_stale = false;
  bool estimator_implausible = false; ///< the running controller's estimate: roll / pitch past the limit, or not valid
  bool tilt_implausible = false;   ///< estimated |roll| or |pitch| past the limit (or NaN) in any state: a stand precondition
  int joint_past_limit = -1;
  bool mpc_failed = false;
  bool thoc_failed = false;
  int bus_off = -1;                ///< bus index
  bool tx_queue_full = false;      ///< sends were refused for a full TX queue within the last 100 ms
  int stuck_sensor_joint = -1;     ///< chamber pressures frozen (sensor_plausibility.h)
  int pressure_joint = -1;         ///< chamber pressure out of range
  double pressure_Pa = 0.0;        ///< that reading
  bool command_not_finite = false; ///< a NaN / inf set-point was sent as 0 within the last 100 ms
  int rebooted_node = -1;          ///< a node booted on its own within the last 100 ms
};

/// What the servo loop does this tick.
struct SupervisorOutput {
  SupervisorState state = SupervisorState::kInit;
  bool send_nmt_reset = false;     ///< reset communication of every node now
  bool send_nmt_start = false;     ///< start every node now
  bool reset_controller = false;   ///< (re)start the controller stages with this tick's sensors
  bool controller_active = false;  ///< run estimation -> THOC -> MPC and send the servo output
  bool damping = false;            ///< damp and estop: the damping law instead of the servo output
  bool disable_valves = false;     ///< before the nodes run: control word "disabled" (valves at fail-safe)
  controller::MotionCommand cmd;   ///< for the planner and THOC
  std::uint32_t active_faults = 0; ///< bit (1 << FaultCode) per active fault
  std::uint32_t last_command_seq = 0;
};

using FaultRing = SpscRing<FaultEvent, 256>;

class Supervisor {
 public:
  /// `faults`: where fault events go (single producer: the servo thread).
  Supervisor(const SupervisorSettings& settings, FaultRing& faults);

  /// One servo tick at daemon time t_s. `cmd`: the operator command taking effect this tick,
  /// or nullptr. Real-time safe.
  const SupervisorOutput& update(double t_s, const HealthReport& health, const OperatorCommand* cmd);

  const SupervisorOutput& output() const { return out_; }
  SupervisorState state() const { return out_.state; }
  /// Fault events lost because the ring was full.
  std::uint64_t lost_events() const { return lost_events_; }

  /// Raise / clear a fault from outside the health report (the servo loop: overruns). Real-time safe.
  void event(double t_s, FaultCode code, bool active, int source, const char* text);

 private:
  void condition(double t_s, FaultCode code, bool on, int source, const char* what);
  void enter(SupervisorState s, double t_s);
  void apply_command(double t_s, const OperatorCommand& c);
  /// In damp, an operator stand: taken (true), or refused with a kStandRefused event.
  bool take_stand(double t_s, const HealthReport& h);

  SupervisorSettings settings_;
  FaultRing& faults_;
  SupervisorOutput out_;
  double state_since_s_ = 0.0;
  double last_fresh_s_ = -1e9;      ///< when the last operator command took effect
  double fresh_for_s_ = 0.5;
  controller::Mode requested_ = controller::Mode::kStand;  ///< operator's latest mode
  double vx_ = 0.0, vy_ = 0.0, wz_ = 0.0;
  std::uint64_t lost_events_ = 0;
  double last_damping_fault_s_ = -1e9;  ///< daemon time a damping fault was last active
  FaultCode last_damping_fault_ = FaultCode::kNone;
  std::uint8_t refusals_reported_ = 0;  ///< stand refusal reasons reported since the last stand taken or other command
};

}  // namespace strider::daemon
