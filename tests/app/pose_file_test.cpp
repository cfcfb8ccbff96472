#include "app/pose_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/scratch_dir.h"
#include "rig/demo_rig.h"
#include "rig/euler.h"

namespace {

session::RigSession arm_session() {
  session::RigSession s;
  rig::Rig r;
  EXPECT_TRUE(rig::make_demo_rig("arm", &r));
  s.reset(std::move(r));
  return s;
}

std::string write_file(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/pose.json";
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

TEST(PoseFile, EulerAnglesAndQuaternionsSetTheNamedJointsAndSaveBack) {
  const std::string dir = scratch::fresh_dir("pose_file");
  session::RigSession s = arm_session();
  const std::string path = write_file(
      dir, R"({"joints": {"elbow": {"euler_xyz_deg": [0, 0, 45]}, "forearm": {"quaternion": [0, 0, 1, 1]}}})");
  ASSERT_EQ(app::apply_pose_file(path, &s), "");
  const int elbow = rig::find_joint(s.rig().skeleton, "elbow"), forearm = rig::find_joint(s.rig().skeleton, "forearm");
  EXPECT_EQ(s.hand_posed_count(), 2);
  EXPECT_NEAR(rig::euler_xyz_degrees(s.hand_rotation(elbow)).z, 45.0f, 1e-3f);
  EXPECT_NEAR(s.hand_rotation(forearm).w, 0.70710677f, 1e-6f);  // normalised
  // What "save pose" writes reads back to the same rotations.
  const std::string saved = write_file(dir, app::pose_file_json(s));
  session::RigSession back = arm_session();
  ASSERT_EQ(app::apply_pose_file(saved, &back), "");
  for (int j : {elbow, forearm})
    EXPECT_NEAR(glm::abs(glm::dot(back.hand_rotation(j), s.hand_rotation(j))), 1.0f, 1e-6f);
}

// A file replaces the hand pose: joints it leaves out lose their rotation (the editor's "load").
TEST(PoseFile, AFileReplacesTheWholeHandPose) {
  const std::string dir = scratch::fresh_dir("pose_file_replace");
  session::RigSession s = arm_session();
  const int elbow = rig::find_joint(s.rig().skeleton, "elbow"), wrist = rig::find_joint(s.rig().skeleton, "wrist");
  s.set_hand_rotation(wrist, rig::quat_from_euler_xyz_degrees(glm::vec3(30, 0, 0)));
  ASSERT_EQ(app::apply_pose_file(write_file(dir, R"({"joints": {"elbow": {"euler_xyz_deg": [0, 0, 45]}}})"), &s), "");
  EXPECT_EQ(s.hand_posed_count(), 1);
  EXPECT_TRUE(s.hand_posed(elbow));
  EXPECT_FALSE(s.hand_posed(wrist));
}

TEST(PoseFile, AnythingElseIsOneLineAndLeavesThePoseAsItWas) {
  const std::string dir = scratch::fresh_dir("pose_file_bad");
  for (const auto& [text, error] : std::vector<std::pair<std::string, std::string>>{
           {"not json", "not JSON"},
           {R"({"bones": {}})", "expected {\"joints\""},
           {R"({"joints": {"nope": {"euler_xyz_deg": [0, 0, 1]}}})", "no joint named 'nope'"},
           {R"({"joints": {"elbow": {"euler_xyz_deg": [0, 1]}}})", "euler_xyz_deg needs 3 finite numbers"},
           {R"({"joints": {"elbow": {"quaternion": [0, 0, 0, 0]}}})", "a zero quaternion"},
           {R"({"joints": {"elbow": {"quaternion": [0, 0, "a", 1]}}})", "quaternion needs 4 finite numbers"},
           {R"({"joints": {"elbow": {"spin": 3}}})", "needs \"quaternion\" or \"euler_xyz_deg\""},
           {R"({"joints": {"elbow": {"euler_xyz_deg": [0, 0, 10]}, "nope": {"euler_xyz_deg": [0, 0, 1]}}})",
            "no joint named 'nope'"}}) {
    session::RigSession s = arm_session();
    const std::string result = app::apply_pose_file(write_file(dir, text), &s);
    EXPECT_NE(result.find(error), std::string::npos) << text << " -> " << result;
    EXPECT_EQ(result.find('\n'), std::string::npos);
    EXPECT_EQ(s.hand_posed_count(), 0) << text;  // all or nothing
  }
  session::RigSession s = arm_session();
  EXPECT_NE(app::apply_pose_file(dir + "/absent.json", &s).find("cannot read"), std::string::npos);
}

}  // namespace
