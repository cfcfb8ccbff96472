#include "rig/pose.h"

#include <algorithm>

#include <cassert>
#include <cmath>

#include "rig/denormals.h"
#include "rig/detail/sampling_cursor.h"
#include "rig/mat4_product.h"
#include "rig/transform.h"

namespace rig {

void skinning_matrices(int count, const glm::mat4* model, const glm::mat4* inverse_bind, glm::mat4* skinning) {
  for (int i = 0; i < count; ++i) multiply(model[i], inverse_bind[i], &skinning[i]);
}

// x * 0 is 0 for a finite x and NaN for an infinity or NaN, and a NaN survives every later
// addition: one pass, no branches.
bool all_finite(const glm::mat4* m, int count) {
  glm::vec4 acc(0.0f);
  for (int i = 0; i < count; ++i) acc += m[i][0] * 0.0f + m[i][1] * 0.0f + m[i][2] * 0.0f + m[i][3] * 0.0f;
  return acc == acc;
}

namespace {

// model = model[parent] * local and skinning = model * inverse_bind in one pass, so each model matrix is used while it
// is still in registers. The loop is written once for both products; always_inline makes the compiler expand it inside
// the AVX function, where multiply_avx can be inlined too.
template <void (*kMultiply)(const glm::mat4&, const glm::mat4&, glm::mat4*)>
__attribute__((always_inline)) inline void model_and_skinning_with(const Skeleton& skeleton, const glm::mat4* local,
                                                                   glm::mat4* model, glm::mat4* skinning) {
  const int n = skeleton.joint_count();
  const int32_t* parents = skeleton.parents.data();
  const glm::mat4* inverse_bind = skeleton.inverse_bind.data();
  for (int i = 0; i < n; ++i) {
    const int32_t p = parents[i];
    if (p < 0) {
      model[i] = local[i];
    } else {
      kMultiply(model[p], local[i], &model[i]);
    }
    kMultiply(model[i], inverse_bind[i], &skinning[i]);
  }
}

#if defined(RIGSCOPE_MAT4_AVX)
__attribute__((target("avx"))) void model_and_skinning_avx(const Skeleton& skeleton, const glm::mat4* local,
                                                           glm::mat4* model, glm::mat4* skinning) {
  model_and_skinning_with<multiply_avx>(skeleton, local, model, skinning);
}
#endif

void model_and_skinning(const Skeleton& skeleton, const glm::mat4* local, glm::mat4* model, glm::mat4* skinning) {
#if defined(RIGSCOPE_MAT4_AVX)
  if (has_avx()) return model_and_skinning_avx(skeleton, local, model, skinning);
#endif
  model_and_skinning_with<multiply>(skeleton, local, model, skinning);
}

}  // namespace

int Pose::hold_overflowed_joints(const Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  held_joints_ = 0;
  if (all_finite(skinning_.data(), n)) return 0;
  // Rare: finite but huge keys or rest transforms overflowed in a product. In parent-before-child
  // order, a joint whose model matrix is not finite takes its parent's frame (a root, the
  // identity); its children are recomputed from it and keep their own offsets.
  for (int i = 0; i < n; ++i) {
    const int32_t p = skeleton.parents[i];
    if (is_finite(skinning_[i]) && is_finite(model_[i])) continue;
    glm::mat4 model = p < 0 ? local_[i] : model_[p] * local_[i];
    bool held = !is_finite(model);
    if (held) model = p < 0 ? glm::mat4(1.0f) : model_[p];
    model_[i] = model;
    skinning_[i] = model * skeleton.inverse_bind[i];
    if (!is_finite(skinning_[i])) {
      skinning_[i] = glm::mat4(1.0f);
      held = true;
    }
    held_joints_ += held ? 1 : 0;
  }
  return held_joints_;
}

Pose::Pose() = default;
Pose::~Pose() = default;
Pose::Pose(Pose&&) noexcept = default;
Pose& Pose::operator=(Pose&&) noexcept = default;

void Pose::reset(const Skeleton& skeleton, const Clip* clip) {
  const size_t n = static_cast<size_t>(skeleton.joint_count());
  local_.assign(n, glm::mat4(1.0f));
  model_.assign(n, glm::mat4(1.0f));
  skinning_.assign(n, glm::mat4(1.0f));
  clip_ = clip;
  if (clip) {
    if (!cursor_) cursor_ = std::make_unique<detail::SamplingCursor>();
    cursor_->reset(*clip, skeleton);
  }
  evaluate_rest(skeleton);
}

bool Pose::evaluate(const Skeleton& skeleton, const Clip& clip, float time_s, bool loop) {
  // The cache holds another clip's segments (or none): sampling would read them as this clip's
  // keys, or index past its arrays.
  const bool reset_for_clip = &clip == clip_ && cursor_;
  assert(reset_for_clip && "Pose::evaluate: the clip is not the one given to reset()");
  if (!reset_for_clip) {
    ++refused_evaluations_;
    return false;
  }
  ScopedFlushDenormals flush;
  detail::sample_clip(clip, skeleton, clip_time(clip, time_s, loop), cursor_.get(), &local_);
  model_and_skinning(skeleton, local_.data(), model_.data(), skinning_.data());
  hold_overflowed_joints(skeleton);
  return true;
}

void Pose::apply_hand_rotations(const Skeleton& skeleton, const uint8_t* posed, const glm::quat* rotations) {
  const int n = std::min(skeleton.joint_count(), static_cast<int>(local_.size()));
  for (int i = 0; i < n; ++i)
    if (posed[i]) local_[i] = local_[i] * glm::mat4_cast(rotations[i]);
  model_and_skinning(skeleton, local_.data(), model_.data(), skinning_.data());
  hold_overflowed_joints(skeleton);
}

void Pose::evaluate_rest(const Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  for (int i = 0; i < n; ++i) local_[i] = skeleton.rest_local[i];
  model_and_skinning(skeleton, local_.data(), model_.data(), skinning_.data());
  hold_overflowed_joints(skeleton);
}

void Pose::evaluate_bind(const Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  for (int i = 0; i < n; ++i) {
    const glm::mat4& ib = skeleton.inverse_bind[i];
    const float det = glm::determinant(ib);
    model_[i] = (std::isfinite(det) && std::fabs(det) > 1e-20f) ? glm::inverse(ib) : glm::mat4(1.0f);
  }
  for (int i = 0; i < n; ++i) {
    const int32_t p = skeleton.parents[i];
    local_[i] = p < 0 ? model_[i] : glm::inverse(model_[p]) * model_[i];
  }
  skinning_matrices(n, model_.data(), skeleton.inverse_bind.data(), skinning_.data());
  hold_overflowed_joints(skeleton);
}

}  // namespace rig
