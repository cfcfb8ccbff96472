#include "rig/weight_compare.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "rig/demo_rig.h"
#include "rig/schemes.h"

namespace {

// A rig of `positions` (no triangles) on a two-joint skeleton, without clips.
rig::Rig points(const std::vector<glm::vec3>& positions) {
  rig::Rig r;
  EXPECT_TRUE(rig::make_demo_rig("arm", &r));
  r.clips.clear();
  rig::Mesh m;
  m.positions = positions;
  m.normals.assign(positions.size(), glm::vec3(0, 0, 1));
  r.meshes = {m};
  return r;
}

rig::VertexWeights weights(const std::vector<std::vector<rig::Influence>>& rows) {
  rig::VertexWeights w;
  for (const auto& row : rows) {
    for (const rig::Influence& i : row) w.influences.push_back(i);
    w.offsets.push_back(static_cast<uint32_t>(w.influences.size()));
  }
  return w;
}

// Known answers: disjoint weights are 2 apart, a joint listed twice and an unnormalised vertex are
// the same distribution, a shared position counts once, a vertex without weight is 1 from any.
TEST(WeightCompare, DistancesAgreementAndJointsOnKnownWeights) {
  const rig::Rig r = points({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const rig::VertexWeights a = weights({{{0, 1.0f}},
                                        {{1, 0.25f}, {1, 0.25f}},  // joint 1 twice: 1 after normalising
                                        {{1, 0.5f}},               // the same position: not counted again
                                        {},                        // no weight
                                        {{2, 0.6f}, {3, 0.4f}}});
  const rig::VertexWeights b = weights({{{1, 1.0f}}, {{1, 3.0f}}, {{1, 3.0f}}, {{2, 1.0f}}, {{2, 0.4f}, {3, 0.6f}}});
  const rig::WeightDifference d = rig::compare_weights(r, rig::distinct_positions(r), {a}, {b});
  EXPECT_EQ(d.positions, 4u);
  // L1 per position: 2, 0, 1, 0.4.
  EXPECT_NEAR(d.mean_l1, (2.0 + 0.0 + 1.0 + 0.4) / 4.0, 1e-6);
  EXPECT_NEAR(d.share_above_half, 2.0 / 4.0, 1e-12);
  // Dominant joints: 0/1 differ, 1/1 agree, none/2 differ, 2/3 differ.
  EXPECT_NEAR(d.dominant_agreement, 1.0 / 4.0, 1e-12);
  ASSERT_EQ(d.joints.size(), 4u);
  EXPECT_EQ(d.joints[0].joint, 2u);  // 1 (the unweighted vertex) + 0.2
  EXPECT_NEAR(d.joints[0].l1, 1.2, 1e-6);
  EXPECT_EQ(d.joints[1].joint, 0u);  // ties keep joint order
  EXPECT_EQ(d.joints[2].joint, 1u);
  EXPECT_EQ(d.joints[3].joint, 3u);
}

// Every scheme against itself: 0 apart, every dominant joint agreeing, nothing moves.
TEST(WeightCompare, EverySchemeAgainstItselfIsZeroAndFullAgreement) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  const rig::CandidateSet c = rig::make_candidates(arm.skeleton, rig::Candidates::kBones);
  for (const rig::SchemeInfo& row : rig::schemes()) {
    const std::vector<rig::VertexWeights> w = {rig::compute_weights(row.id, arm.meshes[0], c)};
    const rig::WeightDifference d = rig::compare_weights(arm, rig::distinct_positions(arm), w, w);
    EXPECT_EQ(d.mean_l1, 0.0) << row.name;
    EXPECT_EQ(d.dominant_agreement, 1.0) << row.name;
    EXPECT_TRUE(d.joints.empty()) << row.name;
    const rig::DeformationDifference m = rig::compare_deformation(arm, rig::distinct_positions(arm), w,
                                                                  rig::Skinner::kTopFour, w, rig::Skinner::kTopFour);
    EXPECT_EQ(m.max_percent, 0.0) << row.name;
    EXPECT_EQ(m.moved_over_1_percent, 0u) << row.name;
  }
}

// The deformation: every frame of the arm's 2 s clip at 30 per second (61 poses), in percent of
// its 4.5-unit length; the nearest scheme bends the arm elsewhere than its authored weights.
TEST(WeightCompare, DeformationCountsTheClipsFramesInPercentOfTheHeight) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  ASSERT_EQ(arm.clips.size(), 1u);
  ASSERT_NEAR(arm.clips[0].duration_s, 2.0f, 1e-6f);
  const rig::CandidateSet c = rig::make_candidates(arm.skeleton, rig::Candidates::kBones);
  const std::vector<rig::VertexWeights> file = {arm.meshes[0].authored};
  const std::vector<rig::VertexWeights> nearest = {rig::compute_weights(rig::Scheme::kNearest, arm.meshes[0], c)};
  const rig::DeformationDifference d = rig::compare_deformation(arm, rig::distinct_positions(arm), nearest,
                                                                rig::Skinner::kTopFour, file, rig::Skinner::kTopFour);
  EXPECT_EQ(d.frames, 61u);
  EXPECT_GT(d.height, 4.0);
  EXPECT_GT(d.mean_percent, 0.0);
  EXPECT_GE(d.max_percent, d.mean_percent);
  EXPECT_GT(d.moved_over_1_percent, 0u);
  // Without clips: the rest pose, once.
  arm.clips.clear();
  EXPECT_EQ(rig::compare_deformation(arm, rig::distinct_positions(arm), nearest, rig::Skinner::kTopFour, file,
                                     rig::Skinner::kTopFour)
                .frames,
            1u);
}

// The "4 influences" preview: six equal influences lose a third of their weight in the top 4, so
// a vertex moves between the two skinnings once its joints do; with 4 or fewer nothing moves.
TEST(WeightCompare, TheFourLargestMoveAVertexOnlyWhenItHasMore) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  rig::Mesh& m = arm.meshes[0];
  const std::vector<rig::VertexWeights> four = {m.authored};
  // The two kernels agree to float rounding only (rig/skinning.h).
  EXPECT_LT(rig::compare_deformation(arm, rig::distinct_positions(arm), four, rig::Skinner::kEveryInfluence, four,
                                     rig::Skinner::kTopFour)
                .max_percent,
            1e-3);
  rig::VertexWeights six;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const float w[5] = {0.3f, 0.25f, 0.2f, 0.15f, 0.1f};
    for (uint32_t j = 0; j < 5; ++j) six.influences.push_back({j, w[j]});
    six.offsets.push_back(static_cast<uint32_t>(six.influences.size()));
  }
  const std::vector<rig::VertexWeights> five = {six};
  const rig::DeformationDifference d = rig::compare_deformation(
      arm, rig::distinct_positions(arm), five, rig::Skinner::kEveryInfluence, five, rig::Skinner::kTopFour);
  EXPECT_GT(d.max_percent, 0.1);
  EXPECT_GT(d.moved_over_1_percent, 0u);
}

// The editor's 4-influences view values: zero everywhere on a rig with 4 influences or fewer,
// positive where a vertex has more and its joints move.
TEST(WeightCompare, FourInfluenceMotionIsZeroUnlessAVertexHasMore) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  std::vector<std::vector<float>> motion = rig::four_influence_motion(arm);
  ASSERT_EQ(motion.size(), 1u);
  ASSERT_EQ(motion[0].size(), arm.meshes[0].vertex_count());
  for (float f : motion[0]) ASSERT_EQ(f, 0.0f);
  rig::VertexWeights five;
  for (size_t v = 0; v < arm.meshes[0].vertex_count(); ++v) {
    for (uint32_t j = 0; j < 5; ++j) five.influences.push_back({j, 0.2f});
    five.offsets.push_back(static_cast<uint32_t>(five.influences.size()));
  }
  arm.meshes[0].authored = five;
  motion = rig::four_influence_motion(arm);
  EXPECT_GT(*std::max_element(motion[0].begin(), motion[0].end()), 0.1f);
}

}  // namespace
