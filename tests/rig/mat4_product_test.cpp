#include "rig/mat4_product.h"

#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

namespace {

glm::mat4 pseudo_random_matrix(uint32_t* state) {
  glm::mat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      *state = *state * 1664525u + 1013904223u;
      m[c][r] = (static_cast<float>(*state >> 8) / 16777216.0f - 0.5f) * 200.0f;
    }
  return m;
}

TEST(Mat4Product, EqualsGlmBitForBit) {
  uint32_t state = 99;
  for (int i = 0; i < 1000; ++i) {
    const glm::mat4 a = pseudo_random_matrix(&state), b = pseudo_random_matrix(&state);
    const glm::mat4 expected = a * b;
    glm::mat4 got;
    rig::multiply(a, b, &got);
    ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << "case " << i;
#if defined(RIGSCOPE_MAT4_AVX)
    if (rig::has_avx()) {
      glm::mat4 wide;
      rig::multiply_avx(a, b, &wide);
      ASSERT_EQ(std::memcmp(&wide, &expected, sizeof wide), 0) << "AVX, case " << i;
    }
#endif
  }
}

TEST(Mat4Product, OutputMayBeTheRightOperand) {
  uint32_t state = 5;
  const glm::mat4 a = pseudo_random_matrix(&state);
  glm::mat4 b = pseudo_random_matrix(&state);
  const glm::mat4 expected = a * b;
  glm::mat4 b2 = b;
  rig::multiply(a, b, &b);
  EXPECT_EQ(std::memcmp(&b, &expected, sizeof b), 0);
#if defined(RIGSCOPE_MAT4_AVX)
  if (rig::has_avx()) {
    rig::multiply_avx(a, b2, &b2);
    EXPECT_EQ(std::memcmp(&b2, &expected, sizeof b2), 0);
  }
#endif
}

}  // namespace
