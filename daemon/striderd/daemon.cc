#include "daemon/striderd/daemon.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "control/controller/cascade_controller.h"
#include "control/controller/load_controller_settings.h"
#include "control/robot/load_robot_config.h"
#include "daemon/rt/thread_scheduling.h"
#include "daemon/striderd/rate_loops.h"
#include "daemon/striderd/servo_loop.h"
#include "daemon/striderd/telemetry_loop.h"
#include "daemon/telemetry/dds_security.h"
#include "drivers/can/open_can_bus.h"

namespace strider::daemon {
namespace {

DaemonConfig with_overrides(DaemonConfig c, const DaemonOptions& o) {
  if (!o.controller_yaml.empty()) c.controller_yaml = o.controller_yaml;
  if (o.dds_domain >= 0) c.dds_domain_id = o.dds_domain;
  if (!o.bus_uri.empty()) c.bus_uri = o.bus_uri;
  if (!o.clock.empty()) {
    if (o.clock != "realtime" && o.clock != "lockstep")
      throw std::invalid_argument("--clock: expected realtime or lockstep, got " + o.clock);
    c.clock = o.clock;
  }
  return c;
}

controller::ControllerSettings controller_settings(const DaemonConfig& c) {
  controller::ControllerSettings cs =
      c.controller_yaml.empty() ? controller::ControllerSettings{} : controller::load_controller_settings(c.controller_yaml);
  // The rates are striderd.yaml's (threads.*); the controller file's are replaced.
  cs.servo_period_s = c.servo_period_s;
  cs.thoc_divider = c.thoc_divider;
  cs.mpc_divider = c.mpc_divider;
  return cs;
}

}  // namespace

Daemon::Daemon(const DaemonConfig& config, const DaemonOptions& options)
    : config_(with_overrides(config, options)),
      options_(options),
      robot_(robot::load_robot_config(config_.robot_yaml)),
      cs_(controller_settings(config_)),
      model_(controller::load_controller_model(robot_)),
      map_(protocol::load_can_map(config_.can_map_yaml)) {
  const bool lockstep = config_.clock == "lockstep";
  if (options_.timed_commands && !lockstep) throw std::invalid_argument("--timed-commands needs --clock lockstep");

  std::vector<can::CanBus*> raw;
  for (int b = 0; b < static_cast<int>(map_.buses.size()); ++b) {
    bus_uris_.push_back(protocol::bus_uri(config_.bus_uri, map_, b));
    buses_.push_back(can::open_can_bus(bus_uris_.back()));
    raw.push_back(buses_.back().get());
  }
  drivers::RobotBusSettings rbs;
  rbs.heartbeat_period_s = config_.heartbeat_period_s;
  rbs.node_heartbeat_timeout_s = config_.node_heartbeat_timeout_s;
  robot_bus_ = std::make_unique<drivers::RobotBus>(map_, raw, rbs);

  ServoLoopSettings ss;
  ss.period_s = config_.servo_period_s;
  ss.thoc_divider = config_.thoc_divider;
  ss.mpc_divider = config_.mpc_divider;
  ss.lockstep = lockstep;
  ss.timed_commands = options_.timed_commands;
  ss.feedback_timeout_s = config_.feedback_timeout_s;
  ss.lockstep_reply_timeout_s = config_.lockstep_reply_timeout_s;
  ss.boot_timeout_s = config_.boot_timeout_s;
  ss.node_heartbeat_timeout_s = config_.node_heartbeat_timeout_s;
  ss.node_silent_periods = config_.node_silent_periods;
  ss.imu_max_age_s = config_.imu_max_age_s;
  ss.max_abs_roll_pitch_rad = config_.max_abs_roll_pitch_rad;
  ss.joint_limit_margin_rad = config_.joint_limit_margin_rad;
  ss.mpc_fail_ticks = config_.mpc_fail_ticks;
  ss.thoc_fail_ticks = config_.thoc_fail_ticks;
  ss.pressure_margin_Pa = config_.pressure_margin_Pa;
  ss.stuck_false_alarm_h = config_.stuck_false_alarm_h;
  ss.deadman_s = config_.deadman_s;
  ss.stand_up_s = config_.stand_up_s;
  ss.stand_clear_s = config_.stand_clear_s;
  ss.start_damped = options_.start_damped;
  ss.state_every = config_.dds_state_decimation;
  servo_ = std::make_unique<ServoLoop>(
      model_, robot_, cs_, ss, *robot_bus_,
      ServoLinks{thoc_job_, mpc_job_, thoc_result_, snapshot_, thoc_release_, mpc_release_, thoc_done_, commands_,
                 faults_, log_, state_samples_, servo_stats_, stop_});
  RateLoopTiming rt{config_.servo_period_s, config_.thoc_divider, config_.mpc_divider, lockstep,
                    4.0 * config_.lockstep_reply_timeout_s, config_.inject_mpc_failure_from_s,
                    config_.inject_thoc_failure_from_s};
  if (config_.inject_mpc_failure_from_s >= 0.0 || config_.inject_thoc_failure_from_s >= 0.0)
    std::fprintf(stderr, "striderd: WARNING: test hook active (%s test_hooks): MPC solves fail from t = %g s, THOC from %g s "
                 "(-1: never). Fault tests only, never on the robot.\n",
                 config_.source.c_str(), config_.inject_mpc_failure_from_s, config_.inject_thoc_failure_from_s);
  thoc_ = std::make_unique<ThocLoop>(model_, cs_, rt,
                                     ThocLoop::Links{thoc_job_, mpc_result_, thoc_result_, thoc_release_,
                                                     thoc_done_, mpc_done_, thoc_stats_, plan_age_us_, stop_});
  mpc_ = std::make_unique<MpcLoop>(model_, cs_, rt,
                                   MpcLoop::Links{mpc_job_, mpc_result_, mpc_release_, mpc_done_, mpc_stats_, stop_});
  telemetry_ = std::make_unique<TelemetryLoop>(*this);
  // Who may command the robot: say so loudly when anyone on the interfaces may.
  if (config_.dds_enabled && options_.dds) {
    const std::string w = dds::unsecured_warning(dds::inspect_dds_security(config_.dds_config_xml), config_.dds_config_xml);
    if (!w.empty()) {
      std::fputs(w.c_str(), stderr);
      warnings_.push_back(w);
    }
  }
}

Daemon::~Daemon() {
  if (!threads_.empty() && !joined_) {
    request_stop();
    join();
  }
}

std::string Daemon::transport() const {
  std::string s;
  for (const auto& u : bus_uris_) s += (s.empty() ? "" : ",") + u;
  return s;
}

void Daemon::start() {
  // Real-time set-up where permitted; one warning naming everything that was not.
  std::vector<std::string> problems;
  if (config_.lock_memory)
    if (std::string e = lock_process_memory(); !e.empty()) problems.push_back(e);
  std::atomic<int> ready{0};
  std::vector<std::string> thread_problems(4);
  // The same scheduling on both clocks: no real-time thread busy-waits (lockstep waits sleep
  // in ppoll, futex or 20-50 us naps), so fixed priorities cannot starve the plant, and they
  // keep the lockstep cycle short on a loaded host.
  const auto spawn = [&](const char* name, const ThreadSettings& ts, int index, auto body) {
    threads_.emplace_back([this, name, ts, index, body, &ready, &thread_problems] {
      set_thread_name(name);
      const SchedulingRequest req{ts.priority, ts.cpu, config_.stack_prefault_bytes};
      thread_problems[index] = apply_thread_scheduling(req);
      ready.fetch_add(1);
      body();
    });
  };
  spawn("strider-mpc", config_.mpc, 2, [this] { mpc_->run(); });
  spawn("strider-thoc", config_.thoc, 1, [this] { thoc_->run(); });
  spawn("strider-servo", config_.servo, 0, [this] { servo_->run(); });
  spawn("strider-telem", config_.telemetry, 3, [this] { telemetry_->run(); });
  while (ready.load() < 4) std::this_thread::yield();
  const char* names[4] = {"servo", "thoc", "mpc", "telemetry"};
  for (int i = 0; i < 4; ++i)
    if (!thread_problems[i].empty()) problems.push_back(std::string(names[i]) + ": " + thread_problems[i]);
  if (!problems.empty()) {
    std::string w = "striderd: warning: real-time scheduling not available, running with normal scheduling (";
    for (std::size_t i = 0; i < problems.size(); ++i) w += (i ? "; " : "") + problems[i];
    w += "). Timing will not be deterministic; see docs/daemon.md.";
    std::fprintf(stderr, "%s\n", w.c_str());
    warnings_.push_back(w);
  }
}

void Daemon::join() {
  if (joined_) return;
  request_stop();
  thoc_release_.stop();
  mpc_release_.stop();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  joined_ = true;
  telemetry_->step();  // everything still in the rings
  telemetry_.reset();  // closes and flushes the logs
  const std::string& dir = options_.log_dir.empty() ? config_.log_dir : options_.log_dir;
  if (!dir.empty()) write_timing(dir + "/timing.json");
}

DaemonTiming Daemon::timing() const {
  DaemonTiming t;
  t.servo_latency = servo_stats_.latency_us.summary();
  t.thoc_latency = thoc_stats_.latency_us.summary();
  t.mpc_latency = mpc_stats_.latency_us.summary();
  t.servo_compute = servo_stats_.compute_us.summary();
  t.thoc_compute = thoc_stats_.compute_us.summary();
  t.mpc_compute = mpc_stats_.compute_us.summary();
  t.servo_overruns = servo_stats_.overruns.load();
  t.thoc_overruns = thoc_stats_.overruns.load();
  t.mpc_overruns = mpc_stats_.overruns.load();
  t.plan_age_us = plan_age_us_.summary();
  return t;
}

std::uint64_t Daemon::commands_received() const { return telemetry_ ? telemetry_->commands_received() : 0; }
std::uint64_t Daemon::commands_rejected() const { return telemetry_ ? telemetry_->commands_rejected() : 0; }

std::array<int, 3> Daemon::realtime_tids() const {
  return {servo_stats_.tid.load(), thoc_stats_.tid.load(), mpc_stats_.tid.load()};
}

RealtimeHeartbeat Daemon::heartbeat() const {
  RealtimeHeartbeat h;
  h.servo_cycles = servo_stats_.cycles.load(std::memory_order_relaxed);
  h.thoc_cycles = thoc_stats_.cycles.load(std::memory_order_relaxed);
  h.mpc_cycles = mpc_stats_.cycles.load(std::memory_order_relaxed);
  h.thoc_released = thoc_release_.latest();
  h.thoc_done = thoc_done_.last();
  h.mpc_released = mpc_release_.latest();
  h.mpc_done = mpc_done_.last();
  h.state = servo_->published_state();
  return h;
}

const ServoSnapshot& Daemon::last_snapshot() { return snapshot_.read(); }

void Daemon::write_timing(const std::string& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "striderd: %s: cannot write the timing report\n", path.c_str());
    return;
  }
  const DaemonTiming t = timing();
  const auto hist = [&](const char* name, const LatencySummary& s, double scale, bool comma) {
    std::fprintf(f, "  \"%s\": {\"count\": %llu, \"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}%s\n", name,
                 static_cast<unsigned long long>(s.count), s.p50_us * scale, s.p99_us * scale, s.max_us * scale,
                 comma ? "," : "");
  };
  std::fprintf(f, "{\n  \"clock\": \"%s\",\n  \"transport\": \"%s\",\n", config_.clock.c_str(), transport().c_str());
  hist("servo_latency_us", t.servo_latency, 1.0, true);
  hist("thoc_latency_us", t.thoc_latency, 1.0, true);
  hist("mpc_latency_us", t.mpc_latency, 1.0, true);
  hist("servo_compute_us", t.servo_compute, 1.0, true);
  hist("thoc_compute_us", t.thoc_compute, 1.0, true);
  hist("mpc_compute_us", t.mpc_compute, 1.0, true);
  hist("mpc_plan_age_ms", t.plan_age_us, 1e-3, true);
  const drivers::RobotBusCounters& c = robot_bus_->counters();
  std::fprintf(f,
               "  \"overruns\": {\"servo\": %llu, \"thoc\": %llu, \"mpc\": %llu},\n"
               "  \"cycles\": {\"servo\": %llu, \"thoc\": %llu, \"mpc\": %llu},\n"
               "  \"bus\": {\"cycles\": %llu, \"incomplete_cycles\": %llu, \"unknown_frames\": %llu, "
               "\"rejected_frames\": %llu, \"tx_no_buffer\": %llu, \"tx_errors\": %llu},\n"
               "  \"log_records_lost\": %llu,\n  \"fault_events_lost\": %llu\n}\n",
               static_cast<unsigned long long>(t.servo_overruns), static_cast<unsigned long long>(t.thoc_overruns),
               static_cast<unsigned long long>(t.mpc_overruns),
               static_cast<unsigned long long>(servo_stats_.cycles.load()),
               static_cast<unsigned long long>(thoc_stats_.cycles.load()),
               static_cast<unsigned long long>(mpc_stats_.cycles.load()),
               static_cast<unsigned long long>(c.cycles), static_cast<unsigned long long>(c.incomplete_cycles),
               static_cast<unsigned long long>(c.unknown_frames), static_cast<unsigned long long>(c.rejected.errors()),
               static_cast<unsigned long long>(c.tx_no_buffer), static_cast<unsigned long long>(c.tx_errors),
               static_cast<unsigned long long>(servo_->log_records_lost()),
               static_cast<unsigned long long>(servo_->supervisor().lost_events()));
  std::fclose(f);
}

}  // namespace strider::daemon
