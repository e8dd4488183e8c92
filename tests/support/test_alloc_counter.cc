// The malloc-level allocation counter sees every allocation path a real-time tick could take
// (C allocator, operator new, Eigen's heap storage and temporaries), stays at zero for
// fixed-size Eigen, and reports other threads' counts by kernel thread id.
#include "tests/support/alloc_counter.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

namespace strider::test {
namespace {

// Keeps the compiler from eliding an allocation/free pair (GCC removes unused malloc/free and
// new/delete pairs).
void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

TEST(AllocCounter, CountsCAllocator) {
  AllocationGuard guard;
  void* p = std::malloc(64);
  escape(p);
  EXPECT_EQ(guard.count(), 1u) << "malloc";
  void* q = std::calloc(8, 8);
  escape(q);
  EXPECT_EQ(guard.count(), 2u) << "calloc";
  p = std::realloc(p, 1 << 20);  // growth from 64 B: a new block or in-place growth, counted either way
  escape(p);
  EXPECT_EQ(guard.count(), 3u) << "realloc growth";
  const std::size_t frees_before = guard.frees();
  std::free(p);
  std::free(q);
  std::free(nullptr);  // a no-op, not a free
  EXPECT_EQ(guard.frees() - frees_before, 2u);
}

TEST(AllocCounter, CountsAlignedCAllocators) {
  if (!counts_aligned_c_allocations()) {
    GTEST_SKIP() << "under TSan: its runtime runs no allocator hook for memalign, aligned_alloc, "
                    "posix_memalign, valloc, pvalloc, so the counter cannot see them";
  }
  AllocationGuard guard;
  void* a = nullptr;
  ASSERT_EQ(posix_memalign(&a, 64, 100), 0);
  escape(a);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % 64, 0u);
  EXPECT_EQ(guard.count(), 1u) << "posix_memalign";
  void* b = std::aligned_alloc(32, 64);
  escape(b);
  EXPECT_EQ(guard.count(), 2u) << "aligned_alloc";
  void* c = memalign(64, 10);
  void* d = valloc(10);
  void* e = pvalloc(10);
  escape(c);
  escape(d);
  escape(e);
  EXPECT_EQ(guard.count(), 5u) << "memalign, valloc, pvalloc";
  for (void* p : {a, b, c, d, e}) std::free(p);
  EXPECT_EQ(guard.frees(), 5u);
}

TEST(AllocCounter, CountsAlignedOperatorNew) {
  AllocationGuard guard;
  auto* p = new (std::align_val_t(64)) double[8];
  escape(p);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
  EXPECT_EQ(guard.count(), 1u);
  ::operator delete[](p, std::align_val_t(64));
}

TEST(AllocCounter, CountsOperatorNew) {
  AllocationGuard guard;
  int* p = new int(3);
  escape(p);
  EXPECT_EQ(guard.count(), 1u);
  delete p;
  EXPECT_EQ(guard.frees(), 1u);
}

TEST(AllocCounter, CountsEigenHeapStorageAndTemporaries) {
  {
    AllocationGuard guard;
    Eigen::MatrixXd m(50, 50);
    escape(m.data());
    EXPECT_EQ(guard.count(), 1u) << "MatrixXd(50, 50)";
  }
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(50, 50);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(50, 50);
  {
    AllocationGuard guard;
    const Eigen::MatrixXd c = a * b;
    escape(c.data());
    EXPECT_GE(guard.count(), 1u) << "the result's storage";
  }
  Eigen::MatrixXd c(50, 50);
  {
    // Without noalias Eigen evaluates the product into a heap temporary, then copies it.
    AllocationGuard guard;
    c = a * b;
    escape(c.data());
    EXPECT_GE(guard.count(), 1u) << "aliasing temporary of c = a * b";
  }
  {
    // noalias into preallocated storage: the blocking workspace of a 50x50 product is on the
    // stack (below EIGEN_STACK_ALLOCATION_LIMIT), so nothing reaches malloc.
    AllocationGuard guard;
    c.noalias() = a * b;
    escape(c.data());
    EXPECT_EQ(guard.count(), 0u) << "c.noalias() = a * b";
  }
}

TEST(AllocCounter, FixedSizeEigenDoesNotAllocate) {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Identity();
  a(0, 5) = 0.5;
  const Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::LinSpaced(1.0, 6.0);
  AllocationGuard guard;
  const Eigen::Matrix<double, 6, 6> b = a * a.transpose() + Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 6, 1> x = b.ldlt().solve(v);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d w = r * x.head<3>() + r.inverse() * x.tail<3>();
  escape(w.data());
  EXPECT_EQ(guard.count(), 0u);
}

// The helper must be able to fail: a tick that grows a vector is caught.
TEST(AllocCounter, CatchesAnAllocatingTick) {
  std::vector<double> history;
  auto tick = [&history](double x) { history.push_back(x); };
  AllocationGuard guard;
  for (int k = 0; k < 10; ++k) tick(k);
  EXPECT_GT(guard.count(), 0u);
}

TEST(AllocCounter, ThreadAndProcessCountsAreMonotonic) {
  const std::size_t thread_before = thread_allocation_count();
  const std::size_t process_before = process_allocation_count();
  void* p = std::malloc(16);
  escape(p);
  std::free(p);
  EXPECT_EQ(thread_allocation_count() - thread_before, 1u);
  EXPECT_GE(process_allocation_count() - process_before, 1u);
  EXPECT_EQ(allocation_count_of_thread(gettid()), thread_allocation_count());
}

// A worker thread allocates n blocks between two handshakes; the test thread reads the
// worker's count by its kernel id while the worker is alive and after it has exited.
TEST(AllocCounter, ReadsAnotherThreadsCountByTid) {
  constexpr int kBlocks = 7;
  std::atomic<pid_t> worker_tid{0};
  std::atomic<int> step{0};  // 1: allocate, 2: done allocating, 3: exit
  std::thread worker([&] {
    worker_tid.store(gettid());
    while (step.load() != 1) std::this_thread::yield();
    void* blocks[kBlocks];
    for (void*& b : blocks) {
      b = std::malloc(32);
      escape(b);
    }
    for (void* b : blocks) std::free(b);
    step.store(2);
    while (step.load() != 3) std::this_thread::yield();
  });
  while (worker_tid.load() == 0) std::this_thread::yield();
  const pid_t tid = worker_tid.load();
  ASSERT_NE(tid, gettid());
  const std::size_t before = allocation_count_of_thread(tid);
  const std::size_t mine_before = thread_allocation_count();
  step.store(1);
  while (step.load() != 2) std::this_thread::yield();
  EXPECT_EQ(allocation_count_of_thread(tid) - before, static_cast<std::size_t>(kBlocks));
  EXPECT_EQ(thread_allocation_count(), mine_before) << "the worker's allocations are not this thread's";
  step.store(3);
  worker.join();
  EXPECT_GE(allocation_count_of_thread(tid), static_cast<std::size_t>(kBlocks)) << "readable after exit";
}

TEST(AllocCounter, UnknownThreadCountsZero) {
  EXPECT_EQ(allocation_count_of_thread(0), 0u);
  EXPECT_EQ(allocation_count_of_thread(-1), 0u);
  EXPECT_EQ(allocation_count_of_thread(1 << 30), 0u);  // above the kernel's pid_max limit (2^22)
}

// More threads than table slots over the test's life: slots of exited threads are reused,
// so a new thread is still tracked.
TEST(AllocCounter, ReusesSlotsOfExitedThreads) {
  for (int k = 0; k < 300; ++k) {
    std::thread([] {
      void* p = std::malloc(8);
      escape(p);
      std::free(p);
    }).join();
  }
  std::size_t seen = 0;
  std::thread([&seen] {
    void* p = std::malloc(8);
    escape(p);
    std::free(p);
    seen = allocation_count_of_thread(gettid());
  }).join();
  EXPECT_GE(seen, 1u);
}

}  // namespace
}  // namespace strider::test
