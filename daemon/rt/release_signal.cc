#include "daemon/rt/release_signal.h"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <climits>
#include <ctime>

#include "daemon/rt/monotonic_clock.h"

namespace strider::daemon {
namespace {

long futex(std::atomic<std::uint32_t>* word, int op, std::uint32_t val, const timespec* timeout) {
  return syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(word), op, val, timeout, nullptr, 0);
}

}  // namespace

void ReleaseSignal::post(std::int64_t tick) {
  posted_ns_.store(monotonic_ns(), std::memory_order_release);
  tick_.store(tick, std::memory_order_release);
  futex_word_.fetch_add(1, std::memory_order_release);
  futex(&futex_word_, FUTEX_WAKE_PRIVATE, INT_MAX, nullptr);
}

void ReleaseSignal::stop() {
  stopped_.store(true, std::memory_order_release);
  futex_word_.fetch_add(1, std::memory_order_release);
  futex(&futex_word_, FUTEX_WAKE_PRIVATE, INT_MAX, nullptr);
}

bool ReleaseSignal::wait(std::int64_t last_seen, std::int64_t& tick, std::int64_t timeout_ns) {
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  for (;;) {
    const std::uint32_t word = futex_word_.load(std::memory_order_acquire);
    if (stopped()) return false;
    const std::int64_t t = tick_.load(std::memory_order_acquire);
    if (t > last_seen) {
      tick = t;
      return true;
    }
    const std::int64_t left = deadline - monotonic_ns();
    if (left <= 0) return false;
    const timespec ts{static_cast<time_t>(left / 1'000'000'000), static_cast<long>(left % 1'000'000'000)};
    futex(&futex_word_, FUTEX_WAIT_PRIVATE, word, &ts);  // returns at once if the word changed
  }
}

void CompletionCounter::done(std::int64_t tick) {
  done_.store(tick, std::memory_order_seq_cst);
  futex_word_.fetch_add(1, std::memory_order_seq_cst);
  if (waiting_.load(std::memory_order_seq_cst)) futex(&futex_word_, FUTEX_WAKE_PRIVATE, INT_MAX, nullptr);
}

bool CompletionCounter::wait_for(std::int64_t tick, const std::atomic<bool>& abort, std::int64_t timeout_ns) const {
  constexpr std::int64_t kAbortCheckNs = 10'000'000;
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  int spins = 0;
  while (last() < tick) {
    const std::int64_t left = deadline - monotonic_ns();
    if (abort.load(std::memory_order_relaxed) || left <= 0) return last() >= tick;
    if (++spins < 200) continue;  // the job is often about to finish: a few us of spinning first
    // Sleep until done() bumps the word. The word is read before waiting_ is raised and done_
    // is looked at again after it (all seq_cst), so a done() in between is never missed: it
    // either is seen here, or changes the word (the wait returns at once), or sees waiting_.
    const std::uint32_t word = futex_word_.load(std::memory_order_seq_cst);
    waiting_.store(true, std::memory_order_seq_cst);
    if (last() < tick) {
      const std::int64_t wait = left < kAbortCheckNs ? left : kAbortCheckNs;
      const timespec ts{static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
      futex(&futex_word_, FUTEX_WAIT_PRIVATE, word, &ts);
    }
    waiting_.store(false, std::memory_order_seq_cst);
  }
  return true;
}

}  // namespace strider::daemon
