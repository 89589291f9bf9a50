#pragma once

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace rcdpr::learning::internal {

// While alive, flushes denormal floats to zero (x86 MXCSR FTZ and DAZ), then restores the previous
// mode; does nothing on other processors. Used around the training arithmetic (Td3Agent::Update,
// Adam::Step), never around inference: the first Adam moment of a parameter whose gradient stays
// zero (a dead ReLU unit) decays by beta1 per step into the denormal range within ~700 steps, small
// gradients do the same, and denormal arithmetic costs ~10% of the TD3 update time here. Values
// below 1.2e-38 contribute nothing that survives rounding into the parameters (an Adam step of such
// a moment is ~lr * 1e-38 / eps, 30 orders below the parameters' ulp).
class ScopedFlushDenormals {
 public:
#if defined(__SSE__)
  ScopedFlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero); }
  ~ScopedFlushDenormals() { _mm_setcsr(saved_); }
#endif
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

#if defined(__SSE__)
 private:
  static constexpr unsigned kFlushToZero = 0x8000;
  static constexpr unsigned kDenormalsAreZero = 0x0040;
  unsigned saved_;
#endif
};

}  // namespace rcdpr::learning::internal
