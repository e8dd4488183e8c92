#include "daemon/rt/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace strider::daemon {

void LatencyHistogram::record(double us) {
  if (!(us > 0.0)) us = 0.0;  // also maps NaN to 0
  const int b = us >= kMaxUs ? kMaxUs + 1 : static_cast<int>(us);
  bins_[b].fetch_add(1, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
  const auto ns = static_cast<std::uint64_t>(std::min(us, 1e12) * 1e3);
  std::uint64_t prev = max_ns_.load(std::memory_order_relaxed);
  while (ns > prev && !max_ns_.compare_exchange_weak(prev, ns, std::memory_order_relaxed)) {
  }
}

LatencySummary LatencyHistogram::summary() const {
  LatencySummary s;
  std::uint64_t total = 0;
  for (const auto& b : bins_) total += b.load(std::memory_order_relaxed);
  s.count = total;
  s.max_us = static_cast<double>(max_ns_.load(std::memory_order_relaxed)) * 1e-3;
  if (total == 0) return s;
  // Smallest bin upper edge with at least p of the samples at or below it (capped by the max).
  const auto rank = [&](double p) {
    const auto need = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(total)));
    std::uint64_t acc = 0;
    for (int i = 0; i <= kMaxUs + 1; ++i) {
      acc += bins_[i].load(std::memory_order_relaxed);
      if (acc >= need) return std::min(static_cast<double>(i + 1), s.max_us);
    }
    return s.max_us;
  };
  s.p50_us = rank(0.50);
  s.p99_us = rank(0.99);
  return s;
}

void LatencyHistogram::clear() {
  for (auto& b : bins_) b.store(0, std::memory_order_relaxed);
  count_.store(0, std::memory_order_relaxed);
  max_ns_.store(0, std::memory_order_relaxed);
}

}  // namespace strider::daemon
