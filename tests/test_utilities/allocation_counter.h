#pragma once

#include <cstdint>

namespace rcdpr::test {

// Counts heap allocations made on any thread while an AllocationCounter is alive, for tests that
// forbid allocation in a hot path (as Drake's simulator_limit_malloc_test). Only meaningful in a
// test binary linked with allocation_counter.cc, which replaces the global operator new/delete and
// observes malloc as well (Eigen allocates with malloc): by interposing malloc/calloc/realloc/free
// over glibc's in a plain build, and through the sanitizer allocator hooks under AddressSanitizer.
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  int64_t count() const;
};

}  // namespace rcdpr::test
