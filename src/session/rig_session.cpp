#include "session/rig_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/region_colors.h"
#include "rig/deforming.h"
#include "rig/weight_compare.h"
#include "rig/weight_stats.h"

namespace session {

void RigSession::reset(rig::Rig r) {
  rig_ = std::move(r);
  loaded_ = true;
  candidate_set_ = rig::make_candidates(rig_.skeleton, candidates_);
  deforming_ = rig::deforming_joints(rig_);
  hand_posed_.assign(static_cast<size_t>(rig_.skeleton.joint_count()), 0);
  hand_rotations_.assign(static_cast<size_t>(rig_.skeleton.joint_count()), glm::quat(1, 0, 0, 0));
  hand_count_ = 0;
  if (heatmap_joint_ >= rig_.skeleton.joint_count()) heatmap_joint_ = -1;
  weighted_counts_.assign(static_cast<size_t>(rig_.skeleton.joint_count()), 0);
  clip_ = rig_.clips.empty() ? -1 : 0;
  pose_.reset(rig_.skeleton, current_clip());
  weights_.assign(rig_.meshes.size(), rig::VertexWeights{});
  packed_.assign(rig_.meshes.size(), rig::PackedWeights{});
  colors_.assign(rig_.meshes.size(), {});
  four_motion_.clear();
  need_four_motion();
  recompute_weights();
}

double RigSession::set_scheme(rig::Scheme scheme) {
  scheme_ = scheme;
  if (loaded_) recompute_weights();
  return last_compute_ms_;
}

double RigSession::set_candidates(rig::Candidates candidates) {
  candidates_ = candidates;
  if (loaded_) {
    candidate_set_ = rig::make_candidates(rig_.skeleton, candidates_);
    recompute_weights();
  }
  return last_compute_ms_;
}

void RigSession::recompute_weights() {
  const auto start = std::chrono::steady_clock::now();
  for (size_t m = 0; m < rig_.meshes.size(); ++m)
    rig::compute_weights(scheme_, rig_.meshes[m], candidate_set_, &scratch_, &weights_[m]);
  last_compute_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (size_t m = 0; m < rig_.meshes.size(); ++m) rig::pack_weights(weights_[m], &packed_[m]);
  count_weighted_vertices();
  render::region_colors(rig_, weights_, &joint_colors_);
  ++weights_version_;
  recolor();
}

void RigSession::need_four_motion() {
  if (color_options_.mode == render::ViewMode::kFourInfluences && four_motion_.empty())
    four_motion_ = rig::four_influence_motion(rig_);
}

void RigSession::count_weighted_vertices() {
  std::fill(weighted_counts_.begin(), weighted_counts_.end(), 0u);
  for (const rig::VertexWeights& w : weights_) rig::count_weighted_vertices(w, &weighted_counts_);
}

void RigSession::recolor() {
  int painted = heatmap_joint_;
  if (painted < 0) {
    uint32_t most = 0;
    for (size_t j = 0; j < weighted_counts_.size(); ++j) {
      if (weighted_counts_[j] > most) {
        most = weighted_counts_[j];
        painted = static_cast<int>(j);
      }
    }
  }
  color_options_.selected_joint = painted;
  color_options_.joint_colors = &joint_colors_;  // set here: a moved session must not point at another
  for (size_t m = 0; m < rig_.meshes.size(); ++m) {
    color_options_.material = glm::vec3(rig_.meshes[m].color);
    color_options_.reference = &rig_.meshes[m].authored;
    color_options_.motion = m < four_motion_.size() ? four_motion_[m].data() : nullptr;
    render::vertex_colors(weights_[m], color_options_, &colors_[m]);
  }
  ++colors_version_;
}

void RigSession::set_view_mode(render::ViewMode mode) {
  color_options_.mode = mode;
  if (loaded_) need_four_motion();
  if (loaded_) recolor();
}

void RigSession::set_heatmap_joint(int joint) {
  heatmap_joint_ = (loaded_ && joint >= 0 && joint < rig_.skeleton.joint_count()) ? joint : -1;
  if (loaded_) recolor();
}

void RigSession::set_highlight_joint(int joint) {
  if (!loaded_ || joint >= rig_.skeleton.joint_count()) joint = -1;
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
  clip_ = (clip >= 0 && clip < static_cast<int>(rig_.clips.size())) ? clip : -1;
  pose_.reset(rig_.skeleton, current_clip());
}

bool RigSession::skin_mesh(size_t mesh, glm::vec3* out_positions, glm::vec3* out_normals) const {
  if (!loaded_ || mesh >= rig_.meshes.size()) return false;
  const rig::Mesh& m = rig_.meshes[mesh];
  rig::skinning_method_info(skinning_method_)
      .skin(pose_.skinning().data(), packed_[mesh], m.positions.data(), out_normals ? m.normals.data() : nullptr,
            m.vertex_count(), out_positions, out_normals);
  return true;
}

bool RigSession::evaluate(float time_s, bool loop, bool bind_pose) {
  bool ok = true;
  if (bind_pose) {
    pose_.evaluate_bind(rig_.skeleton);
    return true;  // the bind pose is the file's, never posed by hand
  }
  if (const rig::Clip* c = current_clip()) {
    if (!pose_.evaluate(rig_.skeleton, *c, time_s, loop)) {
      // Not a stale frame: a pose that is known, if not the one asked for.
      pose_.evaluate_rest(rig_.skeleton);
      ok = false;
    }
  } else {
    pose_.evaluate_rest(rig_.skeleton);
  }
  if (hand_count_ > 0) pose_.apply_hand_rotations(rig_.skeleton, hand_posed_.data(), hand_rotations_.data());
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
