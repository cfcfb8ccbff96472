// What the editor frames: the model without far-off non-deforming joints, and the selection.

#include "session/camera_view.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "rig/deforming.h"
#include "rig/demo_rig.h"
#include "rig/transform.h"

namespace {

// The demo arm with an extra root far away that weights nothing (a camera or helper node).
rig::Rig arm_with_far_helper() {
  rig::Rig r;
  EXPECT_TRUE(rig::make_demo_rig("arm", &r));
  rig::Skeleton& s = r.skeleton;
  const glm::mat4 far = glm::translate(glm::mat4(1.0f), glm::vec3(1000.0f, 0.0f, 0.0f));
  s.names.push_back("camera_helper");
  s.parents.push_back(-1);
  s.rest_local.push_back(far);
  rig::Transform trs;
  EXPECT_TRUE(rig::decompose(far, &trs));
  s.rest_trs.push_back(trs);
  s.inverse_bind.push_back(glm::inverse(far));
  s.flags.push_back(0);
  for (rig::Clip& c : r.clips) c.joints.emplace_back();
  return r;
}

TEST(CameraView, FramingLeavesOutFarOffJointsThatWeightNothing) {
  const rig::Rig r = arm_with_far_helper();
  const std::vector<uint8_t> deforming = rig::deforming_joints(r);
  ASSERT_EQ(deforming.size(), 6u);
  EXPECT_EQ(deforming[5], 0);
  rig::Pose pose;
  pose.reset(r.skeleton, nullptr);
  pose.evaluate_rest(r.skeleton);
  std::vector<glm::vec3> scratch;
  const render::Bounds with = session::framing_bounds(r, pose, nullptr, &scratch);
  const render::Bounds without = session::framing_bounds(r, pose, deforming.data(), &scratch);
  EXPECT_GT(with.max.x, 900.0f);
  EXPECT_LT(without.max.x, 10.0f);
  EXPECT_GT(without.radius(), 1.0f);  // the arm itself is still framed
}

// "Frame selected": the joint, its children and the vertices it weights, not the whole model.
TEST(CameraView, SelectionBoundsCoverTheJointsRegionOnly) {
  session::RigSession s;
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("mannequin", &r));
  s.reset(std::move(r));
  ASSERT_TRUE(s.evaluate(0.0f, false, true));
  const int head = rig::find_joint(s.rig().skeleton, "head");
  ASSERT_GE(head, 0);
  std::vector<glm::vec3> scratch;
  const render::Bounds sel = session::selection_bounds(s, head, &scratch);
  const render::Bounds all = render::mesh_bounds(s.rig());
  ASSERT_FALSE(sel.empty());
  EXPECT_LT(sel.radius(), 0.5f * all.radius());
  EXPECT_GT(sel.min.y, all.min.y + 0.5f * (all.max.y - all.min.y));  // the head is in the upper half
  EXPECT_TRUE(session::selection_bounds(s, -1, &scratch).empty());
  EXPECT_TRUE(session::selection_bounds(s, 999, &scratch).empty());
}

}  // namespace
