#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
thread_local std::size_t g_allocations = 0;
thread_local int g_active = 0;
}  // namespace

#ifndef VARM_SANITIZE
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  if (g_active) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  if (g_active) ++g_allocations;
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  if (g_active) ++g_allocations;
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  if (g_active) ++g_allocations;
  return __libc_memalign(align, n);
}
void* memalign(std::size_t align, std::size_t n) {
  if (g_active) ++g_allocations;
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  if (g_active) ++g_allocations;
  *out = __libc_memalign(align, n);
  return *out ? 0 : 12;
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace varm::test {

bool allocation_counting_available() {
#ifdef VARM_SANITIZE
  return false;
#else
  // Check that the interposition works: an allocation must be counted. A
  // direct call of ::operator new, which the compiler may not elide as it may
  // a new-expression whose result is never used (clang at -O3 did).
  AllocationCounter c;
  void* p = ::operator new(sizeof(int));
  const bool seen = c.count() > 0;
  ::operator delete(p);
  return seen;
#endif
}

AllocationCounter::AllocationCounter() : start_(g_allocations) { ++g_active; }
AllocationCounter::~AllocationCounter() { --g_active; }
std::size_t AllocationCounter::count() const { return g_allocations - start_; }

}  // namespace varm::test
