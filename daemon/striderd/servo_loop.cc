#include "daemon/striderd/servo_loop.h"

#include <cmath>
#include <cstdio>

#include "control/gait/stance_ramp.h"
#include "daemon/rt/monotonic_clock.h"
#include "daemon/rt/thread_scheduling.h"
#include "drivers/protocol/cia408.h"
#include "drivers/protocol/codecs.h"
#include "drivers/protocol/frame_table.h"

namespace strider::daemon {
namespace {

constexpr std::int64_t kNmtRepeatNs = 100'000'000;  // NMT at most 10 Hz (docs/can-protocol.md budget)

// Largest release tick strictly before `k` of a group released every `div` ticks since `first`.
std::int64_t release_before(std::int64_t k, std::int64_t first, int div) {
  if (first < 0 || k <= first) return -1;
  return first + ((k - 1 - first) / div) * div;
}

// The chamber pressures' step on the wire (the VALVE_FB p_A field's scale).
double pressure_lsb_Pa() {
  for (const protocol::FieldSpec& f : protocol::frame_spec(protocol::FrameKind::kValveFeedback).fields)
    if (std::string_view(f.name) == "p_A") return f.scale;
  return 0.0;
}

}  // namespace

ServoLoop::ServoLoop(const model::Model& model, const robot::RobotConfig& robot,
                     const controller::ControllerSettings& cs, const ServoLoopSettings& settings,
                     drivers::RobotBus& bus, ServoLinks links)
    : robot_(robot), cs_(cs), settings_(settings), bus_(bus), links_(links), estimation_(model, robot, cs),
      servo_(robot, cs), supervisor_(SupervisorSettings{settings.stand_up_s, settings.deadman_s, settings.boot_timeout_s,
                                                        cs.height_m, settings.start_damped, settings.stand_clear_s},
                                     links.faults),
      pressure_check_(robot, PressureCheckSettings{settings.pressure_margin_Pa, settings.stuck_false_alarm_h,
                                                   pressure_lsb_Pa()}),
      initial_gait_(cs.gait), expect_(bus.nodes().size(), true), expect_all_(bus.nodes().size(), true), emcy_seen_(bus.nodes().size(), 0),
      boots_seen_(bus.nodes().size(), 0) {
  joint_node_.fill(-1);
  for (int i = 0; i < static_cast<int>(bus.map().nodes.size()); ++i)
    if (bus.map().nodes[i].kind == protocol::NodeKind::kValve)
      for (int j = 0; j < robot::kNumHydraulicJoints; ++j)
        if (robot::kHydraulicJointNames[j] == bus.map().nodes[i].name) joint_node_[j] = i;
  damping_torque_.valid = true;
  damping_torque_.stance = {true, true};
}

void ServoLoop::run() {
  links_.stats.tid.store(current_tid(), std::memory_order_relaxed);
  const std::int64_t period_ns = std::llround(settings_.period_s * 1e9);
  std::int64_t next = monotonic_ns();
  while (!links_.stop.load(std::memory_order_relaxed)) {
    std::int64_t woke = 0;
    if (!settings_.lockstep) {
      next += period_ns;
      sleep_until_ns(next);
      woke = monotonic_ns();
      links_.stats.latency_us.record(1e-3 * static_cast<double>(woke - next));
    } else {
      woke = monotonic_ns();
      links_.stats.latency_us.record(0.0);  // released by the plant's replies, not by a clock
    }
    tick();
    const std::int64_t end = monotonic_ns();
    links_.stats.compute_us.record(1e-3 * static_cast<double>(end - woke));
    links_.stats.cycles.fetch_add(1, std::memory_order_relaxed);
    if (!settings_.lockstep && end > next + period_ns) {
      links_.stats.overruns.fetch_add(1, std::memory_order_relaxed);
      next = end - (end - next) % period_ns;  // skip the missed releases, keep the phase
    }
  }
  // Leaving: damp the valves (the nodes also fall back on their own when the heartbeat stops).
  if (nodes_started_) {
    SupervisorOutput out = supervisor_.output();
    out.damping = true;
    out.controller_active = false;
    out.disable_valves = false;
    const controller::SensorFrame& s = bus_.frame();
    for (int j = 0; j < controller::kNumJoints; ++j) damping_torque_.tau_Nm[j] = -settings_.damping_Nm_s_rad * s.qd_rad_s[j];
    act_ = servo_.update(damping_torque_, s, estimation_.state(), settings_.period_s);
    send(out);
  }
}

void ServoLoop::tick() {
  if (!nodes_started_) startup_step();
  else cyclic_step();
  published_state_.store(static_cast<std::uint8_t>(supervisor_.state()), std::memory_order_relaxed);
}

// Start-up without SYNC (so the plant's clock does not run before the nodes do).
void ServoLoop::startup_step() {
  const std::int64_t now = monotonic_ns();
  if (startup_since_ns_ == 0) {
    startup_since_ns_ = now;
    bus_.reset_nodes(0.0);
    last_nmt_ns_ = now;
  }
  if (settings_.lockstep) {
    // Deterministic start: wait (bounded) for every boot-up before going on.
    const std::int64_t deadline = now + std::llround(settings_.lockstep_reply_timeout_s * 1e9);
    while (!bus_.all_nodes_booted() && monotonic_ns() < deadline && !links_.stop.load(std::memory_order_relaxed)) {
      bus_.drain(0.0);
      if (!bus_.all_nodes_booted()) {
        const timespec ts{0, 100'000};
        nanosleep(&ts, nullptr);
      }
    }
  }
  bus_.drain(0.0);
  if (bus_.all_nodes_booted()) {
    bus_.start_nodes();
    nodes_started_ = true;
    last_nmt_ns_ = now;
    HealthReport h;
    h.nodes_booted = true;
    supervisor_.update(0.0, h, nullptr);  // init -> wait_nodes
    return;
  }
  if (now - startup_since_ns_ > std::llround(settings_.boot_timeout_s * 1e9)) {
    supervisor_.event(0.0, FaultCode::kBootTimeout, true, -1, "not every node booted: resetting them again");
    startup_since_ns_ = now;
    bus_.reset_nodes(0.0);
  }
}

void ServoLoop::wait_for_command_stream(double t_s) {
  if (!settings_.lockstep || !settings_.timed_commands || !timed_stream_live_) return;
  // Before the first command the runner may still be starting (DDS discovery): wait longer.
  const double wait_s = cmd_applied_ == 0 ? std::max(60.0, settings_.command_wait_s) : settings_.command_wait_s;
  const std::int64_t deadline = monotonic_ns() + std::llround(wait_s * 1e9);
  for (;;) {
    // The stream is ordered by t_apply: a queued command past t means all up to t are here.
    const OperatorCommand* newest = links_.commands.newest();
    if (newest && newest->t_apply_s > t_s + 1e-9) return;
    if (links_.stop.load(std::memory_order_relaxed)) return;
    if (monotonic_ns() > deadline) {
      timed_stream_live_ = false;
      supervisor_.event(t_s, FaultCode::kDeadman, true, -1, "lockstep: operator command stream ended; free-running");
      return;
    }
    const timespec ts{0, 50'000};
    nanosleep(&ts, nullptr);
  }
}

// The operator commands due at t (t_apply <= t or on receipt); the most severe one wins
// (estop over damp over the latest).
const OperatorCommand* ServoLoop::due_command(double t_s) {
  bool any = false;
  OperatorCommand c;
  for (;;) {
    const OperatorCommand* p = links_.commands.peek();
    if (!p || p->t_apply_s > t_s + 1e-9) break;
    // In lockstep with a timed stream the last queued command is kept until a later one
    // arrives (wait_for_command_stream), so a stream that ends is applied all the same.
    links_.commands.pop(c);
    const bool keep_severe = any && (cmd_.mode == controller::Mode::kEstop ||
                                     (cmd_.mode == controller::Mode::kDamp && c.mode != controller::Mode::kEstop));
    if (!keep_severe) cmd_ = c;
    any = true;
    ++cmd_applied_;
  }
  return any ? &cmd_ : nullptr;
}

void ServoLoop::check_health(double t_s, drivers::NodeHealth const* nodes, HealthReport& h) {
  const std::size_t n = bus_.nodes().size();
  for (std::size_t i = 0; i < n; ++i) {
    const drivers::NodeHealth& nh = nodes[i];
    if (nh.missed_cycles >= settings_.node_silent_periods && h.silent_node < 0) {
      h.silent_node = static_cast<int>(i);
      // Garbage, a frozen counter or a late frame: the node sends, but nothing it sent was valid.
      if (nh.last_reject_cycle > nh.last_feedback_cycle) h.silent_reason = protocol::to_string(nh.last_feedback_reject);
    }
    if (nh.last_heartbeat_s >= 0.0 && t_s - nh.last_heartbeat_s > settings_.node_heartbeat_timeout_s &&
        h.heartbeat_lost_node < 0)
      h.heartbeat_lost_node = static_cast<int>(i);
    if (nh.reboots != boots_seen_[i]) {  // booted on its own after it ran
      boots_seen_[i] = nh.reboots;
      last_reboot_tick_ = tick_;
      reboot_node_ = static_cast<int>(i);
    }
    if (nh.emcy_count != emcy_seen_[i]) {
      emcy_seen_[i] = nh.emcy_count;
      if (nh.last_emcy.error_code != 0x0000) {  // 0x0000: error reset, not a fault
        last_emcy_tick_ = tick_;
        emcy_node_ = static_cast<int>(i);
        emcy_ = nh.last_emcy;
      }
    }
  }
  h.rebooted_node = last_reboot_tick_ >= 0 && tick_ - last_reboot_tick_ < 100 ? reboot_node_ : -1;  // held 100 ms
  if (last_emcy_tick_ >= 0 && tick_ - last_emcy_tick_ < 100) {  // held 100 ms (the EMCY inhibit time)
    h.emcy_node = emcy_node_;
    h.emcy_error_code = emcy_.error_code;
    h.emcy_fault_code = emcy_.fault_code;
  }
  const std::int64_t imu = bus_.imu_cycle();
  h.imu_stale = imu < 0 || static_cast<double>(tick_ - imu) * settings_.period_s > settings_.imu_max_age_s + 1e-9;
  const controller::SensorFrame& s = bus_.frame();
  for (int j = 0; j < controller::kNumJoints && h.joint_past_limit < 0; ++j) {
    const robot::JointLimits& l = robot_.actuators[j].limits;
    if (!(s.q_rad[j] >= l.lower_rad - settings_.joint_limit_margin_rad &&
          s.q_rad[j] <= l.upper_rad + settings_.joint_limit_margin_rad))
      h.joint_past_limit = j;
  }
  // Bus-off now, or an episode that began and ended within one collect (the bus counts
  // transitions): either is a bus-off in this tick.
  for (int b = 0; b < static_cast<int>(bus_.map().buses.size()) && b < static_cast<int>(bus_off_seen_.size()); ++b) {
    const can::CanBusStatus st = bus_.bus_status(b);
    if ((st.state == can::BusState::kBusOff || st.counters.bus_off_events != bus_off_seen_[b]) && h.bus_off < 0) h.bus_off = b;
    bus_off_seen_[b] = st.counters.bus_off_events;
  }
  // A full TX queue is a condition while frames were dropped in the last 100 ticks (one
  // event per episode, not one per dropped frame).
  const std::uint64_t tx_full = bus_.counters().tx_no_buffer;
  if (tx_full != tx_full_seen_) last_tx_drop_tick_ = tick_;
  tx_full_seen_ = tx_full;
  h.tx_queue_full = last_tx_drop_tick_ >= 0 && tick_ - last_tx_drop_tick_ < 100;
  // Chamber pressures: stuck or out of range (only samples of this cycle count as fresh).
  std::array<bool, robot::kNumHydraulicJoints> fresh{};
  for (int j = 0; j < robot::kNumHydraulicJoints; ++j)
    fresh[j] = joint_node_[j] >= 0 && nodes[joint_node_[j]].last_feedback_cycle == tick_;
  const PressureFinding& p = pressure_check_.update(s, fresh);
  h.stuck_sensor_joint = p.stuck_joint;
  h.pressure_joint = p.out_of_range_joint;
  h.pressure_Pa = p.out_of_range_Pa;
  // A set-point the controller computed as NaN / inf (sent as 0 by RobotBus) within 100 ticks.
  const std::uint64_t nonfinite = bus_.counters().nonfinite_commands;
  if (nonfinite != nonfinite_seen_) last_nonfinite_tick_ = tick_;
  nonfinite_seen_ = nonfinite;
  h.command_not_finite = last_nonfinite_tick_ >= 0 && tick_ - last_nonfinite_tick_ < 100;
  h.mpc_failed = mpc_failures_ > settings_.mpc_fail_ticks;
  h.thoc_failed = thoc_failures_ > settings_.thoc_fail_ticks;
}

void ServoLoop::cyclic_step() {
  const double dt = settings_.period_s;
  const double t = static_cast<double>(tick_) * dt;
  wait_for_command_stream(t);

  // Lockstep time is the plant's: with no node left to answer (the plant gone, its bus off)
  // there is none, so the tick falls back to the real-time clock instead of spinning: one SYNC
  // per period of wall time, every node's reply waited for as on the real-time clock
  // (feedback_timeout_s), so a plant that is back is heard (boot-ups) and followed again.
  bool waiting_for_any = false;
  for (const bool e : expect_) waiting_for_any = waiting_for_any || e;
  const bool free_running = settings_.lockstep && !waiting_for_any;
  if (free_running && last_cycle_start_ns_ > 0)
    sleep_until_ns(last_cycle_start_ns_ + std::llround(settings_.period_s * 1e9));

  // SYNC and the nodes' replies.
  const std::int64_t cycle_start = monotonic_ns();
  last_cycle_start_ns_ = cycle_start;
  bus_.start_cycle(tick_, t);
  const double wait_s = settings_.lockstep && !free_running ? settings_.lockstep_reply_timeout_s : settings_.feedback_timeout_s;
  const bool complete = bus_.collect(cycle_start + std::llround(wait_s * 1e9), free_running ? expect_all_ : expect_, &links_.stop);
  if (settings_.lockstep) {
    // A node that missed a cycle is not waited for again until it answers (bounded lockstep).
    for (std::size_t i = 0; i < expect_.size(); ++i) expect_[i] = bus_.nodes()[i].missed_cycles == 0;
  }
  const controller::SensorFrame& s = bus_.frame();

  // THOC's latest result (lockstep: the one released before this tick, waited for).
  if (running_ && settings_.lockstep) {
    const std::int64_t due = release_before(tick_, reset_tick_, settings_.thoc_divider);
    if (due >= 0) links_.thoc_done.wait_for(due, links_.stop, std::llround(settings_.lockstep_reply_timeout_s * 4e9));
  }
  links_.thoc_result.update();
  const ThocResult& tr = links_.thoc_result.front();
  const bool tr_current = running_ && tr.tick >= reset_tick_;
  const gait::GaitScheduler& gait = tr_current ? tr.gait : initial_gait_;
  if (tr_current && tr.tick != last_thoc_status_tick_) {
    last_thoc_status_tick_ = tr.tick;
    thoc_failures_ = tr.torque.thoc_status == 0 ? 0 : thoc_failures_ + 1;
    if (tr.plan_tick >= reset_tick_ && tr.plan_tick != last_mpc_status_tick_) {
      last_mpc_status_tick_ = tr.plan_tick;
      mpc_failures_ = tr.mpc_status == 0 ? 0 : mpc_failures_ + 1;
    }
  }

  // Estimation (before the supervisor: its plausibility is one of the checks).
  const controller::EstimatedState& est =
      estimation_.update(s, dt, gait::stance_ramp(gait, cs_.stance_trust));
  HealthReport h;
  h.nodes_booted = true;
  h.feedback_complete = complete;
  check_health(t, bus_.nodes().data(), h);
  // Roll / pitch come from the orientation filter, which runs in every state (NaN: implausible).
  h.tilt_implausible = !(std::abs(est.base.rpy_rad.x()) <= settings_.max_abs_roll_pitch_rad) ||
                       !(std::abs(est.base.rpy_rad.y()) <= settings_.max_abs_roll_pitch_rad);
  h.estimator_implausible = running_ && (!est.valid || h.tilt_implausible);

  const SupervisorOutput& out = supervisor_.update(t, h, due_command(t));
  if (out.send_nmt_start && cycle_start - last_nmt_ns_ > kNmtRepeatNs) {
    bus_.start_nodes();
    last_nmt_ns_ = cycle_start;
  }
  restart_rebooted_nodes(h, cycle_start);
  if (out.reset_controller) {
    // Controller (re)start with this tick's sensors; THOC and MPC reset with their next job.
    estimation_.reset(s, cs_.height_m);
    estimation_.update(s, dt, gait::stance_ramp(initial_gait_, cs_.stance_trust));
    servo_.reset();
    reset_tick_ = tick_;
    mpc_failures_ = thoc_failures_ = 0;
    running_ = true;
  }
  if (!out.controller_active) running_ = false;

  if (running_) {
    const controller::EstimatedState& e = estimation_.state();
    const bool first = tick_ == reset_tick_;
    const auto fill = [&](StageJob& job) {
      job.tick = tick_;
      job.reset = first;
      job.est = e;
      job.cmd = out.cmd;
    };
    if ((tick_ - reset_tick_) % settings_.mpc_divider == 0) {
      MpcJob& job = links_.mpc_job.back();
      fill(job);
      job.gait = first ? initial_gait_ : gait;
      links_.mpc_job.publish();
      links_.mpc_release.post(tick_);
    }
    if ((tick_ - reset_tick_) % settings_.thoc_divider == 0) {
      fill(links_.thoc_job.back());
      links_.thoc_job.publish();
      links_.thoc_release.post(tick_);
    }
    act_ = servo_.update(tr_current ? tr.torque : controller::TorqueCommand{}, s, e, dt);
  } else if (out.damping) {
    for (int j = 0; j < controller::kNumJoints; ++j) damping_torque_.tau_Nm[j] = -settings_.damping_Nm_s_rad * s.qd_rad_s[j];
    act_ = servo_.update(damping_torque_, s, est, dt);
  } else {
    act_ = controller::ActuatorCommand{};
  }
  send(out);

  // Telemetry and log (copies into lock-free buffers only).
  ServoSnapshot& snap = links_.snapshot.back();
  snap.tick = tick_;
  snap.t_s = t;
  snap.state = out.state;
  snap.active_faults = out.active_faults;
  snap.sensors = s;
  snap.est = estimation_.state();
  snap.act = act_;
  snap.cmd = out.cmd;
  snap.stance = tr_current ? tr.torque.stance : std::array<bool, 2>{true, true};
  snap.feedback_complete = complete;
  if (settings_.state_every > 0 && tick_ % settings_.state_every == 0 && !links_.state_samples.push(snap))
    state_lost_.fetch_add(1, std::memory_order_relaxed);
  links_.snapshot.publish();
  if (settings_.log_every > 0 && tick_ % settings_.log_every == 0) push_log(tr);
  ++tick_;
}

// A node that booted on its own while the nodes run (power glitch, the plant restarted) has
// lost its state and waits pre-operational without feedback: start it again (at most 10 Hz).
// The supervisor damps on the reboot (check_health) and stays damped until an operator stand.
void ServoLoop::restart_rebooted_nodes(const HealthReport& h, std::int64_t now_ns) {
  bool restart = h.rebooted_node >= 0;
  for (const drivers::NodeHealth& nh : bus_.nodes())
    if (nh.heard && nh.nmt == protocol::NmtState::kPreOperational) restart = true;
  if (restart && now_ns - last_nmt_ns_ > kNmtRepeatNs) {
    bus_.start_nodes();
    last_nmt_ns_ = now_ns;
  }
}

void ServoLoop::send(const SupervisorOutput& out) {
  namespace cia408 = protocol::cia408;
  const std::uint16_t cw = out.disable_valves ? 0 : cia408::kCtlActive;
  bus_.send_commands(act_, cw, cw);
}

void ServoLoop::push_log(const ThocResult& tr) {
  const bool cur = running_ && tr.tick >= reset_tick_;
  const controller::EstimatedState& e = estimation_.state();
  LogRecord r;
  r.tick = tick_;
  r.t_s = static_cast<double>(tick_) * settings_.period_s;
  r.state = static_cast<std::uint8_t>(supervisor_.state());
  r.active_faults = supervisor_.output().active_faults;
  const controller::MotionCommand& c = supervisor_.output().cmd;
  r.cmd = {c.vx_mps, c.vy_mps, c.wz_radps};
  for (int i = 0; i < 3; ++i) {
    r.v_est_W[i] = e.base.v_WB_W[i];
    r.rpy_est_rad[i] = e.base.rpy_rad[i];
  }
  r.z_est_m = e.base.p_WB.z();
  for (int i = 0; i < 8; ++i) {
    r.tau_meas_Nm[i] = e.tau_meas_Nm[i];
    r.spool[i] = act_.spool[i];
    if (cur) {
      r.f_mpc[i] = tr.f_mpc[i];
      r.f_total[i] = tr.torque.f_total[i];
      r.tau_Nm[i] = tr.torque.tau_Nm[i];
    }
  }
  for (int f = 0; f < 2; ++f) {
    r.stance[f] = cur ? tr.torque.stance[f] : 1;
    r.fz_est_N[f] = e.f_c_est[f][3];
    for (int i = 0; i < 3; ++i) {
      r.p_WA[3 * f + i] = e.p_WA[f][i];
      if (cur) r.foothold_W[3 * f + i] = tr.foothold_W[3 * f + i];
    }
  }
  if (cur) {
    for (int i = 0; i < 6; ++i) r.thoc_level_residual[i] = tr.torque.level_residual[i];
    r.thoc_yaw_residual = tr.torque.yaw_residual;
    r.plan_age_ms = tr.plan_age_ms;
    r.thoc_solve_us = tr.torque.solve_time_us;
    r.mpc_solve_us = tr.mpc_solve_us;
    r.mpc_status = tr.mpc_status;
    r.thoc_status = tr.torque.thoc_status;
  }
  r.supply_pressure_Pa = servo_.supply_pressure_Pa();
  if (!links_.log.push(r)) log_lost_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace strider::daemon
