#include "daemon/rt/histogram_window.h"

#include <cmath>

namespace strider::daemon {

HistogramWindow::HistogramWindow()
    : seen_(LatencyHistogram::kMaxUs + 2, 0u), diff_(LatencyHistogram::kMaxUs + 2, 0u) {}

LatencySummary HistogramWindow::advance(const LatencyHistogram& h) {
  LatencySummary s;
  const int n = LatencyHistogram::kMaxUs + 2;
  int highest = -1;
  for (int i = 0; i < n; ++i) {
    const std::uint32_t now = static_cast<std::uint32_t>(h.bin(i));
    diff_[i] = now - seen_[i];  // unsigned: correct across wrap-around of a 32-bit bin
    seen_[i] = now;
    s.count += diff_[i];
    if (diff_[i] != 0) highest = i;
  }
  if (s.count == 0) return s;
  s.max_us = static_cast<double>(highest + 1);
  // Smallest bin upper edge with at least p of the window's samples at or below it.
  const auto rank = [&](double p) {
    const auto need = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(s.count)));
    std::uint64_t acc = 0;
    for (int i = 0; i < n; ++i) {
      acc += diff_[i];
      if (acc >= need) return static_cast<double>(i + 1);
    }
    return s.max_us;
  };
  s.p50_us = rank(0.50);
  s.p99_us = rank(0.99);
  return s;
}

}  // namespace strider::daemon
