#pragma once
// The telemetry / command thread (lowest priority, normal scheduling): every
// telemetry_period_s it takes operator commands from DDS strider/command, validates them
// (command_intake.h) and queues them for the servo thread; writes the fault events of the
// real-time threads to stderr, LOG_DIR/faults.log and DDS strider/faults; publishes every
// queued servo snapshot on strider/state and every controller log row on strider/controller
// (and writes it to LOG_DIR/striderd.csv); publishes strider/timing once a second. The only
// thread that calls DDS. It may block and allocate: nothing real-time waits for it (the rings
// are lock-free and drop when full, counted; docs/telemetry.md).
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>

#include "daemon/striderd/command_intake.h"
#include "daemon/striderd/log_record.h"
#include "daemon/striderd/telemetry_messages.h"
#include "daemon/supervisor/operator_command.h"
#include "daemon/supervisor/supervisor.h"
#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"


namespace strider::daemon {

class Daemon;

class TelemetryLoop {
 public:
  /// Opens DDS (if enabled) and the log files (throws naming the file on error).
  explicit TelemetryLoop(Daemon& d);
  ~TelemetryLoop();
  /// Thread body until the daemon stops; then drains every ring and flushes.
  void run();
  /// One pass (also the final drain). Not real-time.
  void step();

  /// Counters of the command intake; any thread (atomics written by the telemetry thread).
  std::uint64_t commands_received() const { return received_.load(std::memory_order_relaxed); }
  std::uint64_t commands_rejected() const { return rejected_.load(std::memory_order_relaxed); }
  /// Rejected commands counted but not reported one by one (the flood limit).
  std::uint64_t rejects_unreported() const { return rejects_unreported_.load(std::memory_order_relaxed); }

  /// command_rejected events reported one by one per second; the rest of a flood are counted
  /// and reported as one summary event per second (strider/faults is reliable, keep-all and
  /// transient-local: every event stays in the writer's history).
  static constexpr int kRejectReportsPerS = 10;

 private:
  void report_fault(const FaultEvent& e, const char* source);
  void write_log_row(const LogRecord& r);
  void publish_timing();
  void report_rejected(const char* why);
  void flush_reject_window(std::int64_t now_ns);

  Daemon& d_;
  CommandLimits limits_;
  std::unique_ptr<dds::DdsDomain> domain_;
  std::unique_ptr<dds::CommandReader> reader_;
  std::unique_ptr<dds::FaultWriter> fault_writer_;
  std::unique_ptr<dds::StateWriter> state_writer_;
  std::unique_ptr<dds::ControllerWriter> controller_writer_;
  std::unique_ptr<dds::TimingWriter> timing_writer_;
  ThreadTimingWindows servo_windows_, thoc_windows_, mpc_windows_;
  std::int64_t last_timing_ns_ = 0;     ///< monotonic time of the last strider/timing sample
  std::deque<OperatorCommand> pending_;
  std::FILE* csv_ = nullptr;
  std::FILE* fault_log_ = nullptr;
  std::atomic<std::uint64_t> received_{0}, rejected_{0}, rejects_unreported_{0};
  std::uint64_t ignored_ = 0;
  std::int64_t reject_window_ns_ = 0;    ///< start of the current one-second reject window
  int rejects_in_window_ = 0;            ///< rejects seen in it (reported up to kRejectReportsPerS)
};

}  // namespace strider::daemon
