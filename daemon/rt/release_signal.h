#pragma once
// ReleaseSignal: the servo thread releases THOC and MPC by tick count (docs/daemon.md
// "Clocks"). post() publishes the servo tick of the release and wakes the waiter through a
// private futex (FUTEX_WAKE never blocks); wait() is the released thread's period wait.
// One poster thread, one waiter thread. Real-time safe: no allocation, no lock.
#include <atomic>
#include <cstdint>

namespace strider::daemon {

class ReleaseSignal {
 public:
  /// Poster: release the waiter for servo tick `tick` (>= 0, increasing). Real-time safe.
  void post(std::int64_t tick);
  /// Poster: wake the waiter with stop() set (shutdown).
  void stop();

  /// Waiter: block until a release newer than `last_seen` or stop (returns false), at most
  /// timeout_ns (then returns false with stopped() still false). On true, `tick` is the
  /// newest released tick (releases in between are skipped: an overrun, counted by the caller).
  bool wait(std::int64_t last_seen, std::int64_t& tick, std::int64_t timeout_ns);
  bool stopped() const { return stopped_.load(std::memory_order_acquire); }
  std::int64_t latest() const { return tick_.load(std::memory_order_acquire); }
  /// CLOCK_MONOTONIC time of the last post(), ns (the planned release for latency figures).
  std::int64_t posted_ns() const { return posted_ns_.load(std::memory_order_acquire); }

 private:
  std::atomic<std::int64_t> tick_{-1};
  std::atomic<std::int64_t> posted_ns_{0};
  std::atomic<std::uint32_t> futex_word_{0};   ///< bumped on every post: the futex key
  std::atomic<bool> stopped_{false};
};

/// Job completion counter: the worker stores the tick it finished; in lockstep the servo
/// waits for a given tick (a short spin, then a private futex the worker wakes only while
/// someone waits, so a worker nobody waits for makes no system call). Real-time safe for the
/// worker (FUTEX_WAKE never blocks). One worker thread, one waiting thread.
class CompletionCounter {
 public:
  void done(std::int64_t tick);
  std::int64_t last() const { return done_.load(std::memory_order_seq_cst); }
  /// Lockstep only: wait until last() >= tick or `abort` becomes true (looked at every 10 ms),
  /// at most timeout_ns. True if done.
  bool wait_for(std::int64_t tick, const std::atomic<bool>& abort, std::int64_t timeout_ns) const;

 private:
  std::atomic<std::int64_t> done_{-1};
  mutable std::atomic<std::uint32_t> futex_word_{0};  ///< bumped on every done(): the futex key
  mutable std::atomic<bool> waiting_{false};
};

}  // namespace strider::daemon
