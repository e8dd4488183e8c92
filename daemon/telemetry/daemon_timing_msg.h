#pragma once
// DaemonTimingMsg: striderd's thread timing as carried on DDS "strider/timing" (IDL
// strider_msgs::DaemonTiming). Plain fixed-size data, no DDS types.
#include <cstdint>

namespace strider::dds {

/// p50 / p99 / max of a latency histogram, us (IDL HistogramSummary).
struct HistogramSummaryMsg {
  std::uint64_t count = 0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

/// One real-time thread: totals since start and the last timing window (IDL ThreadTiming).
struct ThreadTimingMsg {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  HistogramSummaryMsg latency_us, compute_us;                ///< since start
  HistogramSummaryMsg latency_window_us, compute_window_us;  ///< last window_s only
};

/// One timing sample (1 Hz wall clock).
struct DaemonTimingMsg {
  double t_s = 0.0;                    ///< daemon time, s
  std::int64_t t_publish_unix_ns = 0;  ///< CLOCK_REALTIME at publish, ns
  double window_s = 0.0;               ///< wall time the window summaries cover, s
  ThreadTimingMsg servo, thoc, mpc;
  std::uint64_t state_samples_dropped = 0;
  std::uint64_t log_records_dropped = 0;
};

}  // namespace strider::dds
