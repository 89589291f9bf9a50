#pragma once

namespace rcdpr::test {

// Counts heap allocations (malloc and everything built on it: operator new, Eigen) made by any
// thread between Start() and Stop(), as Drake's limit_malloc does. It interposes malloc, which
// AddressSanitizer also does, so under ASan it is unavailable: Available() says so, and tests skip.
class AllocationCounter {
 public:
  static bool Available();
  static void Start();
  // Returns the allocations counted since Start().
  static long Stop();
};

}  // namespace rcdpr::test
