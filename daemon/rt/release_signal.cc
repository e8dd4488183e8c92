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

bool CompletionCounter::wait_for(std::int64_t tick, const std::atomic<bool>& abort, std::int64_t timeout_ns) const {
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  int spins = 0;
  while (last() < tick) {
    if (abort.load(std::memory_order_relaxed) || monotonic_ns() > deadline) return last() >= tick;
    if (++spins < 200) continue;
    const timespec ts{0, 20'000};  // 20 us: lockstep only, never on the real-time clock
    nanosleep(&ts, nullptr);
  }
  return true;
}

}  // namespace strider::daemon
