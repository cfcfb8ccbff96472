#include "rig/skinning.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "test_math.h"

namespace {

rig::VertexWeights weights_of(const std::vector<std::vector<rig::Influence>>& per_vertex) {
  rig::WeightsBuilder b;
  for (size_t v = 0; v < per_vertex.size(); ++v)
    for (const rig::Influence& i : per_vertex[v]) b.add(static_cast<uint32_t>(v), i.joint, i.weight);
  return b.build(per_vertex.size());
}

TEST(Skinning, BlendsMatricesByWeight) {
  const glm::mat4 m[2] = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0))};
  const rig::VertexWeights w = weights_of({{{0, 1.0f}}, {{1, 1.0f}}, {{0, 0.5f}, {1, 0.5f}}});
  const glm::vec3 p[3] = {glm::vec3(1, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 0, 0)};
  const glm::vec3 n[3] = {glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
  glm::vec3 op[3], on[3];
  rig::skin_linear_blend(m, 2, w, p, n, 3, op, on);
  EXPECT_TRUE(testing_math::near_vec3(op[0], glm::vec3(1, 0, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(op[1], glm::vec3(1, 2, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(op[2], glm::vec3(1, 1, 0), 1e-6f));
  for (const glm::vec3& v : on) EXPECT_TRUE(testing_math::near_vec3(v, glm::vec3(0, 0, 1), 1e-6f));
}

TEST(Skinning, WeightsThatDoNotSumToOneAreNormalised) {
  const glm::mat4 m[1] = {glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5))};
  const rig::VertexWeights w = weights_of({{{0, 0.3f}}});
  const glm::vec3 p[1] = {glm::vec3(1, 1, 1)};
  glm::vec3 op[1];
  rig::skin_linear_blend(m, 1, w, p, nullptr, 1, op, nullptr);
  EXPECT_TRUE(testing_math::near_vec3(op[0], glm::vec3(1, 1, 6), 1e-5f));
}

TEST(Skinning, UnweightedAndZeroSumVerticesKeepTheirBindPosition) {
  const glm::mat4 m[1] = {glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5))};
  const rig::VertexWeights w = weights_of({{}, {{0, 0.0f}}, {{0, -1.0f}}});
  const glm::vec3 p[3] = {glm::vec3(1, 0, 0), glm::vec3(2, 0, 0), glm::vec3(3, 0, 0)};
  glm::vec3 op[3];
  rig::skin_linear_blend(m, 1, w, p, nullptr, 3, op, nullptr);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(testing_math::near_vec3(op[i], p[i], 0.0f));
}

TEST(Skinning, NormalsStayPerpendicularUnderNonUniformScale) {
  // A 45-degree surface scaled by 2 along X: its normal must tilt towards X less, not more.
  const glm::mat4 m[1] = {glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1))};
  const rig::VertexWeights w = weights_of({{{0, 1.0f}}});
  const glm::vec3 p[1] = {glm::vec3(0)};
  const glm::vec3 n[1] = {glm::normalize(glm::vec3(1, 1, 0))};
  glm::vec3 op[1], on[1];
  rig::skin_linear_blend(m, 1, w, p, n, 1, op, on);
  const glm::vec3 tangent = glm::vec3(m[0] * glm::vec4(1, -1, 0, 0));  // lies in the surface
  EXPECT_NEAR(glm::dot(on[0], tangent), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(on[0]), 1.0f, 1e-6f);
}

TEST(Skinning, MirroredMatricesKeepNormalsFacingOut) {
  glm::mat4 mirror(1.0f);
  mirror[0][0] = -1.0f;
  const rig::VertexWeights w = weights_of({{{0, 1.0f}}});
  const glm::vec3 p[1] = {glm::vec3(1, 0, 0)};
  const glm::vec3 n[1] = {glm::vec3(1, 0, 0)};  // points away from the origin
  glm::vec3 op[1], on[1];
  rig::skin_linear_blend(&mirror, 1, w, p, n, 1, op, on);
  EXPECT_TRUE(testing_math::near_vec3(op[0], glm::vec3(-1, 0, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(on[0], glm::vec3(-1, 0, 0), 1e-6f));
}

}  // namespace
