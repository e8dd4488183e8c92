#pragma once
// The telemetry / command thread (lowest priority, normal scheduling): every
// telemetry_period_s it takes operator commands from DDS strider/command, validates them
// (command_intake.h) and queues them for the servo thread; writes the fault events of the
// real-time threads to stderr, DDS_DIR/faults.log and DDS strider/faults; writes the
// controller log (LogRecord rows) to LOG_DIR/striderd.csv. It may block and allocate:
// nothing real-time waits for it (the rings are lock-free and drop when full, counted).
#include <cstdio>
#include <deque>
#include <memory>
#include <string>

#include "daemon/striderd/command_intake.h"
#include "daemon/striderd/log_record.h"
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

  std::uint64_t commands_received() const { return received_; }
  std::uint64_t commands_rejected() const { return rejected_; }

 private:
  void report_fault(const FaultEvent& e, const char* source);
  void write_log_row(const LogRecord& r);

  Daemon& d_;
  CommandLimits limits_;
  std::unique_ptr<dds::DdsDomain> domain_;
  std::unique_ptr<dds::CommandReader> reader_;
  std::unique_ptr<dds::FaultWriter> fault_writer_;
  std::deque<OperatorCommand> pending_;
  std::FILE* csv_ = nullptr;
  std::FILE* fault_log_ = nullptr;
  std::uint64_t received_ = 0, rejected_ = 0, ignored_ = 0;
};

}  // namespace strider::daemon
