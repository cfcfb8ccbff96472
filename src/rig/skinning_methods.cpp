#include "rig/skinning_methods.h"

#include "rig/skinning.h"
#include "rig/skinning_dual_quaternion.h"
#include "rig/skinning_palette.h"

namespace rig {

namespace {

void skin_linear_blend_row(const SkinningPalette& palette, const PackedWeights& weights, const glm::vec3* positions,
                           const glm::vec3* normals, size_t count, glm::vec3* out_positions, glm::vec3* out_normals) {
  skin_packed(palette.matrices(), palette.similar(), weights, positions, normals, count, out_positions, out_normals);
}

void skin_dual_quaternion_row(const SkinningPalette& palette, const PackedWeights& weights, const glm::vec3* positions,
                              const glm::vec3* normals, size_t count, glm::vec3* out_positions,
                              glm::vec3* out_normals) {
  skin_dual_quaternion(palette.dual_quaternions(), weights, positions, normals, count, out_positions, out_normals);
}

const std::array<SkinningMethodInfo, kSkinningMethodCount> kMethods = {{
    {SkinningMethod::kLinearBlend, "lbs", "linear blend",
     "blends the joints' matrices by weight (linear blend skinning): fast, but loses volume where a joint twists "
     "or bends far",
     JointPalette::kSkinningMatrices, "skin_linear_blend.glsl", skin_linear_blend_row},
    {SkinningMethod::kDualQuaternion, "dqs", "dual quaternion",
     "blends the joints' rigid motions as dual quaternions (Kavan et al. 2008), scale and shear linearly before "
     "them: keeps volume at twists and bends, may bulge at them",
     JointPalette::kDualQuaternions, "skin_dual_quaternion.glsl", skin_dual_quaternion_row},
}};

}  // namespace

const std::array<SkinningMethodInfo, kSkinningMethodCount>& skinning_methods() {
  return kMethods;
}

const SkinningMethodInfo& skinning_method_info(SkinningMethod method) {
  const size_t i = static_cast<size_t>(method);
  return kMethods[i < kSkinningMethodCount ? i : 0];
}

const char* to_string(SkinningMethod method) {
  return skinning_method_info(method).name;
}

bool parse_skinning_method(const std::string& name, SkinningMethod* out) {
  for (const SkinningMethodInfo& row : kMethods) {
    if (name == row.name) {
      *out = row.id;
      return true;
    }
  }
  return false;
}

}  // namespace rig
