#pragma once
// Counts heap allocations (malloc and operator new) made by this thread while a
// guard is alive. Not available under sanitizers, which own malloc.

#include <cstddef>

namespace varm::test {

/// True when allocations can be counted in this build.
bool allocation_counting_available();

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Allocations since construction.
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace varm::test
