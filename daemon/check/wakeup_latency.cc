#include "daemon/check/wakeup_latency.h"

#include <cmath>
#include <cstdio>
#include <thread>

#include "daemon/rt/monotonic_clock.h"
#include "daemon/rt/thread_scheduling.h"

namespace strider::daemon::check {

WakeupLatencyResult measure_wakeup_latency(const WakeupLatencySettings& s) {
  WakeupLatencyResult r;
  std::thread th([&] {
    set_thread_name("strider-check");
    r.scheduling = apply_thread_scheduling({s.priority, s.cpu, s.prefault_stack_bytes});
    const std::int64_t period_ns = std::llround(s.period_s * 1e9);
    const auto n = static_cast<std::int64_t>(std::ceil(s.duration_s / s.period_s));
    double min_us = 1e18, sum_us = 0.0;
    std::int64_t next = monotonic_ns();
    for (std::int64_t k = 0; k < n; ++k) {
      next += period_ns;
      sleep_until_ns(next);
      const std::int64_t woke = monotonic_ns();
      const double us = 1e-3 * static_cast<double>(woke - next);
      r.hist->record(us);
      min_us = std::min(min_us, us);
      sum_us += us;
      if (woke > next + period_ns) next = woke - (woke - next) % period_ns;  // missed periods: keep the phase
    }
    r.min_us = n > 0 ? min_us : 0.0;
    r.avg_us = n > 0 ? sum_us / static_cast<double>(r.hist->count()) : 0.0;
  });
  th.join();
  return r;
}

CheckItem judge_wakeup_latency(const WakeupLatencySettings& s, const WakeupLatencyResult& r) {
  CheckItem it{"latency", Status::kPass, true, "", ""};
  const LatencySummary sum = r.hist->summary();
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "\"samples\": %llu, \"period_us\": %.0f, \"priority\": %d, \"cpu\": %d, \"duration_s\": %.3g, "
                "\"min_us\": %.1f, \"avg_us\": %.1f, \"p50_us\": %.0f, \"p99_us\": %.0f, \"max_us\": %.1f, "
                "\"limit_us\": %.0f, \"overflow\": %llu, \"scheduling\": ",
                static_cast<unsigned long long>(sum.count), s.period_s * 1e6, s.priority, s.cpu, s.duration_s,
                r.min_us, r.avg_us, sum.p50_us, sum.p99_us, sum.max_us, s.limit_us,
                static_cast<unsigned long long>(r.hist->bin(LatencyHistogram::kMaxUs + 1)));
  it.detail = buf + json_string(r.scheduling.empty() ? "as configured" : r.scheduling) + ", \"histogram_us\": [";
  bool first = true;
  for (int b = 0; b <= LatencyHistogram::kMaxUs; ++b)
    if (const auto c = r.hist->bin(b); c > 0) {
      it.detail += first ? "[" : ", [";
      it.detail += std::to_string(b) + ", " + std::to_string(c) + "]";
      first = false;
    }
  it.detail += "]";
  std::snprintf(buf, sizeof buf, "wakeup latency over %.3g s at %.0f us period, %s: p50 %.0f us, p99 %.0f us, max %.0f us (limit %.0f us)",
                s.duration_s, s.period_s * 1e6,
                r.scheduling.empty() ? ("SCHED_FIFO " + std::to_string(s.priority)).c_str() : "normal scheduling",
                sum.p50_us, sum.p99_us, sum.max_us, s.limit_us);
  it.reason = buf;
  if (!r.scheduling.empty()) it.reason += " [" + r.scheduling + "]";
  if (sum.max_us > s.limit_us) {
    it.status = Status::kFail;
    it.reason += ": the maximum eats the servo's slack (threads.servo.period_s - can.feedback_timeout_s); "
                 "PREEMPT_RT, isolated CPUs and BIOS settings (docs/deployment.md)";
  }
  return it;
}

}  // namespace strider::daemon::check
