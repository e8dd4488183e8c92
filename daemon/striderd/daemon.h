#pragma once
// Daemon: striderd assembled from its configuration (config/striderd.yaml): the CAN buses and
// the RobotBus master, the controller stages in their rate groups (servo, THOC, MPC), and
// the telemetry / command thread (DDS intake, fault log, controller log, timing report).
//
// Lifecycle: Daemon d(config, options);  // loads everything, opens the buses (throws)
//            d.start();                  // starts the threads (real-time set-up, one warning)
//            ... d.request_stop() (signal handler safe) ...
//            d.join();                   // damps the valves, flushes logs, writes timing.json
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "control/controller/controller_settings.h"
#include "control/model/model.h"
#include "control/robot/robot_config.h"
#include "daemon/config/daemon_config.h"
#include "daemon/rt/release_signal.h"
#include "daemon/rt/triple_buffer.h"
#include "daemon/striderd/command_intake.h"
#include "daemon/striderd/exchange.h"
#include "daemon/striderd/log_record.h"
#include "daemon/striderd/realtime_liveness.h"
#include "daemon/striderd/thread_stats.h"
#include "drivers/can/can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/robot/robot_bus.h"

namespace strider::daemon {

class ServoLoop;
class ThocLoop;
class MpcLoop;
class TelemetryLoop;

/// Command-line overrides of the configuration.
struct DaemonOptions {
  std::string bus_uri;          ///< "" = config's bus
  std::string clock;            ///< "" = config's clock
  std::string log_dir;          ///< "" = config's log.dir
  bool timed_commands = false;  ///< lockstep: follow the operator stream's t_apply (test runner)
  bool dds = true;              ///< false: no DDS at all (tests without a command source)
  int dds_domain = -1;          ///< -1 = config's dds.domain_id
  std::string controller_yaml;  ///< "" = config's controller file
  std::string accept_sender;    ///< "" = commands from any sender; else only this sender_id (test runs)
  bool start_damped = false;    ///< nodes up -> damp, an operator stand stands up (the striderd CLI's default;
                                ///< false here stands up at once: in-process tests on a fresh plant)
};

/// Timing of the daemon's threads (report.json "timing").
struct DaemonTiming {
  LatencySummary servo_latency, thoc_latency, mpc_latency, servo_compute, thoc_compute, mpc_compute;
  std::uint64_t servo_overruns = 0, thoc_overruns = 0, mpc_overruns = 0;
  LatencySummary plan_age_us;
};

class Daemon {
 public:
  Daemon(const DaemonConfig& config, const DaemonOptions& options);
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  /// Start the threads. Prints one warning if real-time scheduling is not permitted.
  void start();
  /// Ask every thread to stop (async-signal-safe: one atomic store).
  void request_stop() { stop_.store(true, std::memory_order_relaxed); }
  bool stop_requested() const { return stop_.load(std::memory_order_relaxed); }
  /// Wait for the threads, damp the valves, flush the logs, write the timing report.
  void join();

  DaemonTiming timing() const;
  /// Kernel thread ids of servo, THOC, MPC (0 until started).
  std::array<int, 3> realtime_tids() const;
  /// The servo thread's counters and histograms (atomics: any thread may read them; tests take
  /// a phase's latency histogram as the difference of two reads).
  const ThreadStats& servo_stats() const { return servo_stats_; }
  /// Operator commands the intake received / rejected (any thread until join(); 0 without DDS).
  std::uint64_t commands_received() const;
  std::uint64_t commands_rejected() const;
  /// The real-time threads' heartbeat counters and the supervisor state (any thread; the
  /// systemd watchdog feeder in main).
  RealtimeHeartbeat heartbeat() const;
  /// Latest servo snapshot (single reader: the telemetry thread, or a test after join()).
  const ServoSnapshot& last_snapshot();
  const drivers::RobotBus& bus() const { return *robot_bus_; }
  std::string transport() const;
  const DaemonConfig& config() const { return config_; }
  /// Warnings printed at start (real-time set-up, security).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend class TelemetryLoop;
  void write_timing(const std::string& path) const;

  DaemonConfig config_;
  DaemonOptions options_;
  robot::RobotConfig robot_;
  controller::ControllerSettings cs_;
  model::Model model_;
  protocol::CanMap map_;
  std::vector<std::unique_ptr<can::CanBus>> buses_;
  std::vector<std::string> bus_uris_;
  std::unique_ptr<drivers::RobotBus> robot_bus_;

  // Buffers between the threads (exchange.h).
  TripleBuffer<ThocJob> thoc_job_;
  TripleBuffer<MpcJob> mpc_job_;
  TripleBuffer<MpcResult> mpc_result_;
  TripleBuffer<ThocResult> thoc_result_;
  TripleBuffer<ServoSnapshot> snapshot_;
  ReleaseSignal thoc_release_, mpc_release_;
  CompletionCounter thoc_done_, mpc_done_;
  SpscRing<OperatorCommand, 1024> commands_;
  FaultRing faults_;
  SpscRing<LogRecord, 1024> log_;
  StateRing state_samples_;
  ThreadStats servo_stats_, thoc_stats_, mpc_stats_;
  LatencyHistogram plan_age_us_;
  std::atomic<bool> stop_{false};

  std::unique_ptr<ServoLoop> servo_;
  std::unique_ptr<ThocLoop> thoc_;
  std::unique_ptr<MpcLoop> mpc_;
  std::unique_ptr<TelemetryLoop> telemetry_;
  std::vector<std::thread> threads_;
  std::vector<std::string> warnings_;
  bool joined_ = false;
};

}  // namespace strider::daemon
