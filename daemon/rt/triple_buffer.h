#pragma once
// TripleBuffer<T>: lock-free single-writer / single-reader "latest value" hand-off between
// threads (docs/daemon.md "Buffers"). The writer fills back(), then publish() swaps it with
// the middle slot; the reader's update() swaps the middle slot with its front slot when a
// newer value was published, so reader and writer never touch the same slot at the same
// time and no copy happens under contention (no seqlock torn reads, no data race in the
// C++ memory model: each slot is owned by one thread between the acquire/release swaps).
// T needs no special property beyond being default-constructible; all three slots are
// allocated inside the object. Every method is real-time safe (no allocation, lock or
// syscall). Exactly one writer thread and one reader thread per buffer.
#include <array>
#include <atomic>
#include <cstdint>

namespace strider::daemon {

template <class T>
class TripleBuffer {
 public:
  TripleBuffer() = default;
  explicit TripleBuffer(const T& initial) { slots_.fill(initial); }
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  /// Writer: the slot to fill before publish(). Its content is stale (an older value).
  T& back() { return slots_[back_]; }
  /// Writer: make back() the latest value. Real-time safe.
  void publish() {
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = old & kIndexMask;
    published_.fetch_add(1, std::memory_order_relaxed);
  }
  /// Writer: copy `v` into back() and publish it.
  void write(const T& v) {
    back() = v;
    publish();
  }

  /// Reader: take the latest published value if there is a newer one; true if front() changed.
  bool update() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndexMask;
    return true;
  }
  /// Reader: the value taken by the last update() (default-constructed before the first publish).
  const T& front() const { return slots_[front_]; }
  /// Reader: update() and return front().
  const T& read() {
    update();
    return front();
  }

  /// Number of publish() calls so far (any thread; relaxed).
  std::uint64_t published() const { return published_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  alignas(64) std::uint8_t back_ = 0;      // writer-owned
  alignas(64) std::uint8_t front_ = 2;     // reader-owned
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace strider::daemon
