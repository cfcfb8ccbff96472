// The Skeleton panel's rows: the whole tree at its depths, and the "deforming only" tree with the
// joints that weight nothing left out and their children moved up.

#include "session/joint_rows.h"

#include <gtest/gtest.h>

namespace {

// scene -> armature -> {hips -> {spine -> head, helper -> hand}, camera}: parents first.
rig::Skeleton tree() {
  rig::Skeleton s;
  s.names = {"scene", "armature", "hips", "spine", "head", "helper", "hand", "camera"};
  s.parents = {-1, 0, 1, 2, 3, 2, 5, 0};
  return s;
}

TEST(JointRows, EveryJointAtItsDepth) {
  session::JointRows rows;
  session::all_joint_rows(tree(), &rows);
  EXPECT_EQ(rows.joints, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(rows.depths, (std::vector<int>{0, 1, 2, 3, 4, 3, 4, 1}));
  session::all_joint_rows(rig::Skeleton{}, &rows);
  EXPECT_TRUE(rows.joints.empty());
  EXPECT_TRUE(rows.depths.empty());
}

TEST(JointRows, TheDeformingTreeLeavesOutJointsThatWeightNothingAndMovesTheirChildrenUp) {
  session::JointRows rows;
  // scene, armature, helper and camera weight nothing: hips becomes a root, hand its child.
  session::deforming_joint_rows(tree(), {0, 0, 5, 3, 9, 0, 2, 0}, &rows);
  EXPECT_EQ(rows.joints, (std::vector<int>{2, 3, 4, 6}));
  EXPECT_EQ(rows.depths, (std::vector<int>{0, 1, 2, 1}));
  // Two separate deforming branches under a non-deforming root: two roots.
  session::deforming_joint_rows(tree(), {0, 0, 0, 1, 0, 0, 1, 0}, &rows);
  EXPECT_EQ(rows.joints, (std::vector<int>{3, 6}));
  EXPECT_EQ(rows.depths, (std::vector<int>{0, 0}));
  // Everything deforms: the whole tree.
  session::deforming_joint_rows(tree(), std::vector<uint32_t>(8, 1), &rows);
  session::JointRows all;
  session::all_joint_rows(tree(), &all);
  EXPECT_EQ(rows.joints, all.joints);
  EXPECT_EQ(rows.depths, all.depths);
  // Counts shorter than the skeleton (or none): the missing joints weight nothing.
  session::deforming_joint_rows(tree(), {0, 0, 1}, &rows);
  EXPECT_EQ(rows.joints, (std::vector<int>{2}));
  session::deforming_joint_rows(tree(), {}, &rows);
  EXPECT_TRUE(rows.joints.empty());
  EXPECT_TRUE(rows.depths.empty());
}

}  // namespace
