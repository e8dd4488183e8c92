#pragma once
// LatencyHistogram: fixed 1 us bins from 0 to kMaxUs plus an overflow bin, exact maximum.
// record() is real-time safe (relaxed atomic increments, no allocation) and may run while
// another thread reads summary(): the bins are atomics, so a concurrent read is well
// defined (a summary taken mid-run can be off by the samples recorded during the read).
#include <array>
#include <atomic>
#include <cstdint>

namespace strider::daemon {

/// p50 / p99 / max of a histogram, in microseconds.
struct LatencySummary {
  std::uint64_t count = 0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

class LatencyHistogram {
 public:
  static constexpr int kMaxUs = 20000;  ///< bins cover 0..20 ms; larger values land in the overflow bin

  /// Add one sample (microseconds; negative values count as 0). Real-time safe.
  void record(double us);
  /// Percentiles over everything recorded so far (bin upper edges; max exact). Not real-time.
  LatencySummary summary() const;
  /// Number of samples. Real-time safe.
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
  /// Samples in bin `us` (0..kMaxUs; kMaxUs+1 = overflow). For histograms in reports.
  std::uint64_t bin(int us) const { return bins_[us].load(std::memory_order_relaxed); }
  /// Forget everything (set-up only, no concurrent writer).
  void clear();

 private:
  std::array<std::atomic<std::uint32_t>, kMaxUs + 2> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> max_ns_{0};
};

}  // namespace strider::daemon
