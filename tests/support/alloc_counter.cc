#include "tests/support/alloc_counter.h"

#include <malloc.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>

#if defined(__has_feature)
#define STRIDER_HAS_FEATURE(x) __has_feature(x)
#else
#define STRIDER_HAS_FEATURE(x) 0
#endif
#if defined(__SANITIZE_THREAD__) || STRIDER_HAS_FEATURE(thread_sanitizer)
#define STRIDER_TSAN 1
#else
#define STRIDER_TSAN 0
#endif
// Sanitizer runtimes that own malloc (an executable's malloc would replace theirs).
#if STRIDER_TSAN || defined(__SANITIZE_ADDRESS__) || STRIDER_HAS_FEATURE(address_sanitizer) || \
    STRIDER_HAS_FEATURE(memory_sanitizer) || STRIDER_HAS_FEATURE(hwaddress_sanitizer)
#define STRIDER_COUNT_WITH_SANITIZER_HOOKS 1
#else
#define STRIDER_COUNT_WITH_SANITIZER_HOOKS 0
#endif

#if STRIDER_COUNT_WITH_SANITIZER_HOOKS
#if __has_include(<sanitizer/allocator_interface.h>)
#include <sanitizer/allocator_interface.h>
#else
// compiler-rt's declaration; gcc ships the runtime (libasan, libtsan) but not the header.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif
#endif

namespace {

// ---- counters ---------------------------------------------------------------------------------
// Per-thread table readable from other threads; a thread claims a slot on its first allocation.
struct ThreadSlot {
  std::atomic<pid_t> tid{0};  // 0: free; kClaiming: being (re)claimed
  std::atomic<std::uint64_t> allocations{0};
};
constexpr pid_t kClaiming = -1;
constinit ThreadSlot g_slots[256];
constinit std::atomic<std::uint64_t> g_process_allocations{0};

// initial-exec: the variables sit in the static TLS block, so a new thread's first touch does not
// allocate a TLS block (which would recurse into malloc).
[[gnu::tls_model("initial-exec")]] constinit thread_local std::uint64_t t_allocations = 0;
[[gnu::tls_model("initial-exec")]] constinit thread_local std::uint64_t t_frees = 0;
[[gnu::tls_model("initial-exec")]] constinit thread_local ThreadSlot* t_slot = nullptr;
[[gnu::tls_model("initial-exec")]] constinit thread_local bool t_slot_searched = false;

bool thread_exited(pid_t tid) {  // signal 0: existence check within this process only
  return syscall(SYS_tgkill, getpid(), tid, 0) != 0 && errno == ESRCH;
}

bool take_slot(ThreadSlot& slot, pid_t expected, pid_t tid) {
  if (!slot.tid.compare_exchange_strong(expected, kClaiming, std::memory_order_acquire)) return false;
  slot.allocations.store(t_allocations, std::memory_order_relaxed);
  slot.tid.store(tid, std::memory_order_release);
  t_slot = &slot;
  return true;
}

// Lock-free and allocation-free (CAS on the slot's tid). Untracked if all 256 hold live threads.
void claim_slot() {
  t_slot_searched = true;
  const int saved_errno = errno;
  const pid_t tid = gettid();
  bool taken = false;
  // A slot with this id belongs to an exited thread (ids are unique among live threads).
  for (ThreadSlot& s : g_slots) {
    if (!taken && s.tid.load(std::memory_order_relaxed) == tid) taken = take_slot(s, tid, tid);
  }
  for (ThreadSlot& s : g_slots) {
    if (!taken && s.tid.load(std::memory_order_relaxed) == 0) taken = take_slot(s, 0, tid);
  }
  for (ThreadSlot& s : g_slots) {
    const pid_t old = s.tid.load(std::memory_order_relaxed);
    if (!taken && old > 0 && thread_exited(old)) taken = take_slot(s, old, tid);
  }
  errno = saved_errno;
}

inline void note_allocation() {
  ++t_allocations;
  g_process_allocations.fetch_add(1, std::memory_order_relaxed);
  if (t_slot == nullptr && !t_slot_searched) claim_slot();
  if (t_slot != nullptr) t_slot->allocations.store(t_allocations, std::memory_order_relaxed);
}

inline void note_free() { ++t_frees; }

// A forked child's only thread has a new id: let it claim its own slot.
void forget_slot_in_child() {
  t_slot = nullptr;
  t_slot_searched = false;
}

#if STRIDER_COUNT_WITH_SANITIZER_HOOKS
void on_malloc(const volatile void* /*p*/, std::size_t /*size*/) { note_allocation(); }
void on_free(const volatile void* p) {
  if (p != nullptr) note_free();
}
#endif

// Static initialisation (before main); under sanitizers, allocations before it go uncounted.
struct Setup {
  Setup() {
    pthread_atfork(nullptr, nullptr, &forget_slot_in_child);
#if STRIDER_COUNT_WITH_SANITIZER_HOOKS
    __sanitizer_install_malloc_and_free_hooks(&on_malloc, &on_free);
#endif
  }
};
const Setup g_setup;

}  // namespace

// ---- malloc interposers -----------------------------------------------------------------------
// Defined in the executable, they take precedence over libc's for every caller (libstdc++'s
// operator new, Eigen, libc itself) and forward to glibc's exported implementations.
#if !STRIDER_COUNT_WITH_SANITIZER_HOOKS
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t n, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;
void* __libc_memalign(std::size_t align, std::size_t size) noexcept;
void* __libc_valloc(std::size_t size) noexcept;
void* __libc_pvalloc(std::size_t size) noexcept;

void* malloc(std::size_t size) noexcept {
  note_allocation();
  return __libc_malloc(size);
}

void* calloc(std::size_t n, std::size_t size) noexcept {
  note_allocation();
  return __libc_calloc(n, size);
}

// An allocation when it grows the block or moves it (a move also frees the old block);
// realloc(p, 0) frees p (glibc).
void* realloc(void* p, std::size_t size) noexcept {
  if (p == nullptr) {
    note_allocation();
    return __libc_realloc(p, size);
  }
  if (size == 0) {
    note_free();
    return __libc_realloc(p, size);
  }
  const bool grows = size > malloc_usable_size(p);
  const auto old_address = reinterpret_cast<std::uintptr_t>(p);
  void* q = __libc_realloc(p, size);
  const bool moved = q != nullptr && reinterpret_cast<std::uintptr_t>(q) != old_address;
  if (grows || moved) note_allocation();
  if (moved) note_free();
  return q;
}

void free(void* p) noexcept {
  if (p != nullptr) note_free();
  __libc_free(p);
}

void* aligned_alloc(std::size_t align, std::size_t size) noexcept {
  note_allocation();
  return __libc_memalign(align, size);  // glibc's aligned_alloc is memalign
}

void* memalign(std::size_t align, std::size_t size) noexcept {
  note_allocation();
  return __libc_memalign(align, size);
}

int posix_memalign(void** out, std::size_t align, std::size_t size) noexcept {
  // glibc's check: a power of two and a multiple of sizeof(void*).
  if (align == 0 || align % sizeof(void*) != 0 || (align & (align - 1)) != 0) return EINVAL;
  note_allocation();
  void* p = __libc_memalign(align, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void* valloc(std::size_t size) noexcept {
  note_allocation();
  return __libc_valloc(size);
}

void* pvalloc(std::size_t size) noexcept {
  note_allocation();
  return __libc_pvalloc(size);
}
}  // extern "C"
#endif

// Referenced by the linker option on strider_test_support (tests/support/CMakeLists.txt).
extern "C" void strider_alloc_counter_anchor() {}

// ---- API -----------------------------------------------------------------------------------------
namespace strider::test {

std::size_t thread_allocation_count() { return t_allocations; }
std::size_t thread_free_count() { return t_frees; }
std::size_t process_allocation_count() { return g_process_allocations.load(std::memory_order_relaxed); }

// gcc 12's libtsan runs no allocator hook in its memalign, aligned_alloc, posix_memalign,
// valloc and pvalloc interceptors (it does for malloc, calloc, realloc and operator new).
bool counts_aligned_c_allocations() { return !STRIDER_TSAN; }

std::size_t allocation_count_of_thread(pid_t tid) {
  if (tid <= 0) return 0;
  for (const ThreadSlot& s : g_slots) {
    if (s.tid.load(std::memory_order_acquire) == tid) return s.allocations.load(std::memory_order_relaxed);
  }
  return 0;
}

AllocationGuard::AllocationGuard() : allocations_at_start_(t_allocations), frees_at_start_(t_frees) {}
std::size_t AllocationGuard::count() const { return t_allocations - allocations_at_start_; }
std::size_t AllocationGuard::frees() const { return t_frees - frees_at_start_; }

}  // namespace strider::test
