#include "rig/synthetic_rig.h"

#include <string>

#include <gtest/gtest.h>

namespace {

// Every size and seed gives a valid rig, its skeleton in depth-first pre-order, with branches:
// a chain would not exercise the tree printers or the pre-order check.
TEST(SyntheticRig, EverySpecIsValidAndBranches) {
  for (int joints : {2, 3, 9, 65, 300, 4096}) {
    for (uint32_t seed : {1u, 2u, 7u}) {
      rig::SyntheticRigSpec spec;
      spec.vertices = 2000;
      spec.joints = joints;
      spec.seed = seed;
      spec.clip_s = 0.1f;
      const rig::Rig r = rig::make_synthetic_rig(spec);
      const std::string where = std::to_string(joints) + " joints, seed " + std::to_string(seed);
      EXPECT_EQ(r.skeleton.joint_count(), joints) << where;
      EXPECT_EQ(rig::validate(r), "") << where;
      if (joints < 9) continue;
      int branches = 0;
      for (int j = 1; j < joints; ++j) branches += r.skeleton.parents[static_cast<size_t>(j)] != j - 1 ? 1 : 0;
      EXPECT_GT(branches, 0) << where;
    }
  }
}

TEST(SyntheticRig, SameSpecSameRig) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 500;
  spec.joints = 40;
  const rig::Rig a = rig::make_synthetic_rig(spec), b = rig::make_synthetic_rig(spec);
  EXPECT_EQ(a.skeleton.parents, b.skeleton.parents);
  EXPECT_EQ(a.meshes[0].positions.size(), b.meshes[0].positions.size());
}

}  // namespace
