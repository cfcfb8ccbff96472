#include "rig/skinning_methods.h"

#include "rig/skinning.h"

namespace rig {

namespace {

const std::array<SkinningMethodInfo, kSkinningMethodCount> kMethods = {{
    {SkinningMethod::kLinearBlend, "lbs", "linear blend",
     "blends the joints' matrices by weight (linear blend skinning)", JointPalette::kSkinningMatrices,
     "skin_linear_blend.glsl", skin_packed},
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
