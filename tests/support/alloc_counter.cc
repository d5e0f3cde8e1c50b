#include "support/alloc_counter.h"

#include <atomic>
#include <cstddef>

// glibc's own allocator, behind the malloc this file puts in front of it: operator new,
// Eigen's aligned allocations and C code all come through here
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_memalign(std::size_t, std::size_t);

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  ++g_allocations;
  return __libc_memalign(alignment, n);
}
}

namespace mmc::testing {
long AllocationCount() { return g_allocations.load(); }
}  // namespace mmc::testing
