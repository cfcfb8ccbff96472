#include "rig/demo_rig.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "rig/pose.h"
#include "rig/skinning.h"
#include "test_math.h"

namespace {

TEST(DemoRig, EveryDemoIsValidAndAnimated) {
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r)) << name;
    EXPECT_EQ(rig::validate(r), "") << name;
    EXPECT_EQ(r.source, "demo:" + name);
    ASSERT_FALSE(r.meshes.empty());
    ASSERT_EQ(r.clips.size(), 1u);
    EXPECT_GT(r.clips[0].channel_count(), 0);
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front().message;
  }
  rig::Rig none;
  EXPECT_FALSE(rig::make_demo_rig("dragon", &none));
}

TEST(DemoRig, ArmBendsAtMidClip) {
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("arm", &r));
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 0.5f, true);
  const rig::Mesh& m = r.meshes[0];
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), m.authored, m.positions.data(),
                         m.normals.data(), m.vertex_count(), p.data(), n.data());
  // The tip leaves the X axis when the elbow bends.
  float max_y = 0.0f;
  for (const glm::vec3& v : p) max_y = std::max(max_y, v.y);
  EXPECT_GT(max_y, 1.0f);
  // At t = 0 every key is the rest pose: the mesh sits at its bind positions.
  pose.evaluate(r.skeleton, r.clips[0], 0.0f, true);
  rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), m.authored, m.positions.data(), nullptr,
                         m.vertex_count(), p.data(), nullptr);
  for (size_t v = 0; v < p.size(); ++v) ASSERT_TRUE(testing_math::near_vec3(p[v], m.positions[v], 1e-4f));
}

}  // namespace
