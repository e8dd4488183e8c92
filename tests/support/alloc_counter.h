#pragma once
// Counts heap allocations made by the current thread (operator new, malloc via
// new-expressions). Used to prove that real-time ticks never allocate:
//
//   strider::test::AllocationGuard guard;   // starts counting on this thread
//   controller.tick(...);
//   EXPECT_EQ(guard.count(), 0u);
//
// Linking strider_test_support replaces the global operator new/delete.
#include <cstddef>

namespace strider::test {

/// Number of operator-new calls made on this thread since the process started.
std::size_t thread_allocation_count();

/// RAII window: count() is the number of allocations on this thread since construction.
class AllocationGuard {
 public:
  AllocationGuard();
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace strider::test
