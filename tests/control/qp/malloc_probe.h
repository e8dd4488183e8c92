#pragma once
// Counts C-level malloc/calloc/realloc/aligned_alloc calls made by the current thread.
// Eigen allocates through std::malloc, which the operator-new counter of
// tests/support/alloc_counter.h does not see; linking malloc_probe.cc interposes glibc's
// allocator entry points in the test executable and counts them.
#include <cstddef>

namespace strider::test {

/// RAII window: count() is the number of malloc-family calls on this thread since construction.
class MallocGuard {
 public:
  MallocGuard();
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace strider::test
