#pragma once
// HistogramWindow: the summary of what a LatencyHistogram recorded since the previous call
// (e.g. the last second, for strider/timing), from the difference of its bins. Held by a
// reader thread (telemetry); the histogram's writer is not disturbed. Not real-time (reads
// every bin, ~20k atomics).
#include <cstdint>
#include <vector>

#include "daemon/rt/latency_histogram.h"

namespace strider::daemon {

class HistogramWindow {
 public:
  HistogramWindow();
  /// p50 / p99 of the samples recorded since the previous advance() (the first call: since
  /// the start), bin upper edges in us; max_us is the upper edge of the highest occupied bin
  /// (the histogram keeps only its all-time exact maximum).
  LatencySummary advance(const LatencyHistogram& h);

 private:
  std::vector<std::uint32_t> seen_;  ///< bin counts at the previous advance()
  std::vector<std::uint32_t> diff_;
};

}  // namespace strider::daemon
