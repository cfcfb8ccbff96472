#include "rig/skinning_palette.h"

#include <algorithm>

#include "rig/skinning.h"

namespace rig {

void SkinningPalette::build(SkinningMethod method, const glm::mat4* skinning, int count) {
  method_ = method;
  const size_t n = static_cast<size_t>(std::max(count, 0));
  // Every vector keeps its capacity: no allocation once grown.
  matrices_.assign(skinning, skinning + n);
  mirrored_ = std::any_of(matrices_.begin(), matrices_.end(),
                          [](const glm::mat4& m) { return glm::determinant(glm::mat3(m)) < 0.0f; });
  non_uniform_ = 0;
  if (skinning_method_info(method).palette == JointPalette::kSkinningMatrices) {
    dual_.clear();
    similar_.resize(n);
    classify_similarity(matrices_.data(), static_cast<int>(n), similar_.data());
    return;
  }
  similar_.clear();
  dual_.resize(n);
  for (size_t j = 0; j < n; ++j)
    if (split_skinning_matrix(matrices_[j], &dual_[j]) == Stretch::kNonUniform) ++non_uniform_;
}

}  // namespace rig
