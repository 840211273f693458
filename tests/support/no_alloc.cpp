// Counts heap allocations by interposing glibc's malloc family in the test executables, so
// that both operator new and Eigen's aligned_malloc (which calls std::malloc) are seen.
#include "support/no_alloc.hpp"

#include <gtest/gtest.h>

#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<std::size_t> g_allocations{0};
}

extern "C" {
void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
}

namespace rodyn {
namespace test {

std::size_t allocation_count() { return g_allocations.load(); }

NoAllocGuard::~NoAllocGuard() {
  EXPECT_EQ(allocations(), 0u) << "heap allocation inside a section that must not allocate";
}

}  // namespace test
}  // namespace rodyn
