// The Scene panel's count lines agree with their numbers: "1 mesh", "1 clip", "1 channel" where
// the panel said "1 meshes" and "1 clips", and plurals everywhere else.

#include "ui/scene_text.h"

#include <string>

#include <gtest/gtest.h>

#include "rig/demo_rig.h"

namespace {

std::string mesh_counts(const rig::Rig& r) {
  char line[256];
  ui::format_mesh_counts(r, line, sizeof line);
  return line;
}

std::string joint_counts(const rig::Rig& r) {
  char line[256];
  ui::format_joint_counts(r, line, sizeof line);
  return line;
}

// One of everything: a triangle on one joint that is a bone, one clip animating one joint.
rig::Rig ones() {
  rig::Rig r;
  rig::Mesh m;
  m.name = "tri";
  m.positions = {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
  m.indices = {0, 1, 2};
  r.meshes.push_back(m);
  r.skeleton.names = {"root"};
  r.skeleton.parents = {-1};
  r.skeleton.flags = {rig::kJointIsBone};
  rig::Clip c;
  c.joints.resize(1);
  c.joints[0].rotation.count = 1;
  r.clips.push_back(c);
  return r;
}

TEST(SceneText, OneOfAThingIsSingular) {
  const rig::Rig r = ones();
  ASSERT_EQ(r.clips[0].channel_count(), 1);
  EXPECT_EQ(mesh_counts(r), "1 mesh, 3 vertices, 1 triangle");
  EXPECT_EQ(joint_counts(r), "1 joint (1 bone), 1 clip");
  char line[256];
  ui::format_mesh_line(r.meshes[0], line, sizeof line);
  EXPECT_EQ(std::string(line), "tri: 3 vertices, 1 triangle");
  ui::format_clip_line(r.clips[0], line, sizeof line);
  EXPECT_EQ(std::string(line).substr(std::string(line).rfind(", ")), ", 1 channel");
  EXPECT_EQ(std::string(line).rfind("(unnamed): ", 0), 0u);
}

TEST(SceneText, NoneAndManyArePlural) {
  rig::Rig r;
  EXPECT_EQ(mesh_counts(r), "0 meshes, 0 vertices, 0 triangles");
  EXPECT_EQ(joint_counts(r), "0 joints (0 bones), 0 clips");
  ASSERT_TRUE(rig::make_demo_rig("mannequin", &r));
  size_t bones = 0;
  for (int j = 0; j < r.skeleton.joint_count(); ++j) bones += r.skeleton.is_bone(j) ? 1 : 0;
  ASSERT_GT(bones, 1u);
  EXPECT_EQ(joint_counts(r), std::to_string(r.skeleton.joint_count()) + " joints (" + std::to_string(bones) +
                                 " bones), " +
                                 (r.clips.size() == 1 ? "1 clip" : std::to_string(r.clips.size()) + " clips"));
  char line[256];
  ui::format_clip_line(r.clips[0], line, sizeof line);
  EXPECT_NE(std::string(line).find(", " + std::to_string(r.clips[0].channel_count()) + " channels"), std::string::npos)
      << line;
}

// A buffer too small cuts the line and still ends it.
TEST(SceneText, ASmallBufferCutsTheLine) {
  char line[8];
  ui::format_mesh_counts(ones(), line, sizeof line);
  EXPECT_EQ(std::string(line), "1 mesh,");
}

}  // namespace
