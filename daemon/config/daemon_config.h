#pragma once
// striderd's configuration: config/striderd.yaml (documented defaults there). Which files
// describe the robot, controller and CAN map, the bus and clock, the rate groups' periods,
// priorities and CPUs, CAN timeouts, safety thresholds, operator command limits, DDS and
// logging. Loading is set-up code: it throws, never call it from a real-time thread.
#include <cstddef>
#include <string>

namespace strider::daemon {

/// Scheduling of one striderd thread.
struct ThreadSettings {
  int priority = 0;  ///< SCHED_FIFO priority 1..99; 0 = normal scheduling (SCHED_OTHER)
  int cpu = -1;      ///< CPU to pin the thread to; -1 = no affinity
};

struct DaemonConfig {
  std::string source;           ///< the file it was loaded from (as given)
  // Files (absolute, resolved against the YAML's directory).
  std::string robot_yaml;       ///< robot: robot/strider.yaml (names the URDF)
  std::string controller_yaml;  ///< controller: controller/default.yaml; "" = compiled defaults
  std::string can_map_yaml;     ///< can_map: can/can_map.yaml
  std::string bus_uri = "virtual:strider";  ///< bus: base URI, see protocol::bus_uri (virtual:NAME[?opts] or socketcan)
  std::string clock = "realtime";           ///< clock: realtime | lockstep

  // threads: rate groups (servo -> THOC -> MPC) and telemetry.
  double servo_period_s = 0.001;  ///< threads.servo.period_s, s (0.0005..0.005)
  int thoc_divider = 2;           ///< threads.thoc.divider (1..20): THOC every N servo ticks
  int mpc_divider = 10;           ///< threads.mpc.divider (1..100), a multiple of thoc_divider
  ThreadSettings servo{90, -1};   ///< threads.servo.priority / cpu
  ThreadSettings thoc{80, -1};    ///< threads.thoc.priority / cpu
  ThreadSettings mpc{70, -1};     ///< threads.mpc.priority / cpu
  ThreadSettings telemetry{0, -1};   ///< threads.telemetry.priority / cpu
  double telemetry_period_s = 0.01;  ///< threads.telemetry.period_s, s

  // realtime:
  bool lock_memory = true;                    ///< realtime.lock_memory (mlockall)
  std::size_t stack_prefault_bytes = 262144;  ///< realtime.stack_prefault_bytes, per real-time thread

  // can:
  double feedback_timeout_s = 0.0008;       ///< can.feedback_timeout_s, s: realtime wait for the TPDOs after SYNC (< servo period)
  double lockstep_reply_timeout_s = 2.0;    ///< can.lockstep_reply_timeout_s, s: lockstep wall-clock wait for the plant's replies
  double heartbeat_period_s = 0.02;         ///< can.heartbeat_period_s, s: controller heartbeat producer (50 Hz, docs/can-protocol.md)
  double node_heartbeat_timeout_s = 0.05;   ///< can.node_heartbeat_timeout_s, s
  double boot_timeout_s = 5.0;              ///< can.boot_timeout_s, s: wait for every node's boot-up / heartbeat

  // safety:
  int node_silent_periods = 3;          ///< safety.node_silent_periods: missing TPDOs before a node fault
  double imu_max_age_s = 0.005;         ///< safety.imu_max_age_s, s
  double max_abs_roll_pitch_rad = 0.8;  ///< safety.max_abs_roll_pitch_rad, rad
  double joint_limit_margin_rad = 0.05; ///< safety.joint_limit_margin_rad, rad: fault this far past a URDF limit
  int mpc_fail_ticks = 5;               ///< safety.mpc_fail_ticks: consecutive failed MPC solves tolerated (last good plan used)
  int thoc_fail_ticks = 10;             ///< safety.thoc_fail_ticks: consecutive failed THOC solves tolerated
  double pressure_margin_Pa = 2.0e6;    ///< safety.pressure_margin_Pa (optional), Pa: chamber pressure beyond [return, supply]
  double stuck_false_alarm_h = 1000.0;  ///< safety.stuck_false_alarm_h (optional), h: sizes the stuck-pressure check
  double stand_up_s = 0.05;             ///< safety.stand_up_s, s: double support after the controller starts (estimator
                                        ///< settling) before stepping in place: the controller's walk_start_s
  double stand_clear_s = 0.2;           ///< safety.stand_clear_s (optional), s: every damping fault clear this long before
                                        ///< an operator stand leaves damp

  // test_hooks (optional section; fault tests only, the daemon warns loudly when one is set):
  double inject_mpc_failure_from_s = -1.0;   ///< test_hooks.inject_mpc_failure_from_s: every MPC solve from this daemon time fails
  double inject_thoc_failure_from_s = -1.0;  ///< test_hooks.inject_thoc_failure_from_s: every THOC solve from then fails

  // command: accepted operator range.
  double max_vx_mps = 3.0;    ///< command.max_vx_mps, m/s
  double max_vy_mps = 0.6;    ///< command.max_vy_mps, m/s
  double max_wz_radps = 1.0;  ///< command.max_wz_radps, rad/s
  double deadman_s = 0.5;     ///< command.deadman_s, s

  // dds:
  bool dds_enabled = true;     ///< dds.enabled
  int dds_domain_id = 0;       ///< dds.domain_id (0..230)
  std::string dds_config_xml;  ///< dds.config: dds/loopback.xml (Cyclone XML); "" = Cyclone's default
  int dds_state_decimation = 2;  ///< dds.state_decimation: servo ticks per strider/state sample (2: 500 Hz)

  // log:
  std::string log_dir;  ///< log.dir: where the daemon writes its event log / CSV; "" = none
};

/// Loads and checks `path`: every key required and range-checked, unknown keys rejected,
/// files must exist (relative paths resolve against the YAML's directory). Throws
/// std::runtime_error "FILE: key.path: expected ..., got ..." (control/yaml/strict_yaml.h).
DaemonConfig load_daemon_config(const std::string& path);

/// The effective configuration, one "key.path: value" line per key, in file order
/// (striderd --check, start-up log).
std::string describe(const DaemonConfig& config);

}  // namespace strider::daemon
