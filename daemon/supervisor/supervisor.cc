#include "daemon/supervisor/supervisor.h"

#include <bit>
#include <cstdio>
#include <cstring>

namespace strider::daemon {

const char* to_string(SupervisorState s) {
  switch (s) {
    case SupervisorState::kInit: return "init";
    case SupervisorState::kWaitNodes: return "wait_nodes";
    case SupervisorState::kStandUp: return "stand_up";
    case SupervisorState::kStand: return "stand";
    case SupervisorState::kWalk: return "walk";
    case SupervisorState::kDamp: return "damp";
    case SupervisorState::kEstop: return "estop";
  }
  return "unknown";
}

Supervisor::Supervisor(const SupervisorSettings& settings, FaultRing& faults)
    : settings_(settings), faults_(faults), fresh_for_s_(settings.deadman_s) {
  out_.cmd.height_m = settings_.height_m;
}

void Supervisor::event(double t_s, FaultCode code, bool active, int source, const char* text) {
  FaultEvent e;
  e.t_s = t_s;
  e.code = code;
  e.active = active;
  e.source = static_cast<std::int16_t>(source);
  std::snprintf(e.text, sizeof e.text, "%s", text);
  if (!faults_.push(e)) ++lost_events_;
}

void Supervisor::condition(double t_s, FaultCode code, bool on, int source, const char* what) {
  const std::uint32_t bit = 1u << static_cast<unsigned>(code);
  const bool was = (out_.active_faults & bit) != 0;
  if (on == was) return;
  out_.active_faults ^= bit;
  char text[96];
  std::snprintf(text, sizeof text, "%s%s", what, on ? "" : " (cleared)");
  event(t_s, code, on, source, text);
}

void Supervisor::enter(SupervisorState s, double t_s) {
  if (out_.state == s) return;
  char text[64];
  std::snprintf(text, sizeof text, "%s -> %s", to_string(out_.state), to_string(s));
  out_.state = s;
  state_since_s_ = t_s;
  event(t_s, FaultCode::kStateChange, true, static_cast<int>(s), text);
}

void Supervisor::apply_command(double t_s, const OperatorCommand& c) {
  out_.last_command_seq = c.seq;
  last_fresh_s_ = t_s;
  fresh_for_s_ = c.deadline_s > 0.0 ? c.deadline_s : settings_.deadman_s;
  vx_ = c.vx_mps;
  vy_ = c.vy_mps;
  wz_ = c.wz_radps;
  requested_ = c.mode;
  if (c.mode == controller::Mode::kEstop) {
    if (out_.state != SupervisorState::kEstop) event(t_s, FaultCode::kOperatorEstop, true, -1, "operator estop");
    enter(SupervisorState::kEstop, t_s);
  } else if (c.mode == controller::Mode::kDamp) {
    const bool controlled = out_.state == SupervisorState::kStandUp || out_.state == SupervisorState::kStand ||
                            out_.state == SupervisorState::kWalk || out_.state == SupervisorState::kEstop;
    if (controlled) {
      event(t_s, FaultCode::kOperatorDamp, true, -1, "operator damp");
      enter(SupervisorState::kDamp, t_s);
    }
  }
}

bool Supervisor::take_stand(double t_s, const HealthReport& h) {
  // Reasons, one bit each: reported once per stand request (an operator's remote repeats it).
  enum : std::uint8_t { kFaultNotClear = 1, kNotUpright = 2 };
  const double clear_for_s = t_s - last_damping_fault_s_;
  std::uint8_t why = 0;
  char text[128];
  if (clear_for_s < settings_.stand_clear_s - 1e-9) {
    why = kFaultNotClear;
    if (clear_for_s < 1e-9)
      std::snprintf(text, sizeof text, "stand refused: %s active", to_string(last_damping_fault_));
    else
      std::snprintf(text, sizeof text, "stand refused: %s was active %.3f s ago (safety.stand_clear_s %.3f s)",
                    to_string(last_damping_fault_), clear_for_s, settings_.stand_clear_s);
  } else if (h.tilt_implausible) {
    why = kNotUpright;
    std::snprintf(text, sizeof text,
                  "stand refused: estimated roll/pitch past safety.max_abs_roll_pitch_rad (base not upright)");
  }
  if (why == 0) {
    refusals_reported_ = 0;
    return h.feedback_complete;
  }
  if ((refusals_reported_ & why) == 0) {
    refusals_reported_ |= why;
    event(t_s, FaultCode::kStandRefused, true, -1, text);
  }
  return false;
}

const SupervisorOutput& Supervisor::update(double t_s, const HealthReport& h, const OperatorCommand* cmd) {
  out_.send_nmt_reset = out_.send_nmt_start = out_.reset_controller = false;
  if (cmd) apply_command(t_s, *cmd);

  // Fault conditions (node-level ones only once the nodes are up).
  const bool nodes_up = out_.state != SupervisorState::kInit && out_.state != SupervisorState::kWaitNodes;
  const bool controlled = out_.state == SupervisorState::kStandUp || out_.state == SupervisorState::kStand ||
                          out_.state == SupervisorState::kWalk;
  // Texts with details are formatted only on an edge (not every tick).
  const auto edge = [&](FaultCode c, bool on) { return on != (((out_.active_faults >> static_cast<unsigned>(c)) & 1u) != 0); };
  if (edge(FaultCode::kNodeSilent, nodes_up && h.silent_node >= 0)) {
    char silent[96];
    if (h.silent_node >= 0 && h.silent_reason[0] != '\0')
      std::snprintf(silent, sizeof silent, "node sends no valid TPDO1 (last frame refused: %s)", h.silent_reason);
    else
      std::snprintf(silent, sizeof silent, "node stopped sending TPDO1");
    condition(t_s, FaultCode::kNodeSilent, nodes_up && h.silent_node >= 0, h.silent_node, silent);
  }
  condition(t_s, FaultCode::kNodeHeartbeatLost, nodes_up && h.heartbeat_lost_node >= 0, h.heartbeat_lost_node,
            "node heartbeat lost");
  condition(t_s, FaultCode::kImuStale, nodes_up && h.imu_stale, -1, "IMU sample too old");
  condition(t_s, FaultCode::kEstimatorImplausible, controlled && h.estimator_implausible, -1,
            "estimated roll/pitch implausible");
  condition(t_s, FaultCode::kJointLimit, nodes_up && h.joint_past_limit >= 0, h.joint_past_limit,
            "joint past its limit");
  condition(t_s, FaultCode::kMpcFailed, controlled && h.mpc_failed, -1, "MPC solve failing");
  condition(t_s, FaultCode::kThocFailed, controlled && h.thoc_failed, -1, "THOC solve failing");
  condition(t_s, FaultCode::kBusOff, h.bus_off >= 0, h.bus_off, "CAN bus off");
  condition(t_s, FaultCode::kSensorStuck, nodes_up && h.stuck_sensor_joint >= 0, h.stuck_sensor_joint,
            "chamber pressures frozen (bit-identical samples)");
  if (edge(FaultCode::kPressureImplausible, nodes_up && h.pressure_joint >= 0)) {
    char text[96];
    if (h.pressure_joint >= 0)
      std::snprintf(text, sizeof text, "chamber pressure %.2f MPa outside [return, supply] +- margin", 1e-6 * h.pressure_Pa);
    else
      std::snprintf(text, sizeof text, "chamber pressure");
    condition(t_s, FaultCode::kPressureImplausible, nodes_up && h.pressure_joint >= 0, h.pressure_joint, text);
  }
  condition(t_s, FaultCode::kCommandNotFinite, nodes_up && h.command_not_finite, -1,
            "actuator command not finite: sent as 0 (valve centred)");
  condition(t_s, FaultCode::kNodeRebooted, nodes_up && h.rebooted_node >= 0, h.rebooted_node,
            "node booted while running (state lost): starting it again");
  if (edge(FaultCode::kNodeEmcy, nodes_up && h.emcy_node >= 0)) {
    char text[96];
    if (h.emcy_node >= 0)
      std::snprintf(text, sizeof text, "node EMCY 0x%04x (strider fault code %u)", static_cast<unsigned>(h.emcy_error_code),
                    static_cast<unsigned>(h.emcy_fault_code));
    else
      std::snprintf(text, sizeof text, "node EMCY");
    condition(t_s, FaultCode::kNodeEmcy, nodes_up && h.emcy_node >= 0, h.emcy_node, text);
  }
  condition(t_s, FaultCode::kTxQueueFull, h.tx_queue_full, -1, "CAN TX queue full, frames dropped");
  // Faults that force damping (a TX-queue drop is reported, not acted on by itself). An EMCY
  // damps: the node reports a fault of its own and may no longer follow its set-points.
  constexpr std::uint32_t kDampingFaults =
      (1u << static_cast<unsigned>(FaultCode::kNodeSilent)) | (1u << static_cast<unsigned>(FaultCode::kNodeHeartbeatLost)) |
      (1u << static_cast<unsigned>(FaultCode::kImuStale)) |
      (1u << static_cast<unsigned>(FaultCode::kEstimatorImplausible)) |
      (1u << static_cast<unsigned>(FaultCode::kJointLimit)) | (1u << static_cast<unsigned>(FaultCode::kMpcFailed)) |
      (1u << static_cast<unsigned>(FaultCode::kThocFailed)) | (1u << static_cast<unsigned>(FaultCode::kBusOff)) |
      (1u << static_cast<unsigned>(FaultCode::kSensorStuck)) | (1u << static_cast<unsigned>(FaultCode::kPressureImplausible)) |
      (1u << static_cast<unsigned>(FaultCode::kCommandNotFinite)) | (1u << static_cast<unsigned>(FaultCode::kNodeRebooted)) |
      (1u << static_cast<unsigned>(FaultCode::kNodeEmcy));
  const bool faulted = (out_.active_faults & kDampingFaults) != 0;
  if (faulted) {
    last_damping_fault_s_ = t_s;
    last_damping_fault_ = static_cast<FaultCode>(std::countr_zero(out_.active_faults & kDampingFaults));  // lowest code
  }
  if (cmd && cmd->mode != controller::Mode::kStand) refusals_reported_ = 0;  // a new request reports again

  switch (out_.state) {
    case SupervisorState::kInit:
      out_.send_nmt_reset = true;
      enter(SupervisorState::kWaitNodes, t_s);
      break;
    case SupervisorState::kWaitNodes:
      if (h.nodes_booted && h.feedback_complete) {
        out_.reset_controller = !settings_.start_damped;
        enter(settings_.start_damped ? SupervisorState::kDamp : SupervisorState::kStandUp, t_s);
      } else if (h.nodes_booted && t_s - state_since_s_ >= 0.0) {
        out_.send_nmt_start = true;  // repeated until every node answers SYNC
      } else if (t_s - state_since_s_ > settings_.boot_timeout_s) {
        event(t_s, FaultCode::kBootTimeout, true, -1, "not every node booted; resetting them again");
        out_.send_nmt_reset = true;
        state_since_s_ = t_s;
      }
      break;
    case SupervisorState::kStandUp:
      if (faulted) {
        enter(SupervisorState::kDamp, t_s);
        break;
      }
      if (t_s - state_since_s_ < settings_.stand_up_s - 1e-9) break;
      enter(SupervisorState::kStand, t_s);
      [[fallthrough]];  // a walk request waiting for the end of stand-up takes effect in this tick
    case SupervisorState::kStand:
      if (faulted) enter(SupervisorState::kDamp, t_s);
      else if (requested_ == controller::Mode::kWalk && t_s - last_fresh_s_ < fresh_for_s_) enter(SupervisorState::kWalk, t_s);
      break;
    case SupervisorState::kWalk:
      if (faulted) {
        enter(SupervisorState::kDamp, t_s);
      } else if (requested_ == controller::Mode::kStand) {
        enter(SupervisorState::kStand, t_s);
      } else if (t_s - last_fresh_s_ >= fresh_for_s_) {
        event(t_s, FaultCode::kDeadman, true, -1, "no fresh operator command: stopping");
        requested_ = controller::Mode::kStand;
        enter(SupervisorState::kStand, t_s);
      }
      break;
    case SupervisorState::kDamp:
      // Only an explicit stand leaves damping: a remote (or a test runner) that keeps sending
      // walk commands must not restart a robot that a fault has just damped.
      if (cmd && cmd->mode == controller::Mode::kStand && take_stand(t_s, h)) {
        out_.reset_controller = true;
        enter(SupervisorState::kStandUp, t_s);
      }
      break;
    case SupervisorState::kEstop:
      break;  // only an operator damp leaves (apply_command)
  }

  const SupervisorState s = out_.state;
  out_.controller_active = s == SupervisorState::kStandUp || s == SupervisorState::kStand || s == SupervisorState::kWalk;
  // Estop damps like damp (a locked hydraulic leg would throw a falling robot around), but
  // latches: only an explicit operator damp leaves it.
  out_.damping = s == SupervisorState::kDamp || s == SupervisorState::kEstop;
  out_.disable_valves = s == SupervisorState::kInit || s == SupervisorState::kWaitNodes;
  controller::MotionCommand& m = out_.cmd;
  m.height_m = settings_.height_m;
  // "Stand" is stepping in place: with passive ankles the double-support stance is an
  // inverted pendulum in pitch and cannot stand still (docs/controller.md). Double support
  // (the controller's kStand) only for the estimator's settling in stand_up.
  m.vx_mps = m.vy_mps = m.wz_radps = 0.0;
  if (s == SupervisorState::kWalk) {
    m.mode = controller::Mode::kWalk;
    m.vx_mps = vx_, m.vy_mps = vy_, m.wz_radps = wz_;
  } else if (s == SupervisorState::kStand) {
    m.mode = controller::Mode::kWalk;
  } else {
    m.mode = s == SupervisorState::kDamp ? controller::Mode::kDamp
             : s == SupervisorState::kEstop ? controller::Mode::kEstop : controller::Mode::kStand;
  }
  return out_;
}

}  // namespace strider::daemon
