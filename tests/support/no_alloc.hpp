#pragma once
// NoAllocGuard: counts global operator new calls while alive; the test fails if any happened.

#include <atomic>
#include <cstddef>

namespace rodyn {
namespace test {

/// Number of global operator new calls so far (counted by tests/support/no_alloc.cpp).
std::size_t allocation_count();

class NoAllocGuard {
 public:
  NoAllocGuard() : start_(allocation_count()) {}
  ~NoAllocGuard();
  std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace test
}  // namespace rodyn
