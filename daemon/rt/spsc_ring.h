#pragma once
// SpscRing<T, N>: bounded lock-free single-producer / single-consumer FIFO (N a power of
// two). Used for operator commands (telemetry thread -> servo thread) and fault events
// (real-time threads -> telemetry thread). push() fails when full (the caller counts the
// loss); pop()/peek() fail when empty. Real-time safe: no allocation, lock or syscall.
#include <array>
#include <atomic>
#include <cstddef>

namespace strider::daemon {

template <class T, std::size_t N>
class SpscRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "N must be a power of two");

 public:
  /// Producer: append a copy of v; false if full.
  bool push(const T& v) {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) >= N) return false;
    slots_[h & (N - 1)] = v;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  /// Consumer: the oldest element, or nullptr when empty (valid until pop()).
  const T* peek() const {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[t & (N - 1)];
  }
  /// Consumer: the newest element, or nullptr when empty (valid until pop() reaches it).
  const T* newest() const {
    const std::size_t h = head_.load(std::memory_order_acquire);
    if (h == tail_.load(std::memory_order_relaxed)) return nullptr;
    return &slots_[(h - 1) & (N - 1)];
  }
  /// Consumer: remove the oldest element into out; false when empty.
  bool pop(T& out) {
    const T* p = peek();
    if (!p) return false;
    out = *p;
    tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    return true;
  }
  /// Consumer: drop the oldest element (after peek()).
  void pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  /// Approximate number of queued elements (any thread).
  std::size_t size() const { return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire); }
  static constexpr std::size_t capacity() { return N; }

 private:
  std::array<T, N> slots_{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace strider::daemon
