#pragma once
// Counts heap allocations at the malloc level, so Eigen's own std::malloc calls are seen as
// well as operator new (libstdc++'s goes through malloc). Proves real-time ticks never
// allocate (STYLE.md 2):
//
//   strider::test::AllocationGuard guard;   // starts counting on this thread
//   controller.tick(...);
//   EXPECT_EQ(guard.count(), 0u);
//
// Every executable linking strider_test_support gets it (a linker option pulls it in): it
// replaces malloc, calloc, realloc, free and the aligned variants and forwards to glibc.
// Under ASan/TSan, which own malloc, it counts through the sanitizer's allocator hooks instead.
// Counting never allocates, locks or throws.
#include <sys/types.h>

#include <cstddef>

namespace strider::test {

/// Allocation calls (malloc, calloc, aligned variants, realloc that grows or moves a block)
/// made by this thread since it started.
std::size_t thread_allocation_count();

/// free() calls on non-null blocks (and blocks released by a moving realloc) by this thread.
std::size_t thread_free_count();

/// Allocation calls made by the thread with kernel id tid (gettid()), read from any thread,
/// e.g. a test thread checking a daemon's real-time thread. 0 if no thread with that id has
/// allocated. The count stays readable after the thread exits until a later thread reuses the
/// table slot (256 slots; slots of exited threads are reused first) or the id.
std::size_t allocation_count_of_thread(pid_t tid);

/// Allocation calls made by all threads since the process started.
std::size_t process_allocation_count();

/// False under TSan, whose runtime does not report memalign, aligned_alloc, posix_memalign,
/// valloc and pvalloc (aligned operator new and Eigen's storage are counted).
bool counts_aligned_c_allocations();

/// RAII window on this thread: counts since construction.
class AllocationGuard {
 public:
  AllocationGuard();
  /// Allocation calls on this thread since construction.
  std::size_t count() const;
  /// Free calls on this thread since construction.
  std::size_t frees() const;

 private:
  std::size_t allocations_at_start_;
  std::size_t frees_at_start_;
};

}  // namespace strider::test
