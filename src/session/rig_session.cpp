#include "session/rig_session.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/region_colors.h"
#include "rig/deforming.h"
#include "rig/skinning_gap.h"
#include "rig/weight_compare.h"
#include "rig/weight_stats.h"

namespace session {

void RigSession::reset(rig::Rig r, Compute compute, rig::SchemeProgress* progress) {
  cancel_job();
  cache_.clear();
  error_.clear();
  rig_ = std::make_shared<const rig::Rig>(std::move(r));
  const rig::Rig& rig = *rig_;
  loaded_ = true;
  reference_ = make_authored_reference(rig);
  comparison_frames_ = rig::comparison_frames(rig);
  deforming_ = rig::deforming_joints(rig);
  hand_posed_.assign(static_cast<size_t>(rig.skeleton.joint_count()), 0);
  hand_rotations_.assign(static_cast<size_t>(rig.skeleton.joint_count()), glm::quat(1, 0, 0, 0));
  hand_count_ = 0;
  if (heatmap_joint_ >= rig.skeleton.joint_count()) heatmap_joint_ = -1;
  clip_ = rig.clips.empty() ? -1 : 0;
  pose_.reset(rig.skeleton, current_clip());
  palette_.build(palette_.method(), pose_.skinning().data(), rig.skeleton.joint_count());
  height_ = rig::model_height(rig);
  gap_.assign(rig.meshes.size(), {});
  size_t largest = 0;
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    gap_[m].assign(rig.meshes[m].vertex_count(), 0.0f);
    largest = std::max(largest, rig.meshes[m].vertex_count());
  }
  gap_scratch_a_.resize(largest);
  gap_scratch_b_.resize(largest);
  gap_max_ = 0.0f;
  colors_.assign(rig.meshes.size(), {});
  four_motion_.clear();
  need_four_motion();
  const WeightKey wanted = requested_;
  // Something is shown from the start: the file's weights while the wanted ones are computed on
  // the worker, or when `progress` cancels computing them here.
  WeightKey file = wanted;
  file.scheme = rig::Scheme::kAuthored;
  const bool later = compute == Compute::kAuto && for_worker(wanted);
  if (later || wanted.scheme == rig::Scheme::kAuthored || !request(wanted, compute, progress)) {
    request(file, Compute::kNow, nullptr);
    if (later) request(wanted, compute, nullptr);
  }
}

bool RigSession::set_scheme(rig::Scheme scheme, Compute compute, rig::SchemeProgress* progress) {
  WeightKey key = requested_;
  key.scheme = scheme;
  return request(key, compute, progress);
}

bool RigSession::set_candidates(rig::Candidates candidates, Compute compute, rig::SchemeProgress* progress) {
  WeightKey key = requested_;
  key.candidates = candidates;
  return request(key, compute, progress);
}

bool RigSession::set_settings(const rig::SchemeSettings& settings, Compute compute, rig::SchemeProgress* progress) {
  WeightKey key = requested_;
  key.settings = rig::clamped(settings);
  return request(key, compute, progress);
}

bool RigSession::for_worker(const WeightKey& key) const {
  const rig::SchemeInfo& info = rig::scheme_info(key.scheme);
  if (info.work == rig::SchemeWork::kFile) return false;  // a copy
  const size_t vertices = rig_->vertex_count();
  const size_t compared = reference_ ? vertices * comparison_frames_ : 0;
  return info.slow || vertices > background_vertices_ || compared > 10 * background_vertices_;
}

bool RigSession::request(const WeightKey& key, Compute compute, rig::SchemeProgress* progress) {
  requested_ = key;
  if (!loaded_) {
    shown_key_ = key;
    return true;
  }
  if (const std::shared_ptr<const WeightSet>* hit = cache_.find(key)) {
    cancel_job();
    adopt(*hit, key);
    return true;
  }
  const rig::CandidateSet candidates = rig::make_candidates(rig_->skeleton, key.candidates);
  if (compute == Compute::kAuto && for_worker(key)) {
    if (!job_) job_ = std::make_unique<WeightJob>();
    if (job_->busy()) ++cancelled_;
    // Everything the worker reads is its own or shared and immutable: the rig, the reference, a
    // copy of the candidates. A load or a switch meanwhile replaces the session's, never these.
    job_->start(key, [rig = rig_, reference = reference_, candidates, key](rig::SchemeScratch* scratch,
                                                                           rig::SchemeProgress* job_progress) {
      auto set = std::make_shared<WeightSet>();
      const WeightInputs in = WeightInputs::of(*rig, candidates, reference.get());
      std::shared_ptr<const WeightSet> done;
      if (compute_weight_set(in, key, scratch, job_progress, set.get())) done = std::move(set);
      return done;
    });
    return false;
  }
  cancel_job();
  auto set = std::make_shared<WeightSet>();
  if (!compute_weight_set(WeightInputs::of(*rig_, candidates, reference_.get()), key, &scratch_, progress, set.get())) {
    requested_ = shown_key_;
    ++cancelled_;
    return false;
  }
  cache_.insert(set);
  adopt(std::move(set), key);
  return true;
}

void RigSession::adopt(std::shared_ptr<const WeightSet> set, const WeightKey& key) {
  shown_ = std::move(set);
  shown_key_ = key;
  requested_ = key;
  candidate_set_ = rig::make_candidates(rig_->skeleton, key.candidates);
  render::region_colors(*rig_, shown_->weights, &joint_colors_);
  ++weights_version_;
  update_gap();
  recolor();
}

bool RigSession::poll() {
  if (!job_ || !job_->busy()) return false;
  std::shared_ptr<const WeightSet> set;
  if (!job_->poll(&set)) return false;
  if (!set) {
    error_ = std::string("computing the ") + rig::scheme_info(requested_.scheme).label +
             " weights needs more memory than is available";
    requested_ = shown_key_;
    return false;
  }
  const WeightKey key = job_->key();
  cache_.insert(set);
  adopt(std::move(set), key);
  return true;
}

void RigSession::cancel_job() {
  if (!job_ || !job_->busy()) return;
  job_->cancel();
  ++cancelled_;
  requested_ = shown_key_;
}

void RigSession::cancel_computation() {
  cancel_job();
}

const WeightSet* RigSession::cached(rig::Scheme scheme) const {
  WeightKey key = shown_key_;
  key.scheme = scheme;
  const std::shared_ptr<const WeightSet>* hit = cache_.find(key);
  return hit ? hit->get() : nullptr;
}

void RigSession::need_four_motion() {
  if (color_options_.mode == render::ViewMode::kFourInfluences && four_motion_.empty()) {
    four_motion_ = rig::four_influence_motion(*rig_);
    four_moved_ = 0;
    for (const std::vector<float>& mesh : four_motion_)
      for (float percent : mesh) four_moved_ += percent > 1.0f ? 1 : 0;
  }
}

void RigSession::recolor() {
  int painted = heatmap_joint_;
  if (painted < 0) {
    const std::vector<uint32_t>& counts = shown_->weighted_counts;
    uint32_t most = 0;
    for (size_t j = 0; j < counts.size(); ++j) {
      if (counts[j] > most) {
        most = counts[j];
        painted = static_cast<int>(j);
      }
    }
  }
  color_options_.selected_joint = painted;
  color_options_.joint_colors = &joint_colors_;  // set here: a moved session must not point at another
  for (size_t m = 0; m < rig_->meshes.size(); ++m) {
    const rig::Mesh& mesh = rig_->meshes[m];
    color_options_.material = glm::vec3(mesh.color);
    color_options_.reference = &mesh.authored;
    color_options_.motion = m < four_motion_.size() ? four_motion_[m].data() : nullptr;
    color_options_.gap = m < gap_.size() && gap_[m].size() == mesh.vertex_count() ? gap_[m].data() : nullptr;
    render::vertex_colors(shown_->weights[m], color_options_, &colors_[m]);
  }
  ++colors_version_;
}

void RigSession::update_gap() {
  gap_max_ = 0.0f;
  if (color_options_.mode != render::ViewMode::kSkinningGap) return;
  // The shown method's palette (palette_, built for this pose) against the other method's.
  const rig::SkinningMethod other = palette_.method() == rig::SkinningMethod::kLinearBlend
                                        ? rig::SkinningMethod::kDualQuaternion
                                        : rig::SkinningMethod::kLinearBlend;
  gap_palette_.build(other, pose_.skinning().data(), rig_->skeleton.joint_count());
  for (size_t m = 0; m < rig_->meshes.size() && m < gap_.size(); ++m) {
    const rig::Mesh& mesh = rig_->meshes[m];
    if (gap_[m].size() != mesh.vertex_count() || gap_scratch_a_.size() < mesh.vertex_count()) continue;
    gap_max_ = std::max(gap_max_, rig::skinning_gap(palette_, gap_palette_, shown_->packed[m], mesh.positions.data(),
                                                    mesh.vertex_count(), height_, gap_scratch_a_.data(),
                                                    gap_scratch_b_.data(), gap_[m].data()));
  }
}

void RigSession::set_view_mode(render::ViewMode mode) {
  color_options_.mode = mode;
  if (!loaded_) return;
  need_four_motion();
  update_gap();
  recolor();
}

void RigSession::set_heatmap_joint(int joint) {
  heatmap_joint_ = (loaded_ && joint >= 0 && joint < rig_->skeleton.joint_count()) ? joint : -1;
  if (loaded_) recolor();
}

void RigSession::set_highlight_joint(int joint) {
  if (!loaded_ || joint >= rig_->skeleton.joint_count()) joint = -1;
  if (joint < -1) joint = -1;
  if (joint == color_options_.highlight_joint) return;
  color_options_.highlight_joint = joint;
  if (loaded_ && color_options_.mode == render::ViewMode::kDominant) recolor();
}

void RigSession::set_dark_zero_weight(bool dark) {
  color_options_.dark_zero_weight = dark;
  if (loaded_) recolor();
}

void RigSession::set_clip(int clip) {
  clip_ = (clip >= 0 && clip < static_cast<int>(rig_->clips.size())) ? clip : -1;
  pose_.reset(rig_->skeleton, current_clip());
  pose_changed();
}

void RigSession::set_skinning_method(rig::SkinningMethod method) {
  palette_.build(method, pose_.skinning().data(), loaded_ ? rig_->skeleton.joint_count() : 0);
}

void RigSession::pose_changed() {
  // A frame whose pose is the last one's (paused, the camera orbiting, a panel hovered) has
  // nothing to rebuild: the palette holds a copy of the matrices it was built from.
  const int joints = loaded_ ? rig_->skeleton.joint_count() : 0;
  if (joints > 0 && palette_.joint_count() == joints &&
      std::memcmp(palette_.matrices(), pose_.skinning().data(), static_cast<size_t>(joints) * sizeof(glm::mat4)) == 0)
    return;
  palette_.build(palette_.method(), pose_.skinning().data(), joints);
  if (loaded_ && color_options_.mode == render::ViewMode::kSkinningGap) {
    update_gap();
    recolor();
  }
}

bool RigSession::skin_mesh(size_t mesh, glm::vec3* out_positions, glm::vec3* out_normals) const {
  if (!loaded_ || mesh >= rig_->meshes.size()) return false;
  const rig::Mesh& m = rig_->meshes[mesh];
  rig::skinning_method_info(palette_.method())
      .skin(palette_, shown_->packed[mesh], m.positions.data(), out_normals ? m.normals.data() : nullptr,
            m.vertex_count(), out_positions, out_normals);
  return true;
}

bool RigSession::evaluate(float time_s, bool loop, bool bind_pose) {
  bool ok = true;
  if (bind_pose) {
    pose_.evaluate_bind(rig_->skeleton);
    pose_changed();
    return true;  // the bind pose is the file's, never posed by hand
  }
  if (const rig::Clip* c = current_clip()) {
    if (!pose_.evaluate(rig_->skeleton, *c, time_s, loop)) {
      // Not a stale frame: a pose that is known, if not the one asked for.
      pose_.evaluate_rest(rig_->skeleton);
      ok = false;
    }
  } else {
    pose_.evaluate_rest(rig_->skeleton);
  }
  if (hand_count_ > 0) pose_.apply_hand_rotations(rig_->skeleton, hand_posed_.data(), hand_rotations_.data());
  pose_changed();
  return ok;
}

void RigSession::set_hand_rotation(int joint, const glm::quat& rotation) {
  if (joint < 0 || static_cast<size_t>(joint) >= hand_posed_.size()) return;
  const float len = glm::length(rotation);
  if (!(len > 1e-6f) || !std::isfinite(len)) {
    clear_hand_rotation(joint);
    return;
  }
  const size_t j = static_cast<size_t>(joint);
  if (!hand_posed_[j]) ++hand_count_;
  hand_posed_[j] = 1;
  hand_rotations_[j] = rotation / len;
}

void RigSession::clear_hand_rotation(int joint) {
  if (joint < 0 || static_cast<size_t>(joint) >= hand_posed_.size()) return;
  const size_t j = static_cast<size_t>(joint);
  if (hand_posed_[j]) --hand_count_;
  hand_posed_[j] = 0;
  hand_rotations_[j] = glm::quat(1, 0, 0, 0);
}

void RigSession::clear_hand_pose() {
  std::fill(hand_posed_.begin(), hand_posed_.end(), uint8_t{0});
  std::fill(hand_rotations_.begin(), hand_rotations_.end(), glm::quat(1, 0, 0, 0));
  hand_count_ = 0;
}

glm::quat RigSession::hand_rotation(int joint) const {
  return hand_posed(joint) ? hand_rotations_[static_cast<size_t>(joint)] : glm::quat(1, 0, 0, 0);
}

bool RigSession::hand_posed(int joint) const {
  return joint >= 0 && static_cast<size_t>(joint) < hand_posed_.size() && hand_posed_[static_cast<size_t>(joint)];
}

}  // namespace session
