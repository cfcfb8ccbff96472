// The product's CPU skinning (rig::skin_packed with the per-pose similarity classification) on
// every real model against the reference skinner, over each model's first clip.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "io/load.h"
#include "io/test_models.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/skinning.h"

namespace {

class SkinningOnModels : public ::testing::TestWithParam<test_models::Model> {};

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// ||A^T A / s^2 - I||_F of a joint's 3x3, what classify_similarity compares with its tolerance.
float departure(const glm::mat4& m) {
  const glm::mat3 a(m);
  const glm::mat3 g = glm::transpose(a) * a;
  const float s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0f;
  float f2 = 0.0f;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) f2 += std::pow(g[i][k] / s2 - (i == k ? 1.0f : 0.0f), 2.0f);
  return std::sqrt(f2);
}

// Positions within 1e-5 of the model's size and normals within 1e-5 rad plus kSimilarityTolerance
// of skin_linear_blend on the packed weights, at eight times of the first clip (the rest pose
// without one). Also prints what the classification saw and what transforming the normal by the
// blended matrix would cost where every influence is similar (which the kernel does not do).
TEST_P(SkinningOnModels, TheProductPathAgreesWithTheReference) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is absent";
  const io::LoadResult loaded = io::load_rig(model.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  const int joints = r.skeleton.joint_count();
  rig::Pose pose;
  pose.reset(r.skeleton, r.clips.empty() ? nullptr : &r.clips[0]);
  std::vector<uint8_t> similar(static_cast<size_t>(joints));
  float worst_similar = 0.0f, worst_approximation = 0.0f, worst_normal = 0.0f;
  size_t classified = 0, joint_poses = 0, one_influence = 0, all_similar_blends = 0, vertices = 0;
  for (int step = 0; step < 8; ++step) {
    if (r.clips.empty()) {
      pose.evaluate_rest(r.skeleton);
    } else {
      ASSERT_TRUE(pose.evaluate(r.skeleton, r.clips[0], r.clips[0].duration_s * static_cast<float>(step) / 7.0f, true));
    }
    const std::vector<glm::mat4>& skinning = pose.skinning();
    rig::classify_similarity(skinning.data(), joints, similar.data());
    for (int j = 0; j < joints; ++j) {
      ++joint_poses;
      if (!similar[static_cast<size_t>(j)]) continue;
      ++classified;
      worst_similar = std::max(worst_similar, departure(skinning[static_cast<size_t>(j)]));
    }
    for (const rig::Mesh& mesh : r.meshes) {
      const size_t n = mesh.vertex_count();
      if (mesh.normals.size() != n) continue;
      rig::PackedWeights packed;
      rig::pack_weights(mesh.authored, &packed);
      rig::WeightsBuilder b;
      for (size_t v = 0; v < n; ++v)
        for (int k = 0; k < rig::kGpuInfluences; ++k)
          if (packed.weights[v][k] > 0.0f) b.add(static_cast<uint32_t>(v), packed.joints[v][k], packed.weights[v][k]);
      const rig::VertexWeights top4 = b.build(n);
      std::vector<glm::vec3> ref_p(n), ref_n(n), p(n), nn(n);
      rig::skin_linear_blend(skinning.data(), joints, top4, mesh.positions.data(), mesh.normals.data(), n, ref_p.data(),
                             ref_n.data());
      rig::skin_packed(skinning.data(), similar.data(), packed, mesh.positions.data(), mesh.normals.data(), n, p.data(),
                       nn.data());
      float size = 1e-6f;
      for (const glm::vec3& q : ref_p) size = std::max(size, glm::length(q));
      for (size_t v = 0; v < n; ++v) {
        ASSERT_LE(glm::length(p[v] - ref_p[v]), 1e-5f * size) << model.label << " vertex " << v;
        const float normal_error = angle_between(nn[v], ref_n[v]);
        ASSERT_LE(normal_error, 1e-5f + rig::kSimilarityTolerance) << model.label << " vertex " << v;
        worst_normal = std::max(worst_normal, normal_error);
        // The approximation left out: the blended 3x3 itself for vertices whose influences are
        // all similar but not one.
        int count = 0;
        bool all = true;
        glm::mat3 blended(0.0f);
        for (int k = 0; k < rig::kGpuInfluences; ++k) {
          if (!(packed.weights[v][k] > 0.0f)) continue;
          ++count;
          all = all && similar[packed.joints[v][k]];
          blended += glm::mat3(skinning[packed.joints[v][k]]) * packed.weights[v][k];
        }
        ++vertices;
        if (count == 1) ++one_influence;
        if (count < 2 || !all) continue;
        ++all_similar_blends;
        worst_approximation = std::max(worst_approximation, angle_between(blended * mesh.normals[v], ref_n[v]));
      }
    }
  }
  std::printf(
      "%s: %zu of %zu joint poses similar (largest departure %.2e); %zu of %zu vertex poses of one influence; "
      "%zu of several similar ones, by their blended matrix off by up to %.4f rad; product normals off by up "
      "to %.2e rad\n",
      model.label.c_str(), classified, joint_poses, static_cast<double>(worst_similar), one_influence, vertices,
      all_similar_blends, static_cast<double>(worst_approximation), static_cast<double>(worst_normal));
}

INSTANTIATE_TEST_SUITE_P(Real, SkinningOnModels, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

}  // namespace
