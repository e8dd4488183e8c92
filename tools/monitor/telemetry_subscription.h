#pragma once
// TelemetrySubscription: one DDS participant with a reader on each strider telemetry topic
// (state, controller, timing, faults), as every strider-monitor view uses them.
#include <memory>
#include <vector>

#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"

namespace strider::monitor {

/// What one poll() took, oldest first per topic.
struct TelemetrySamples {
  std::vector<dds::RobotStateMsg> state;
  std::vector<dds::ControllerStateMsg> controller;
  std::vector<dds::DaemonTimingMsg> timing;
  std::vector<dds::FaultEventMsg> faults;
  bool empty() const { return state.empty() && controller.empty() && timing.empty() && faults.empty(); }
};

class TelemetrySubscription {
 public:
  /// history_depth: per-writer samples kept on the keep-last topics between polls (1: only the
  /// latest, enough for a view; a recorder polling every few ms keeps 1000 = 2 s of state).
  /// Throws std::runtime_error (DDS set-up).
  TelemetrySubscription(const dds::DdsSettings& settings, int history_depth);

  /// Takes everything received since the last poll into `out` (cleared first). Never blocks.
  void poll(TelemetrySamples& out);
  /// striderd's state writer is matched (the daemon is up on this domain).
  bool daemon_seen() const { return state_->matched_writers() > 0; }

 private:
  std::unique_ptr<dds::DdsDomain> domain_;
  std::unique_ptr<dds::StateReader> state_;
  std::unique_ptr<dds::ControllerReader> controller_;
  std::unique_ptr<dds::TimingReader> timing_;
  std::unique_ptr<dds::FaultReader> faults_;
};

}  // namespace strider::monitor
