#pragma once
// What a skinning method reads per joint at one pose: made once per pose from the skinning
// matrices (Pose::skinning(), model x inverse bind), where the joint count is known, and read by
// the method's CPU path and uploaded for its shader (render::JointTexture).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/cache_line_allocator.h"
#include "rig/dual_quaternion.h"
#include "rig/skinning_methods.h"

namespace rig {

class SkinningPalette {
 public:
  // Makes the palette of `method` (its row's JointPalette) from `count` skinning matrices: a copy
  // of them and their classification (classify_similarity) for linear blend, and for dual
  // quaternions each joint split by split_skinning_matrix. Allocates only when `count` exceeds every earlier build's.
  void build(SkinningMethod method, const glm::mat4* skinning, int count);

  SkinningMethod method() const { return method_; }
  int joint_count() const { return static_cast<int>(matrices_.size()); }
  // The skinning matrices built from, joint_count() of them (every method keeps them), starting
  // on a 64-byte cache line.
  const glm::mat4* matrices() const { return matrices_.data(); }
  // JointPalette::kSkinningMatrices: per joint, 1 when its matrix is a rotation times a uniform
  // scale (rig::classify_similarity), which lets rig::skin_packed skip the normals' cofactor
  // there; otherwise null.
  const uint8_t* similar() const { return similar_.empty() ? nullptr : similar_.data(); }
  // JointPalette::kDualQuaternions: joint_count() entries; otherwise null.
  const DualQuatJoint* dual_quaternions() const { return dual_.empty() ? nullptr : dual_.data(); }
  // kDualQuaternions: how many joints have a stretch that is not uniform (Stretch::kNonUniform:
  // non-uniform scale, shear, a mirror), which dual quaternions blend linearly before the rigid
  // part, so they deform as linear blend does there; 0 for other palettes.
  int non_uniform_joints() const { return non_uniform_; }
  // Whether some joint's 3x3 has a negative determinant (a mirror: triangles turn their winding).
  bool mirrored() const { return mirrored_; }

 private:
  SkinningMethod method_ = SkinningMethod::kLinearBlend;
  int non_uniform_ = 0;
  bool mirrored_ = false;
  std::vector<glm::mat4, CacheLineAllocator<glm::mat4>> matrices_;
  std::vector<uint8_t> similar_;     // empty unless the palette is kSkinningMatrices
  std::vector<DualQuatJoint> dual_;  // empty unless it is kDualQuaternions
};

}  // namespace rig
