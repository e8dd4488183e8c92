#include "tests/control/qp/malloc_probe.h"

#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
}

namespace {
// Plain-old-data TLS in the executable (local-exec model): no allocation on access.
thread_local std::size_t g_malloc_calls = 0;
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  ++g_malloc_calls;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_malloc_calls;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_malloc_calls;
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  ++g_malloc_calls;
  return __libc_memalign(align, size);
}
}

namespace strider::test {
MallocGuard::MallocGuard() : start_(g_malloc_calls) {}
std::size_t MallocGuard::count() const { return g_malloc_calls - start_; }
}  // namespace strider::test
