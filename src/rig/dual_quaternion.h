#pragma once
// Dual quaternion skinning's per-joint data (Kavan, Collins, Zara and O'Sullivan, "Geometric
// Skinning with Approximate Dual Quaternion Blending", 2008). A skinning matrix (A | t) is split
// into a stretch S, the symmetric scale and shear that A applies in bind space, and a rigid
// motion (rotation R, translation t) held as a unit dual quaternion, so that x -> R (S x) + t:
// the paper's answer to scaled joints (section 4.4, after Kavan's "two-phase" skinning), where S
// is blended linearly and applied first and only the rigid part is blended as dual quaternions.
// No GL.

#include <cstdint>

#include <glm/glm.hpp>

namespace rig {

// One joint of the dual quaternion palette: four vec4, the layout the GPU reads (four RGBA32F
// texels per joint, shaders/skin_dual_quaternion.glsl). Quaternions are (x, y, z, w).
struct DualQuatJoint {
  glm::vec4 real;      // the rotation R, unit length
  glm::vec4 dual;      // 0.5 (0, t) real: the translation t, in model units
  glm::vec4 stretch0;  // S's xx, yy, zz, xy
  glm::vec4 stretch1;  // S's xz, yz, 0, 0
};
static_assert(sizeof(DualQuatJoint) == 4 * sizeof(glm::vec4), "four texels per joint");

// What a skinning matrix's stretch is. kNonUniform covers shear, scale that differs by axis, a
// mirror (negative determinant: R stays a rotation and S takes the reflection) and a singular 3x3.
enum class Stretch : uint8_t {
  kNone,       // S is the identity within 1e-5 (a rigid joint)
  kUniform,    // S is s times the identity within 1e-5 of s, s > 0 and not 1
  kNonUniform  // anything else: dual quaternions cannot carry it, S applies it linearly
};

// Splits `skinning` (affine; its bottom row is ignored) into `out` and returns what its stretch
// is. Never fails: a finite matrix always has a polar decomposition (a singular one, such as a
// joint scaled to 0, gets some rotation and a singular S that reproduces it). Non-finite entries
// give the identity joint and kNonUniform. Rotation times stretch reproduces the 3x3 to about
// 1e-6 of its largest entry. Allocates nothing.
Stretch split_skinning_matrix(const glm::mat4& skinning, DualQuatJoint* out);

}  // namespace rig
