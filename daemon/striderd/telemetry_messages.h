#pragma once
// What the telemetry thread publishes, built from what the real-time threads handed it:
// ServoSnapshot -> strider/state, LogRecord -> strider/controller, ThreadStats ->
// strider/timing. Pure conversions (no DDS calls), used by TelemetryLoop and its tests.
#include <cstdint>

#include "daemon/rt/histogram_window.h"
#include "daemon/striderd/exchange.h"
#include "daemon/striderd/log_record.h"
#include "daemon/striderd/thread_stats.h"
#include "daemon/telemetry/controller_state_msg.h"
#include "daemon/telemetry/daemon_timing_msg.h"
#include "daemon/telemetry/robot_state_msg.h"

namespace strider::daemon {

/// strider/state from a servo snapshot (t_publish_unix_ns left 0: stamped at the write).
dds::RobotStateMsg state_message(const ServoSnapshot& s);

/// strider/controller from a controller log row; delta f_c = f_total - f_mpc.
dds::ControllerStateMsg controller_message(const LogRecord& r);

/// One thread's strider/timing entry: totals and, through `latency` / `compute`, the window
/// since their previous use.
struct ThreadTimingWindows {
  HistogramWindow latency, compute;
};
dds::ThreadTimingMsg thread_timing_message(const ThreadStats& stats, ThreadTimingWindows& windows);

}  // namespace strider::daemon
