#include "daemon/config/daemon_config.h"

#include <filesystem>

#include "control/yaml/strict_yaml.h"

namespace strider::daemon {
namespace {

// Fixed by the CAN nodes (docs/can-protocol.md, HEARTBEAT): they send theirs at 50 Hz and go
// fail-safe when the controller's is missing for 50 ms (their consumer time).
constexpr double kNodeHeartbeatPeriod_s = 0.02;
constexpr double kNodeConsumerTime_s = 0.05;

using yaml::number_text;

/// priority / cpu of one thread; real-time threads need a SCHED_FIFO priority (1..99).
ThreadSettings read_thread(yaml::MapReader& r, int min_priority) {
  ThreadSettings t;
  t.priority = r.integer("priority", min_priority, 99);
  t.cpu = r.integer("cpu", -1, 1023);  // CPU_SETSIZE = 1024
  return t;
}

/// Rate-monotonic order: `faster` must preempt the thread read from `r` (key "priority").
void check_below(const yaml::MapReader& r, const ThreadSettings& t, const ThreadSettings& faster, const char* name) {
  if (t.priority >= faster.priority)
    r.fail("priority", "expected a priority below threads." + std::string(name) + ".priority = " +
                           std::to_string(faster.priority) + " (a faster thread preempts a slower one), got " +
                           std::to_string(t.priority));
}

void read_threads(yaml::MapReader threads, DaemonConfig& c) {
  yaml::MapReader servo = threads.map("servo");
  c.servo_period_s = servo.number("period_s", 0.0005, 0.005, "a servo period in [0.0005, 0.005] s");
  c.servo = read_thread(servo, 1);
  servo.finish();

  yaml::MapReader thoc = threads.map("thoc");
  c.thoc_divider = thoc.integer("divider", 1, 20);
  c.thoc = read_thread(thoc, 1);
  check_below(thoc, c.thoc, c.servo, "servo");
  thoc.finish();

  yaml::MapReader mpc = threads.map("mpc");
  c.mpc_divider = mpc.integer("divider", 1, 100);
  if (c.mpc_divider % c.thoc_divider != 0)
    mpc.fail("divider", "expected a multiple of threads.thoc.divider = " + std::to_string(c.thoc_divider) +
                            " (an MPC update starts on a THOC tick), got " + std::to_string(c.mpc_divider));
  c.mpc = read_thread(mpc, 1);
  check_below(mpc, c.mpc, c.thoc, "thoc");
  mpc.finish();

  yaml::MapReader telemetry = threads.map("telemetry");
  c.telemetry_period_s = telemetry.number("period_s", 0.001, 1.0, "a telemetry period in [0.001, 1] s");
  c.telemetry = read_thread(telemetry, 0);
  check_below(telemetry, c.telemetry, c.mpc, "mpc");
  telemetry.finish();
  threads.finish();
}

void read_can(yaml::MapReader can, DaemonConfig& c) {
  c.feedback_timeout_s = can.number("feedback_timeout_s", 0.0001, 0.005, "a wait in [0.0001, 0.005] s");
  if (c.feedback_timeout_s >= c.servo_period_s)
    can.fail("feedback_timeout_s", "expected a wait < threads.servo.period_s = " + number_text(c.servo_period_s) +
                                       " s (the servo tick must still compute and send), got " +
                                       number_text(c.feedback_timeout_s));
  c.lockstep_reply_timeout_s = can.number("lockstep_reply_timeout_s", 0.01, 60.0, "a wait in [0.01, 60] s");
  c.heartbeat_period_s = can.number("heartbeat_period_s", yaml::Range{0.001, kNodeConsumerTime_s, false, true},
                                    "a period in [0.001, 0.05) s (below the nodes' 50 ms consumer time)");
  c.node_heartbeat_timeout_s =
      can.number("node_heartbeat_timeout_s", yaml::Range{kNodeHeartbeatPeriod_s, 10.0, true, false},
                 "a timeout in (0.02, 10] s (longer than the nodes' 20 ms heartbeat period)");
  c.boot_timeout_s = can.number("boot_timeout_s", 0.1, 60.0, "a wait in [0.1, 60] s");
  can.finish();
}

void read_safety(yaml::MapReader safety, DaemonConfig& c) {
  c.node_silent_periods = safety.integer("node_silent_periods", 1, 100);
  c.imu_max_age_s = safety.number("imu_max_age_s", 0.001, 0.1, "an age in [0.001, 0.1] s");
  c.max_abs_roll_pitch_rad = safety.number("max_abs_roll_pitch_rad", yaml::Range{0.0, 1.5, true, false},
                                           "an angle in (0, 1.5] rad");
  c.joint_limit_margin_rad = safety.number("joint_limit_margin_rad", 0.0, 0.5, "a margin in [0, 0.5] rad");
  c.mpc_fail_ticks = safety.integer("mpc_fail_ticks", 0, 100);
  c.thoc_fail_ticks = safety.integer("thoc_fail_ticks", 0, 100);
  c.stand_up_s = safety.number("stand_up_s", 0.0, 10.0, "a duration in [0, 10] s");
  c.stand_clear_s = safety.optional_number("stand_clear_s", 0.0, 10.0, "a duration in [0, 10] s", c.stand_clear_s);
  c.pressure_margin_Pa = safety.optional_number("pressure_margin_Pa", 0.0, 20e6, "a margin in [0, 20e6] Pa", c.pressure_margin_Pa);
  c.stuck_false_alarm_h =
      safety.optional_number("stuck_false_alarm_h", 1.0, 1e7, "an interval in [1, 1e7] h", c.stuck_false_alarm_h);
  safety.finish();
}

void read_command(yaml::MapReader command, DaemonConfig& c) {
  // Upper bounds: the scenario runner's command range (tools/scenario/scenario.cc).
  c.max_vx_mps = command.number("max_vx_mps", yaml::Range{0.0, 4.0, true, false}, "a speed in (0, 4] m/s");
  c.max_vy_mps = command.number("max_vy_mps", yaml::Range{0.0, 2.0, true, false}, "a speed in (0, 2] m/s");
  c.max_wz_radps = command.number("max_wz_radps", yaml::Range{0.0, 3.0, true, false}, "a yaw rate in (0, 3] rad/s");
  c.deadman_s = command.number("deadman_s", 0.05, 10.0, "a timeout in [0.05, 10] s");
  if (c.deadman_s <= c.telemetry_period_s)
    command.fail("deadman_s", "expected more than threads.telemetry.period_s = " + number_text(c.telemetry_period_s) +
                                  " s (commands are taken in once per telemetry period), got " + number_text(c.deadman_s));
  command.finish();
}

/// socketcan, socketcan:IFACE (one-bus maps) or virtual:NAME[?options] (protocol::bus_uri).
void check_bus_uri(const yaml::MapReader& root, const std::string& uri) {
  const bool socketcan = uri == "socketcan" || (uri.rfind("socketcan:", 0) == 0 && uri.size() > 10);
  const bool virt = uri.rfind("virtual:", 0) == 0 && uri.size() > 8 && uri[8] != '?';
  if (!socketcan && !virt)
    root.fail("bus", "expected virtual:NAME[?options] or socketcan[:IFACE] (protocol::bus_uri), got '" + uri + "'");
}

}  // namespace

DaemonConfig load_daemon_config(const std::string& path) {
  yaml::MapReader root = yaml::YamlFile::load(path).root();
  DaemonConfig c;
  c.source = path;
  c.robot_yaml = root.existing_file("robot", "an existing robot YAML file");
  c.controller_yaml = root.existing_file("controller", "an existing controller settings file or \"\"", true);
  c.can_map_yaml = root.existing_file("can_map", "an existing CAN map file");
  c.bus_uri = root.string("bus");
  check_bus_uri(root, c.bus_uri);
  c.clock = root.one_of("clock", {"realtime", "lockstep"});
  read_threads(root.map("threads"), c);

  yaml::MapReader rt = root.map("realtime");
  c.lock_memory = rt.boolean("lock_memory");
  // At most the default 8 MiB thread stack: prefaulting past it would fault the guard page.
  c.stack_prefault_bytes = rt.integer<std::size_t>("stack_prefault_bytes", 0, 8u << 20);
  rt.finish();

  read_can(root.map("can"), c);
  read_safety(root.map("safety"), c);
  read_command(root.map("command"), c);
  if (root.has("test_hooks")) {
    yaml::MapReader hooks = root.map("test_hooks");
    c.inject_mpc_failure_from_s =
        hooks.optional_number("inject_mpc_failure_from_s", -1.0, 1e9, "a daemon time >= 0 s (or -1: off)", -1.0);
    c.inject_thoc_failure_from_s =
        hooks.optional_number("inject_thoc_failure_from_s", -1.0, 1e9, "a daemon time >= 0 s (or -1: off)", -1.0);
    hooks.finish();
  }

  yaml::MapReader dds = root.map("dds");
  c.dds_enabled = dds.boolean("enabled");
  c.dds_domain_id = dds.integer("domain_id", 0, 230);  // DDSI ports 7400 + 250 * id stay below 65536
  c.dds_config_xml = dds.existing_file("config", "an existing Cyclone DDS XML file or \"\"", true);
  c.dds_state_decimation = dds.integer("state_decimation", 1, 1000);  // 1 kHz .. 1 Hz at the default servo rate
  dds.finish();

  yaml::MapReader log = root.map("log");
  c.log_dir = log.resolved_path("dir", true);  // created at start-up when missing
  std::error_code ec;
  if (!c.log_dir.empty() && std::filesystem::exists(c.log_dir, ec) && !std::filesystem::is_directory(c.log_dir, ec))
    log.fail("dir", "expected a directory or \"\", got " + c.log_dir + " (not a directory)");
  log.finish();
  root.finish();
  return c;
}

std::string describe(const DaemonConfig& c) {
  std::string out;
  const auto line = [&out](const char* key, const std::string& value) {
    out.append(key).append(": ").append(value.empty() ? "\"\"" : value).append("\n");
  };
  const auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  const auto thread = [&](const char* name, const ThreadSettings& t) {
    line((std::string("threads.") + name + ".priority").c_str(), std::to_string(t.priority));
    line((std::string("threads.") + name + ".cpu").c_str(), std::to_string(t.cpu));
  };
  line("source", c.source);
  line("robot", c.robot_yaml);
  line("controller", c.controller_yaml);
  line("can_map", c.can_map_yaml);
  line("bus", c.bus_uri);
  line("clock", c.clock);
  line("threads.servo.period_s", number_text(c.servo_period_s));
  thread("servo", c.servo);
  line("threads.thoc.divider", std::to_string(c.thoc_divider));
  thread("thoc", c.thoc);
  line("threads.mpc.divider", std::to_string(c.mpc_divider));
  thread("mpc", c.mpc);
  line("threads.telemetry.period_s", number_text(c.telemetry_period_s));
  thread("telemetry", c.telemetry);
  line("realtime.lock_memory", flag(c.lock_memory));
  line("realtime.stack_prefault_bytes", std::to_string(c.stack_prefault_bytes));
  line("can.feedback_timeout_s", number_text(c.feedback_timeout_s));
  line("can.lockstep_reply_timeout_s", number_text(c.lockstep_reply_timeout_s));
  line("can.heartbeat_period_s", number_text(c.heartbeat_period_s));
  line("can.node_heartbeat_timeout_s", number_text(c.node_heartbeat_timeout_s));
  line("can.boot_timeout_s", number_text(c.boot_timeout_s));
  line("safety.node_silent_periods", std::to_string(c.node_silent_periods));
  line("safety.imu_max_age_s", number_text(c.imu_max_age_s));
  line("safety.max_abs_roll_pitch_rad", number_text(c.max_abs_roll_pitch_rad));
  line("safety.joint_limit_margin_rad", number_text(c.joint_limit_margin_rad));
  line("safety.mpc_fail_ticks", std::to_string(c.mpc_fail_ticks));
  line("safety.thoc_fail_ticks", std::to_string(c.thoc_fail_ticks));
  line("safety.stand_up_s", number_text(c.stand_up_s));
  line("safety.stand_clear_s", number_text(c.stand_clear_s));
  line("safety.pressure_margin_Pa", number_text(c.pressure_margin_Pa));
  line("safety.stuck_false_alarm_h", number_text(c.stuck_false_alarm_h));
  if (c.inject_mpc_failure_from_s >= 0.0) line("test_hooks.inject_mpc_failure_from_s", number_text(c.inject_mpc_failure_from_s));
  if (c.inject_thoc_failure_from_s >= 0.0) line("test_hooks.inject_thoc_failure_from_s", number_text(c.inject_thoc_failure_from_s));
  line("command.max_vx_mps", number_text(c.max_vx_mps));
  line("command.max_vy_mps", number_text(c.max_vy_mps));
  line("command.max_wz_radps", number_text(c.max_wz_radps));
  line("command.deadman_s", number_text(c.deadman_s));
  line("dds.enabled", flag(c.dds_enabled));
  line("dds.domain_id", std::to_string(c.dds_domain_id));
  line("dds.config", c.dds_config_xml);
  line("dds.state_decimation", std::to_string(c.dds_state_decimation));
  line("log.dir", c.log_dir);
  return out;
}

}  // namespace strider::daemon
