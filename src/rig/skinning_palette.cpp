#include "rig/skinning_palette.h"

#include <algorithm>

#include "rig/skinning.h"

namespace rig {

void SkinningPalette::build(SkinningMethod method, const glm::mat4* skinning, int count) {
  method_ = method;
  count_ = std::max(count, 0);
  const size_t n = static_cast<size_t>(count_);
  matrices_.assign(skinning, skinning + n);  // capacity is kept: no allocation once grown
  mirrored_ = std::any_of(matrices_.begin(), matrices_.end(),
                          [](const glm::mat4& m) { return glm::determinant(glm::mat3(m)) < 0.0f; });
  non_uniform_ = 0;
  dual_count_ = 0;
  similar_count_ = 0;
  if (skinning_method_info(method).palette == JointPalette::kSkinningMatrices) {
    similar_.resize(n);
    classify_similarity(matrices_.data(), count_, similar_.data());
    similar_count_ = count_;
    return;
  }
  dual_.resize(n);
  for (size_t j = 0; j < n; ++j)
    if (split_skinning_matrix(matrices_[j], &dual_[j]) == Stretch::kNonUniform) ++non_uniform_;
  dual_count_ = count_;
}

}  // namespace rig
