#pragma once
// Subnormal floats (below 1.2e-38) cost up to a hundred times an ordinary operation on x86, so a
// corrupt file whose coordinates, weights or keys are subnormal (byte flips make them easily)
// would slow every per-vertex and per-joint loop by that much. Those loops run with subnormal
// inputs and results treated as zero (SSE's DAZ and FTZ flags), set on entry and restored on
// exit; at model scale the difference is nothing.

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace rig {

// Sets flush-to-zero and denormals-are-zero for the calling thread while alive; restores the
// previous control state. A no-op where SSE is absent.
class ScopedFlushDenormals {
 public:
#if defined(__SSE2__)
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    _mm_setcsr(saved_ | kFlags);
  }
  ~ScopedFlushDenormals() {
    _mm_setcsr(saved_);
  }
  static constexpr unsigned kFlags = 0x8040;  // FTZ (bit 15) | DAZ (bit 6)

 private:
  unsigned saved_;
#endif
 public:
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;
};

}  // namespace rig
