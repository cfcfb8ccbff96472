// Dual quaternion skinning on the CPU: the candy wrapper it exists to avoid (a twisted tube keeps
// its cross-section, where linear blend's collapses), antipodal quaternions, scale applied before
// the rigid blend, and normals.

#include "rig/skinning_dual_quaternion.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rig/dual_quaternion.h"
#include "rig/packed_weights.h"
#include "rig/skinning.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"
#include "test_math.h"

namespace {

constexpr float kPi = 3.14159265358979f;

// A tube of radius 1 along x from 0 to 2: `rings` rings of `sides` vertices, joint 0 at the
// origin and joint 1 at x = 1; a vertex's weight on joint 1 rises linearly from 0 at x = 0.5 to 1
// at x = 1.5, so the middle ring (x = 1) is half and half.
struct Tube {
  int rings = 21, sides = 64;
  std::vector<glm::vec3> positions, normals;
  rig::PackedWeights weights;
  Tube() {
    for (int r = 0; r < rings; ++r) {
      const float x = 2.0f * static_cast<float>(r) / static_cast<float>(rings - 1);
      const float w1 = glm::clamp(x - 0.5f, 0.0f, 1.0f);
      for (int s = 0; s < sides; ++s) {
        const float a = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(sides);
        positions.emplace_back(x, std::cos(a), std::sin(a));
        normals.emplace_back(0.0f, std::cos(a), std::sin(a));
        weights.joints.emplace_back(w1 > 0.5f ? 1u : 0u, w1 > 0.5f ? 0u : 1u, 0u, 0u);
        weights.weights.emplace_back(std::max(w1, 1.0f - w1), std::min(w1, 1.0f - w1), 0.0f, 0.0f);
      }
    }
  }
  size_t count() const { return positions.size(); }
  // The area of ring `r` as posed, projected on the plane across the tube (the shoelace formula).
  float ring_area(const std::vector<glm::vec3>& posed, int r) const {
    double area = 0.0;
    for (int s = 0; s < sides; ++s) {
      const glm::vec3& a = posed[static_cast<size_t>(r * sides + s)];
      const glm::vec3& b = posed[static_cast<size_t>(r * sides + (s + 1) % sides)];
      area += 0.5 * (static_cast<double>(a.y) * b.z - static_cast<double>(b.y) * a.z);
    }
    return static_cast<float>(std::abs(area));
  }
};

// Skins the tube under `method` with joint 1 turned `twist_degrees` about the tube's axis.
std::vector<glm::vec3> twisted(const Tube& tube, rig::SkinningMethod method, float twist_degrees) {
  const glm::mat4 skinning[2] = {glm::mat4(1.0f),
                                 glm::rotate(glm::mat4(1.0f), glm::radians(twist_degrees), glm::vec3(1, 0, 0))};
  rig::SkinningPalette palette;
  palette.build(method, skinning, 2);
  std::vector<glm::vec3> posed(tube.count());
  rig::skinning_method_info(method).skin(palette, tube.weights, tube.positions.data(), nullptr, tube.count(),
                                         posed.data(), nullptr);
  return posed;
}

// Issue 14: "a twisted two-bone tube keeps its cross-section area under DQS within 1% and loses
// it under LBS (both measured)". At a 120-degree twist the middle ring's points blend two
// rotations 120 degrees apart: linear blend pulls them to half the radius (cos 60), a quarter of
// the area; dual quaternions turn them by 60 degrees and keep the radius.
TEST(DualQuaternionSkinning, ATwistedTubeKeepsItsCrossSectionWhereLinearBlendCollapses) {
  const Tube tube;
  const float bind = tube.ring_area(tube.positions, tube.rings / 2);
  EXPECT_NEAR(bind, kPi, 0.01f * kPi);  // the polygon of 64 sides is within 1% of the circle
  for (float twist : {60.0f, 120.0f, 170.0f}) {
    const std::vector<glm::vec3> dqs = twisted(tube, rig::SkinningMethod::kDualQuaternion, twist);
    const std::vector<glm::vec3> lbs = twisted(tube, rig::SkinningMethod::kLinearBlend, twist);
    for (int r = 0; r < tube.rings; ++r)
      EXPECT_NEAR(tube.ring_area(dqs, r), bind, 0.01f * bind) << "ring " << r << " twist " << twist;
    const float half = std::cos(glm::radians(0.5f * twist));
    EXPECT_NEAR(tube.ring_area(lbs, tube.rings / 2), bind * half * half, 0.01f * bind) << twist;
    EXPECT_LT(tube.ring_area(lbs, tube.rings / 2), 0.9f * bind) << twist;
  }
}

// q and -q are one rotation: a joint whose quaternion lies in the other hemisphere from the
// vertex's first influence must be flipped before blending. Two joints with the same rotation,
// one stored negated, must move a half-and-half vertex exactly as either does alone; and a 350
// degree turn (stored as the far quaternion) blended with the identity must take the short way,
// -5 degrees, not +175.
TEST(DualQuaternionSkinning, AntipodalQuaternionsBlendTheShortWay) {
  const glm::mat4 turn = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0)) *
                         glm::rotate(glm::mat4(1.0f), glm::radians(100.0f), glm::vec3(0, 0, 1));
  rig::DualQuatJoint joints[2];
  rig::split_skinning_matrix(turn, &joints[0]);
  joints[1] = joints[0];
  joints[1].real = -joints[1].real;
  joints[1].dual = -joints[1].dual;
  rig::PackedWeights w;
  w.joints = {glm::uvec4(0, 1, 0, 0), glm::uvec4(1, 0, 0, 0)};
  w.weights = {glm::vec4(0.5f, 0.5f, 0, 0), glm::vec4(0.5f, 0.5f, 0, 0)};
  const glm::vec3 p[2] = {glm::vec3(1, 2, 3), glm::vec3(-1, 0.5f, 2)};
  glm::vec3 out[2];
  rig::skin_dual_quaternion(joints, w, p, nullptr, 2, out, nullptr);
  for (int v = 0; v < 2; ++v)
    EXPECT_TRUE(testing_math::near_vec3(out[v], glm::vec3(turn * glm::vec4(p[v], 1.0f)), 1e-5f)) << v;

  // The identity and a turn of 350 degrees about z whose quaternion is the far one (w < 0).
  rig::DualQuatJoint far[2];
  rig::split_skinning_matrix(glm::mat4(1.0f), &far[0]);
  const glm::quat q = glm::angleAxis(glm::radians(350.0f), glm::vec3(0, 0, 1));  // w = cos 175 < 0
  ASSERT_LT(q.w, 0.0f);
  far[1] = far[0];
  far[1].real = glm::vec4(q.x, q.y, q.z, q.w);
  rig::PackedWeights half;
  half.joints = {glm::uvec4(0, 1, 0, 0)};
  half.weights = {glm::vec4(0.5f, 0.5f, 0, 0)};
  const glm::vec3 x(1, 0, 0);
  glm::vec3 blended;
  rig::skin_dual_quaternion(far, half, &x, nullptr, 1, &blended, nullptr);
  const glm::vec3 expected(std::cos(glm::radians(-5.0f)), std::sin(glm::radians(-5.0f)), 0.0f);
  EXPECT_TRUE(testing_math::near_vec3(blended, expected, 1e-5f));
}

// Scale is applied before the rigid blend (Kavan et al. 2008, section 4.4): joints that share a
// scale and translate apart move a vertex like linear blend does, and a non-uniformly scaled
// joint's normals stay perpendicular to its surface.
TEST(DualQuaternionSkinning, StretchAppliesFirstAndNormalsStayPerpendicular) {
  const glm::mat4 scale = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.5f, 1.0f));
  const glm::mat4 m[2] = {glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)) * scale,
                          glm::translate(glm::mat4(1.0f), glm::vec3(0, 3, 0)) * scale};
  rig::SkinningPalette palette;
  palette.build(rig::SkinningMethod::kDualQuaternion, m, 2);
  EXPECT_EQ(palette.non_uniform_joints(), 2);
  rig::PackedWeights w;
  w.joints = {glm::uvec4(0, 1, 0, 0)};
  w.weights = {glm::vec4(0.25f, 0.75f, 0, 0)};
  // A point on the plane x + y + z = 1 and its normal.
  const glm::vec3 p(0.2f, 0.3f, 0.5f), n = glm::normalize(glm::vec3(1, 1, 1));
  glm::vec3 dq_p, dq_n, lb_p, lb_n;
  rig::skin_dual_quaternion(palette.dual_quaternions(), w, &p, &n, 1, &dq_p, &dq_n);
  rig::skin_packed(m, nullptr, w, &p, &n, 1, &lb_p, &lb_n);
  EXPECT_TRUE(testing_math::near_vec3(dq_p, lb_p, 1e-5f));
  EXPECT_TRUE(testing_math::near_vec3(dq_n, lb_n, 1e-5f));
  EXPECT_NEAR(glm::length(dq_n), 1.0f, 1e-5f);
  // The posed plane's tangents: images of two directions within x + y + z = 1.
  for (const glm::vec3& d : {glm::vec3(1, -1, 0), glm::vec3(0, 1, -1)}) {
    const glm::vec3 tangent = glm::vec3(scale * glm::vec4(d, 0.0f));
    EXPECT_NEAR(glm::dot(tangent, dq_n), 0.0f, 1e-5f);
  }
}

// A vertex with no weight, and the bind pose: both leave positions and normals as they are.
TEST(DualQuaternionSkinning, UnweightedVerticesAndTheBindPoseKeepTheirPlace) {
  const glm::mat4 m = glm::rotate(glm::mat4(1.0f), 1.0f, glm::vec3(0, 1, 0));
  rig::SkinningPalette palette;
  palette.build(rig::SkinningMethod::kDualQuaternion, &m, 1);
  rig::PackedWeights w;
  w.joints = {glm::uvec4(0)};
  w.weights = {glm::vec4(0.0f)};
  const glm::vec3 p(1, 2, 3), n(0, 0, 1);
  glm::vec3 out_p, out_n;
  rig::skin_dual_quaternion(palette.dual_quaternions(), w, &p, &n, 1, &out_p, &out_n);
  EXPECT_EQ(out_p, p);
  EXPECT_EQ(out_n, n);
  const glm::mat4 identity(1.0f);
  palette.build(rig::SkinningMethod::kDualQuaternion, &identity, 1);
  w.weights = {glm::vec4(1, 0, 0, 0)};
  rig::skin_dual_quaternion(palette.dual_quaternions(), w, &p, &n, 1, &out_p, &out_n);
  EXPECT_EQ(out_p, p);
  EXPECT_EQ(out_n, n);
}

}  // namespace
