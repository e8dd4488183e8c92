#pragma once
// Timing of one real-time thread: wakeup latency (actual wake - planned release), compute
// time per cycle, overruns (a cycle that did not finish before its next release), and its
// kernel thread id (tests check its allocation count by tid). Written by its thread only;
// read by the telemetry thread and at exit (atomics: well-defined concurrent reads).
#include <atomic>
#include <cstdint>

#include "daemon/rt/latency_histogram.h"

namespace strider::daemon {

struct ThreadStats {
  LatencyHistogram latency_us;
  LatencyHistogram compute_us;
  std::atomic<std::uint64_t> cycles{0};
  std::atomic<std::uint64_t> overruns{0};
  std::atomic<int> tid{0};
};

}  // namespace strider::daemon
