#include "rig/denormals.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

namespace {

// Kept out of the optimiser's sight so the product is computed at run time.
float multiply(volatile float a, volatile float b) {
  return a * b;
}

TEST(ScopedFlushDenormals, SubnormalResultsAreZeroInsideAndTheStateIsRestored) {
  const float tiny = 1e-30f;  // tiny * tiny = 1e-60: subnormal or below, zero under FTZ
  const float sub = 1e-40f;   // a subnormal input
  EXPECT_NE(multiply(sub, 1.0f), 0.0f);
  {
    rig::ScopedFlushDenormals flush;
    EXPECT_EQ(multiply(sub, 1.0f), 0.0f);    // DAZ: the input counts as zero
    EXPECT_EQ(multiply(tiny, 1e-9f), 0.0f);  // FTZ: the subnormal result becomes zero
    EXPECT_EQ(multiply(2.0f, 3.0f), 6.0f);   // ordinary numbers are untouched
    {
      rig::ScopedFlushDenormals nested;
      EXPECT_EQ(multiply(sub, 1.0f), 0.0f);
    }
    EXPECT_EQ(multiply(sub, 1.0f), 0.0f);  // still inside the outer guard
  }
  EXPECT_NE(multiply(sub, 1.0f), 0.0f);  // restored
}

}  // namespace
