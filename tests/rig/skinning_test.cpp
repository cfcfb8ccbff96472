#include "rig/skinning.h"

#include <string>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "rig/pose.h"
#include "rig/synthetic_rig.h"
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

TEST(SkinPacked, AgreesWithTheGeneralSkinnerForUpToFourInfluences) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 3001;  // not a multiple of anything: the last vertex takes the portable path
  spec.joints = 20;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  const rig::Mesh& m = r.meshes[0];
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 0.7f, true);
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  packed.weights[5] = glm::vec4(0.0f);  // an unweighted vertex keeps its bind position
  rig::VertexWeights general = m.authored;
  for (rig::Influence* i = general.influences.data() + general.offsets[5];
       i != general.influences.data() + general.offsets[6]; ++i)
    i->weight = 0.0f;
  const size_t n = m.vertex_count();
  // The posed matrices, and the same mirrored (negative determinants: normals must flip back).
  std::vector<glm::mat4> mirrored = pose.skinning();
  for (glm::mat4& s : mirrored) s = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)) * s;
  const std::vector<glm::mat4>* both[] = {&pose.skinning(), &mirrored};
  for (const std::vector<glm::mat4>* matrices : both) {
    std::vector<glm::vec3> p1(n), n1(n);
    rig::skin_linear_blend(matrices->data(), r.skeleton.joint_count(), general, m.positions.data(), m.normals.data(),
                           n, p1.data(), n1.data());
    for (rig::SkinKernel k : {rig::SkinKernel::kPortable, rig::SkinKernel::kSse, rig::SkinKernel::kAvx2}) {
      std::vector<glm::vec3> p2(n), n2(n);
      const rig::SkinKernel ran = rig::skin_packed_with(k, matrices->data(), packed, m.positions.data(),
                                                        m.normals.data(), n, p2.data(), n2.data());
      const std::string what = "kernel " + std::to_string(static_cast<int>(ran));
      for (size_t v = 0; v < n; ++v) {
        ASSERT_TRUE(testing_math::near_vec3(p1[v], p2[v], 1e-5f)) << what << " vertex " << v;
        ASSERT_TRUE(testing_math::near_vec3(n1[v], n2[v], 1e-5f)) << what << " vertex " << v;
      }
      EXPECT_EQ(p2[5], m.positions[5]) << what;
      std::vector<glm::vec3> only(n);
      rig::skin_packed_with(k, matrices->data(), packed, m.positions.data(), nullptr, n, only.data(), nullptr);
      EXPECT_EQ(only, p2) << what;
    }
  }
}

}  // namespace
