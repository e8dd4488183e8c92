#pragma once
// cyclictest-style wakeup latency of the servo thread's period wait (`striderd --check`):
// one thread at the servo's SCHED_FIFO priority and CPU (threads.servo.*) sleeps to absolute
// CLOCK_MONOTONIC deadlines every servo period, exactly as ServoLoop::run does, and records
// wake - deadline in 1 us bins (cyclictest -m -p PRIO -i PERIOD_US -h). Set-up code; runs
// for `duration_s` (default 10 s).
#include <memory>
#include <string>

#include "daemon/check/check_report.h"
#include "daemon/rt/latency_histogram.h"

namespace strider::daemon::check {

struct WakeupLatencySettings {
  double period_s = 0.001;     ///< threads.servo.period_s
  int priority = 90;           ///< threads.servo.priority (0 = normal scheduling)
  int cpu = -1;                ///< threads.servo.cpu
  double duration_s = 10.0;    ///< --check-duration
  double limit_us = 200.0;     ///< fail above this maximum: the servo's slack (period - can.feedback_timeout_s)
  std::size_t prefault_stack_bytes = 262144;
};

struct WakeupLatencyResult {
  std::unique_ptr<LatencyHistogram> hist = std::make_unique<LatencyHistogram>();
  double min_us = 0.0, avg_us = 0.0;
  std::string scheduling;  ///< "" = as requested, else what failed (normal scheduling used)
};

/// Measures (blocks for settings.duration_s).
WakeupLatencyResult measure_wakeup_latency(const WakeupLatencySettings& settings);

/// The "latency" item: p50 / p99 / max against settings.limit_us, histogram in the detail.
CheckItem judge_wakeup_latency(const WakeupLatencySettings& settings, const WakeupLatencyResult& r);

}  // namespace strider::daemon::check
