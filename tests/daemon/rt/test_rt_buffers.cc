// Lock-free buffers and timing primitives of striderd (daemon/rt): properties a
// concurrent reader relies on, checked with real threads (run under TSan in CI).
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>

#include "daemon/rt/latency_histogram.h"
#include "daemon/rt/release_signal.h"
#include "daemon/rt/spsc_ring.h"
#include "daemon/rt/triple_buffer.h"
#include "tests/support/alloc_counter.h"

namespace strider::daemon {
namespace {

// A value whose fields must all agree: a torn copy would mix two publications.
struct Stamped {
  std::array<std::int64_t, 64> v{};
  bool consistent() const {
    for (auto x : v)
      if (x != v[0]) return false;
    return true;
  }
};

TEST(TripleBuffer, ReaderSeesOnlyWholeValuesInPublicationOrder) {
  TripleBuffer<Stamped> buf;
  constexpr std::int64_t kN = 200000;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::int64_t i = 1; i <= kN; ++i) {
      buf.back().v.fill(i);
      buf.publish();
    }
    done = true;
  });
  std::int64_t last = 0, updates = 0;
  bool torn = false, backwards = false;
  for (;;) {
    const bool finished = done.load();  // read before the last update(): nothing is missed
    if (buf.update()) {
      ++updates;
      const Stamped& s = buf.front();
      torn |= !s.consistent();
      backwards |= s.v[0] < last;
      last = s.v[0];
    }
    if (finished) break;
  }
  writer.join();
  EXPECT_FALSE(torn);
  EXPECT_FALSE(backwards);
  EXPECT_EQ(buf.front().v[0], kN);  // the last publication is never lost
  EXPECT_GT(updates, 0);
  EXPECT_EQ(buf.published(), static_cast<std::uint64_t>(kN));
}

TEST(TripleBuffer, UpdateReportsOnlyNewValues) {
  TripleBuffer<int> b(7);
  EXPECT_FALSE(b.update());
  EXPECT_EQ(b.front(), 7);
  b.write(3);
  EXPECT_TRUE(b.update());
  EXPECT_FALSE(b.update());
  EXPECT_EQ(b.front(), 3);
}

TEST(SpscRing, FifoAcrossThreadsWithoutLoss) {
  SpscRing<std::int64_t, 64> ring;
  constexpr std::int64_t kN = 100000;
  std::thread producer([&] {
    for (std::int64_t i = 0; i < kN;)
      if (ring.push(i)) ++i;
  });
  std::int64_t expect = 0;
  bool order_ok = true;
  while (expect < kN) {
    std::int64_t v;
    if (ring.pop(v)) order_ok &= v == expect++;
  }
  producer.join();
  EXPECT_TRUE(order_ok);
  EXPECT_EQ(ring.size(), 0u);
}

TEST(SpscRing, FullRingRefusesAndNewestIsLastPushed) {
  SpscRing<int, 4> ring;
  EXPECT_EQ(ring.newest(), nullptr);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(9));
  ASSERT_NE(ring.newest(), nullptr);
  EXPECT_EQ(*ring.newest(), 3);
  EXPECT_EQ(*ring.peek(), 0);
}

TEST(LatencyHistogram, PercentilesOfAKnownDistribution) {
  LatencyHistogram h;
  for (int i = 0; i < 1000; ++i) h.record(i < 990 ? 10.5 : 500.25);  // 99 % at 10.5 us, 1 % at 500 us
  const LatencySummary s = h.summary();
  EXPECT_EQ(s.count, 1000u);
  EXPECT_DOUBLE_EQ(s.p50_us, 11.0);   // upper edge of the 10 us bin
  EXPECT_DOUBLE_EQ(s.p99_us, 11.0);   // the 990th sample is still in that bin
  EXPECT_NEAR(s.max_us, 500.25, 1e-3);
  h.record(1e9);                      // overflow bin, exact max
  EXPECT_NEAR(h.summary().max_us, 1e9, 1.0);
}

TEST(RtPrimitives, RecordPublishPushDoNotAllocate) {
  TripleBuffer<Stamped> buf;
  SpscRing<Stamped, 8> ring;
  LatencyHistogram h;
  ReleaseSignal sig;
  test::AllocationGuard guard;
  for (int i = 0; i < 100; ++i) {
    buf.back().v.fill(i);
    buf.publish();
    buf.update();
    h.record(i);
    sig.post(i);
    Stamped s;
    ring.push(buf.front());
    ring.pop(s);
  }
  EXPECT_EQ(guard.count(), 0u);
}

TEST(ReleaseSignal, WaiterSeesNewestReleaseAndStop) {
  ReleaseSignal sig;
  std::int64_t tick = -1;
  EXPECT_FALSE(sig.wait(-1, tick, 1'000'000));  // nothing posted: times out
  std::thread poster([&] {
    sig.post(0);
    sig.post(2);
  });
  poster.join();
  ASSERT_TRUE(sig.wait(-1, tick, 1'000'000'000));
  EXPECT_EQ(tick, 2);
  std::thread stopper([&] { sig.stop(); });
  EXPECT_FALSE(sig.wait(2, tick, 5'000'000'000));
  stopper.join();
  EXPECT_TRUE(sig.stopped());
}

// The lockstep wait for a worker's tick: every done() is seen (none lost between the waiter's
// check and its futex sleep, over many hand-overs with and without the worker being ahead),
// a tick never done times out, and abort ends the wait.
TEST(CompletionCounter, WaiterSeesEveryDoneTimesOutAndAborts) {
  CompletionCounter done;
  const std::atomic<bool> no_abort{false};
  EXPECT_FALSE(done.wait_for(0, no_abort, 1'000'000));  // nothing done: times out
  constexpr int kTicks = 2000;
  std::atomic<std::int64_t> released{-1};
  std::thread worker([&] {
    for (std::int64_t k = 0; k < kTicks; ++k) {
      while (released.load() < k) {}  // the waiter releases tick k, the worker does it
      if (k % 3 == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));  // waiter sleeps on the futex
      done.done(k);
    }
  });
  for (std::int64_t k = 0; k < kTicks; ++k) {
    released.store(k);
    ASSERT_TRUE(done.wait_for(k, no_abort, 5'000'000'000)) << k;
    ASSERT_GE(done.last(), k);
  }
  worker.join();
  std::atomic<bool> abort{false};
  std::thread aborter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    abort.store(true);
  });
  EXPECT_FALSE(done.wait_for(kTicks, abort, 60'000'000'000));  // returns on abort, not after 60 s
  aborter.join();
}

}  // namespace
}  // namespace strider::daemon
