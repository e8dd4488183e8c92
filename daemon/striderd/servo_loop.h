#pragma once
// The servo rate group (1 kHz, highest priority): one tick per servo period.
//   start-up (no SYNC yet): NMT reset -> every node's boot-up -> NMT start
//   each tick k (daemon time t = k x period, the SYNC clock; in lockstep = plant time):
//     SYNC -> collect every node's TPDO1 -> SensorFrame -> THOC's latest result ->
//     EstimationStage -> health checks -> Supervisor (operator commands due at t) ->
//     release THOC (k % thoc_divider == 0) and MPC (k % mpc_divider == 0) with the estimate ->
//     ServoStage (or the damping law, or valves disabled) -> leg commands on the bus.
// Lockstep clock: the same steps; the tick starts as soon as the previous one ended (the
// plant steps one period per SYNC), the servo waits for the THOC result released before this
// tick, and, with timed commands, for the operator command stream to reach t. While no node
// answers at all (the plant killed), ticks are paced by the real-time period instead.
// Allocates in the constructor only; tick() is real-time safe.
#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "control/controller/controller_settings.h"
#include "control/controller/estimation_stage.h"
#include "control/controller/servo_stage.h"
#include "control/model/model.h"
#include "control/robot/robot_config.h"
#include "daemon/rt/release_signal.h"
#include "daemon/rt/spsc_ring.h"
#include "daemon/rt/triple_buffer.h"
#include "daemon/striderd/exchange.h"
#include "daemon/striderd/log_record.h"
#include "daemon/striderd/thread_stats.h"
#include "daemon/supervisor/sensor_plausibility.h"
#include "daemon/supervisor/supervisor.h"
#include "drivers/robot/robot_bus.h"

namespace strider::daemon {

struct ServoLoopSettings {
  double period_s = 0.001;
  int thoc_divider = 2;
  int mpc_divider = 10;
  bool lockstep = false;
  bool timed_commands = false;          ///< lockstep: do not pass the operator command stream's time
  double command_wait_s = 2.0;          ///< lockstep: wall-clock wait for the command stream, then free-run
  double feedback_timeout_s = 0.0008;   ///< realtime: TPDO wait after SYNC
  double lockstep_reply_timeout_s = 0.5;///< lockstep: wall-clock wait for the plant's replies
  double boot_timeout_s = 5.0;
  double node_heartbeat_timeout_s = 0.05;
  int node_silent_periods = 3;
  double imu_max_age_s = 0.005;
  double max_abs_roll_pitch_rad = 0.8;
  double joint_limit_margin_rad = 0.05;
  int mpc_fail_ticks = 5;
  int thoc_fail_ticks = 10;
  double pressure_margin_Pa = 2.0e6;    ///< chamber pressure beyond [return, supply] by this: a fault
  double stuck_false_alarm_h = 1000.0;  ///< stuck-pressure check sized for this false-alarm interval
  double stand_up_s = 0.05;             ///< supervisor stand-up (estimator settling) before walking
  double stand_clear_s = 0.2;           ///< an operator stand leaves damp once every damping fault is clear this long
  double deadman_s = 0.5;              ///< walking stops without a fresh operator command for this long
  bool start_damped = false;            ///< nodes up -> damp; standing needs an operator stand (SupervisorSettings)
  double damping_Nm_s_rad = 150.0;      ///< damping law: tau = -D qd through the torque servo
  int log_every = 10;                   ///< LogRecord every N ticks (100 Hz)
  int state_every = 2;                  ///< ServoSnapshot into StateRing every N ticks (dds.state_decimation)
};

/// Everything the servo thread shares with the others (owned by the Daemon).
struct ServoLinks {
  TripleBuffer<ThocJob>& thoc_job;
  TripleBuffer<MpcJob>& mpc_job;
  TripleBuffer<ThocResult>& thoc_result;
  TripleBuffer<ServoSnapshot>& snapshot;
  ReleaseSignal& thoc_release;
  ReleaseSignal& mpc_release;
  CompletionCounter& thoc_done;
  SpscRing<OperatorCommand, 1024>& commands;
  FaultRing& faults;
  SpscRing<LogRecord, 1024>& log;
  StateRing& state_samples;
  ThreadStats& stats;
  const std::atomic<bool>& stop;
};

class ServoLoop {
 public:
  ServoLoop(const model::Model& model, const robot::RobotConfig& robot, const controller::ControllerSettings& cs,
            const ServoLoopSettings& settings, drivers::RobotBus& bus, ServoLinks links);

  /// The thread body: period waits and ticks until links.stop. Then sends one damping command.
  void run();
  /// One servo period (start-up step before the nodes run). Real-time safe.
  void tick();

  std::int64_t ticks() const { return tick_; }
  const Supervisor& supervisor() const { return supervisor_; }
  /// Supervisor state at the end of the latest tick; safe from any thread (an atomic).
  SupervisorState published_state() const {
    return static_cast<SupervisorState>(published_state_.load(std::memory_order_relaxed));
  }
  std::uint64_t log_records_lost() const { return log_lost_.load(std::memory_order_relaxed); }
  /// StateRing pushes that found it full (the telemetry thread behind). Any thread.
  std::uint64_t state_samples_lost() const { return state_lost_.load(std::memory_order_relaxed); }
  /// Identical samples that make a stuck pressure sensor (0: check off).
  int stuck_samples() const { return pressure_check_.stuck_samples(); }

 private:
  void startup_step();
  void cyclic_step();
  void wait_for_command_stream(double t_s);
  const OperatorCommand* due_command(double t_s);
  void check_health(double t_s, drivers::NodeHealth const* nodes, HealthReport& h);
  void send(const SupervisorOutput& out);
  void restart_rebooted_nodes(const HealthReport& h, std::int64_t now_ns);
  void push_log(const ThocResult& tr);

  const robot::RobotConfig& robot_;
  controller::ControllerSettings cs_;
  ServoLoopSettings settings_;
  drivers::RobotBus& bus_;
  ServoLinks links_;
  controller::EstimationStage estimation_;
  controller::ServoStage servo_;
  Supervisor supervisor_;
  PressurePlausibility pressure_check_;
  std::array<int, robot::kNumHydraulicJoints> joint_node_{};  ///< hydraulic joint -> CAN-map node
  gait::GaitScheduler initial_gait_;
  controller::TorqueCommand damping_torque_;
  controller::ActuatorCommand act_;
  OperatorCommand cmd_;                  ///< the command taking effect this tick
  std::vector<bool> expect_;             ///< nodes waited for this cycle
  const std::vector<bool> expect_all_;   ///< every node (lockstep without a plant: probe them all)
  std::vector<std::uint64_t> emcy_seen_;
  std::vector<std::uint64_t> boots_seen_;  ///< per node, NodeHealth::reboots seen
  std::int64_t last_reboot_tick_ = -1;
  int reboot_node_ = -1;
  std::int64_t last_emcy_tick_ = -1;     ///< tick of the latest EMCY with an error code
  int emcy_node_ = -1;
  protocol::EmcyMsg emcy_{};
  std::int64_t tick_ = 0;                ///< SYNC count (daemon time = tick_ x period)
  std::int64_t reset_tick_ = -1;         ///< tick of the last controller (re)start
  bool running_ = false;                 ///< controller stages running (since reset_tick_)
  bool nodes_started_ = false;
  std::int64_t startup_since_ns_ = 0, last_nmt_ns_ = 0;
  std::int64_t last_cycle_start_ns_ = 0;  ///< monotonic start of the previous cyclic tick
  bool timed_stream_live_ = true;
  int mpc_failures_ = 0, thoc_failures_ = 0;
  std::int64_t last_mpc_status_tick_ = -1, last_thoc_status_tick_ = -1;
  std::uint64_t tx_full_seen_ = 0;
  std::int64_t last_tx_drop_tick_ = -1;
  std::array<std::uint64_t, 8> bus_off_seen_{};  ///< per bus, bus-off transitions seen
  std::uint64_t nonfinite_seen_ = 0;
  std::int64_t last_nonfinite_tick_ = -1;
  std::atomic<std::uint64_t> log_lost_{0}, state_lost_{0};  ///< written by the servo thread only
  std::uint64_t cmd_applied_ = 0;
  std::atomic<std::uint8_t> published_state_{0};  ///< SupervisorState after the latest tick
};

}  // namespace strider::daemon
