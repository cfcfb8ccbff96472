#include "rig/dual_quaternion.h"

#include <cmath>

#include <Eigen/Dense>
#include <glm/gtc/quaternion.hpp>

#include "rig/transform.h"

namespace rig {

namespace {

constexpr double kTolerance = 1e-5;

// The rotation part of `a` (a = rotation x stretch, the rotation proper): the polar
// decomposition from the singular value decomposition a = U diag(s) V^T, rotation U V^T with the
// column of the smallest singular value flipped when that would be a reflection, so that a
// mirror lands in the stretch.
glm::dmat3 rotation_of(const glm::dmat3& a) {
  Eigen::Matrix3d m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m(r, c) = a[c][r];
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) = -u.col(2);  // singular values come sorted
  const Eigen::Matrix3d rot = u * v.transpose();
  glm::dmat3 out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = rot(r, c);
  return out;
}

// Whether the columns of `a` are orthonormal and right-handed within kTolerance: then `a` is its
// own rotation and the stretch is the identity, without a decomposition.
bool is_rotation(const glm::dmat3& a) {
  const glm::dmat3 g = glm::transpose(a) * a;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (std::abs(g[c][r] - (c == r ? 1.0 : 0.0)) > kTolerance) return false;
  return glm::determinant(a) > 0.0;
}

}  // namespace

Stretch split_skinning_matrix(const glm::mat4& skinning, DualQuatJoint* out) {
  if (!is_finite(skinning)) {
    *out = DualQuatJoint{glm::vec4(0, 0, 0, 1), glm::vec4(0.0f), glm::vec4(1, 1, 1, 0), glm::vec4(0.0f)};
    return Stretch::kNonUniform;
  }
  const glm::dmat3 a = glm::dmat3(glm::mat3(skinning));
  const glm::dvec3 t(skinning[3]);
  const bool rigid = is_rotation(a);
  const glm::dmat3 rot = rigid ? a : rotation_of(a);
  glm::dmat3 s = rigid ? glm::dmat3(1.0) : glm::transpose(rot) * a;
  s = 0.5 * (s + glm::transpose(s));  // symmetric up to rounding; make it exactly so
  const glm::dquat real = glm::normalize(glm::quat_cast(rot));
  const glm::dquat dual = 0.5 * (glm::dquat(0.0, t.x, t.y, t.z) * real);
  out->real = glm::vec4(real.x, real.y, real.z, real.w);
  out->dual = glm::vec4(dual.x, dual.y, dual.z, dual.w);
  out->stretch0 = glm::vec4(s[0][0], s[1][1], s[2][2], s[1][0]);
  out->stretch1 = glm::vec4(s[2][0], s[2][1], 0.0f, 0.0f);
  if (rigid) return Stretch::kNone;
  const double scale = (s[0][0] + s[1][1] + s[2][2]) / 3.0;
  double off = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) off = std::max(off, std::abs(s[c][r] - (c == r ? scale : 0.0)));
  if (!(scale > 0.0) || off > kTolerance * scale) return Stretch::kNonUniform;
  return std::abs(scale - 1.0) <= kTolerance ? Stretch::kNone : Stretch::kUniform;
}

}  // namespace rig
