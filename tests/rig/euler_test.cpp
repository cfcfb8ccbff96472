// XYZ Euler angles in degrees: the order (X first, then Y, then Z about fixed axes), the round
// trip through quaternions, gimbal lock and quaternions that are not unit.

#include "rig/euler.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_math.h"

namespace {

using testing_math::near_vec3;
using testing_math::same_rotation;

glm::quat about(float degrees, const glm::vec3& axis) {
  return glm::angleAxis(glm::radians(degrees), axis);
}

const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

TEST(Euler, SingleAxisRotationsReadAsThatAxis) {
  EXPECT_TRUE(near_vec3(rig::euler_xyz_degrees(about(90.0f, kX)), glm::vec3(90, 0, 0), 1e-4f));
  EXPECT_TRUE(near_vec3(rig::euler_xyz_degrees(about(-45.0f, kY)), glm::vec3(0, -45, 0), 1e-4f));
  EXPECT_TRUE(near_vec3(rig::euler_xyz_degrees(about(170.0f, kZ)), glm::vec3(0, 0, 170), 1e-4f));
  EXPECT_TRUE(near_vec3(rig::euler_xyz_degrees(glm::quat(1, 0, 0, 0)), glm::vec3(0), 1e-6f));
}

// X is applied first: the rotation is Rz * Ry * Rx, and another order reads differently.
TEST(Euler, XIsAppliedFirstThenYThenZ) {
  const glm::quat xyz = about(30.0f, kZ) * about(20.0f, kY) * about(10.0f, kX);
  EXPECT_TRUE(near_vec3(rig::euler_xyz_degrees(xyz), glm::vec3(10, 20, 30), 1e-3f));
  EXPECT_TRUE(same_rotation(rig::quat_from_euler_xyz_degrees(glm::vec3(10, 20, 30)), xyz, 1e-6f));
  const glm::quat zyx = about(10.0f, kX) * about(20.0f, kY) * about(30.0f, kZ);
  EXPECT_FALSE(near_vec3(rig::euler_xyz_degrees(zyx), glm::vec3(10, 20, 30), 1.0f));
}

TEST(Euler, AnglesComposeBackToTheQuaternion) {
  for (float x = -175.0f; x <= 175.0f; x += 35.0f)
    for (float y = -85.0f; y <= 85.0f; y += 17.0f)
      for (float z = -175.0f; z <= 175.0f; z += 35.0f) {
        const glm::quat q = rig::quat_from_euler_xyz_degrees(glm::vec3(x, y, z));
        const glm::vec3 e = rig::euler_xyz_degrees(q);
        EXPECT_TRUE(near_vec3(e, glm::vec3(x, y, z), 2e-3f)) << x << " " << y << " " << z;
        EXPECT_TRUE(same_rotation(rig::quat_from_euler_xyz_degrees(e), q, 1e-5f));
      }
}

// At y = +-90 only x - z (or x + z) is defined: the angles returned still give the rotation back.
TEST(Euler, GimbalLockStillComposesBack) {
  for (float y : {90.0f, -90.0f}) {
    const glm::quat q = rig::quat_from_euler_xyz_degrees(glm::vec3(25.0f, y, -40.0f));
    const glm::vec3 e = rig::euler_xyz_degrees(q);
    EXPECT_NEAR(e.y, y, 0.05f);
    EXPECT_TRUE(same_rotation(rig::quat_from_euler_xyz_degrees(e), q, 1e-3f)) << e.x << " " << e.y << " " << e.z;
  }
}

TEST(Euler, ANonUnitQuaternionReadsAsItsRotationAndNaNStaysNaN) {
  const glm::quat q = about(20.0f, kY) * about(60.0f, kX);
  EXPECT_TRUE(near_vec3(rig::euler_xyz_degrees(q * 3.0f), rig::euler_xyz_degrees(q), 1e-4f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isnan(rig::euler_xyz_degrees(glm::quat(nan, 0, 0, 0)).x));
}

}  // namespace
