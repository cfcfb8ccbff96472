#pragma once
// From local joint transforms to model-space matrices and skinning matrices (ozz's
// LocalToModelJob), with buffers allocated once per rig and reused every frame.

#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rig/clip.h"
#include "rig/sampler.h"
#include "rig/skeleton.h"

namespace rig {

namespace detail {
struct SamplingCursor;  // the sampling cache, private to Pose (rig/detail/sampling_cursor.h)
}

// skinning[i] = model[i] * inverse_bind[i]: maps a bind-pose model-space vertex to its posed
// model-space position. All pointers hold `count` matrices.
void skinning_matrices(int count, const glm::mat4* model, const glm::mat4* inverse_bind, glm::mat4* skinning);

// True when every element of the `count` matrices is finite (no infinity, no NaN); what a Pose
// checks after each evaluation, at the cost of one multiply-add per element.
bool all_finite(const glm::mat4* m, int count);

// The per-rig pose state: local, model and skinning matrices plus a private sampling cache for
// the clip given to reset(). reset() allocates; the evaluate functions allocate nothing and leave
// all three arrays filled, with finite model and skinning matrices even when huge keys overflow
// (see held_joints). Movable, not copyable; a moved-from Pose must be reset before evaluate().
class Pose {
 public:
  Pose();
  ~Pose();
  Pose(Pose&&) noexcept;
  Pose& operator=(Pose&&) noexcept;

  // Sizes the buffers for `skeleton` and, if given, the sampling cache for `clip`, which
  // evaluate() then accepts (by address: `clip` must stay where it is and unchanged until the
  // next reset); leaves the rest pose. Allocates.
  void reset(const Skeleton& skeleton, const Clip* clip);
  // Samples `clip` at playback time `time_s` in seconds (looped or clamped, see clip_time) and
  // returns true. `clip` must be the object given to the last reset(), since the cache holds
  // its key segments: any other clip (or none given to reset) is a programmer error that asserts
  // in debug builds; with NDEBUG it is refused: evaluate returns false, leaves every matrix and
  // held_joints() as they were, and counts the call in refused_evaluations().
  bool evaluate(const Skeleton& skeleton, const Clip& clip, float time_s, bool loop);
  // The file's rest pose: every joint at its node transform.
  void evaluate_rest(const Skeleton& skeleton);
  // The bind pose: every joint where its inverse bind matrix puts it, so that skinning matrices
  // are the identity and meshes show their bind positions.
  void evaluate_bind(const Skeleton& skeleton);

  // Poses by hand on top of the last evaluation: every joint j with posed[j] != 0 turns by
  // rotations[j] in its own frame (local = local * rotation), and the model and skinning matrices
  // are recomputed, checked finite as after any evaluation. Both arrays hold one entry per joint;
  // the rotations are unit quaternions. Allocates nothing.
  void apply_hand_rotations(const Skeleton& skeleton, const uint8_t* posed, const glm::quat* rotations);

  const std::vector<glm::mat4>& local() const { return local_; }
  const std::vector<glm::mat4>& model() const { return model_; }
  const std::vector<glm::mat4>& skinning() const { return skinning_; }
  // How many joints the last evaluation held at their parent's frame (or the identity) because
  // their matrices overflowed to infinity or NaN; 0 for any ordinary rig.
  int held_joints() const { return held_joints_; }
  // How many evaluate() calls were refused because their clip was not the one given to reset();
  // 0 in a correct program. Never reset.
  int refused_evaluations() const { return refused_evaluations_; }

 private:
  // After each evaluation: one branch-free finiteness pass over the skinning matrices, and only if
  // it fails, the repair described at held_joints. Returns held_joints().
  int hold_overflowed_joints(const Skeleton& skeleton);

  std::vector<glm::mat4> local_, model_, skinning_;
  int held_joints_ = 0;
  int refused_evaluations_ = 0;
  const Clip* clip_ = nullptr;                      // the clip of the last reset(), or null
  std::unique_ptr<detail::SamplingCursor> cursor_;  // sized for clip_; allocated by reset()
};

}  // namespace rig
