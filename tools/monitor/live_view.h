#pragma once
// LiveView: strider-monitor's terminal page (80 x 24): mode, commanded against estimated
// velocity, height and attitude, foot forces, thread timing, the latest faults. Keeps the
// latest sample of each topic; render() is a pure function of that (tested without a
// terminal), the caller draws the lines.
#include <deque>
#include <string>
#include <vector>

#include "tools/monitor/telemetry_subscription.h"

namespace strider::monitor {

class LiveView {
 public:
  static constexpr int kWidth = 80;
  static constexpr int kHeight = 24;
  static constexpr int kFaultLines = 5;

  /// Folds one poll's samples in; wall_s is the caller's clock, for the receive rates.
  void update(const TelemetrySamples& s, double wall_s);
  /// kHeight lines, each at most kWidth - 1 characters (no wrap in an 80-column terminal).
  std::vector<std::string> render(const std::string& title) const;

 private:
  bool have_state_ = false, have_controller_ = false, have_timing_ = false;
  dds::RobotStateMsg state_;
  dds::ControllerStateMsg controller_;
  dds::DaemonTimingMsg timing_;
  std::deque<dds::FaultEventMsg> faults_;  ///< newest first, at most kFaultLines
  std::size_t fault_count_ = 0;
  // Receive rates over the last second of wall time.
  double rate_t0_s_ = -1.0;
  int state_n_ = 0, controller_n_ = 0;
  double state_hz_ = 0.0, controller_hz_ = 0.0;
};

/// Draws `lines` over the whole terminal (cursor home, each line cleared to its end).
void draw(const std::vector<std::string>& lines);

}  // namespace strider::monitor
