#pragma once
// The loaded rig and everything derived from it for display: the weights of the chosen scheme,
// their packed GPU form, per-vertex colours for the view mode and the pose. Shared by the editor
// and the headless renderer; no GL, so it is tested without a window. What the user selected is
// editor state (session::EditorState); the session only knows which joint the heatmap paints.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/vertex_colors.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"

namespace session {

class RigSession {
 public:
  // Takes the rig, computes the current scheme's weights and colours and sizes every buffer.
  // Allocates; so do set_scheme / set_candidates, which recompute weights, and set_clip, which
  // resizes the pose's sampling cache. Nothing else does.
  void reset(rig::Rig rig);
  bool loaded() const { return loaded_; }
  const rig::Rig& rig() const { return rig_; }

  // Switches the weighting scheme and recomputes every mesh's weights, packed weights and
  // colours at once. Returns the time the scheme's computation took in milliseconds.
  double set_scheme(rig::Scheme scheme);
  // Switches the candidate joints of the computed schemes (recomputes like set_scheme).
  double set_candidates(rig::Candidates candidates);
  rig::Scheme scheme() const { return scheme_; }
  rig::Candidates candidates() const { return candidates_; }
  const rig::CandidateSet& candidate_set() const { return candidate_set_; }
  double last_compute_ms() const { return last_compute_ms_; }

  // View mode, the joint whose weights the heatmap paints and the heatmap's zero-weight toggle;
  // each recolours the meshes. The heatmap joint is a joint index, or -1 for none chosen: the
  // heatmap then paints the joint with the most weighted vertices under the current scheme
  // (painted_joint()); an index outside the rig (or any index before a rig is loaded) is taken as
  // -1. reset() keeps it when the new rig has that joint and clears it otherwise; the editor sets
  // it from its selection (session::select_joint), `rigscope render` from --joint.
  // Also computes the 4-influences view's values the first time that view is shown for a rig
  // (rig::four_influence_motion: every clip frame skinned twice; allocates).
  void set_view_mode(render::ViewMode mode);
  void set_heatmap_joint(int joint);
  void set_dark_zero_weight(bool dark);
  render::ViewMode view_mode() const { return color_options_.mode; }
  int heatmap_joint() const { return heatmap_joint_; }
  // The joint the heatmap paints: heatmap_joint(), or without one the most weighted joint (-1
  // only for a rig no scheme binds a vertex of).
  int painted_joint() const { return color_options_.selected_joint; }
  // The dominant view's joint to keep bright while the rest dims (a legend row under the mouse);
  // -1 for none. Recolours only when it changes.
  void set_highlight_joint(int joint);
  int highlight_joint() const { return color_options_.highlight_joint; }
  // Per joint, the colour of its region in the dominant view (render::region_colors: neighbouring
  // regions differ); refreshed with the weights.
  const std::vector<glm::u8vec4>& joint_colors() const { return joint_colors_; }
  // Per joint, how many vertices (over every mesh) it weights with a positive weight under the
  // current scheme; refreshed with the weights.
  const std::vector<uint32_t>& weighted_vertex_counts() const { return weighted_counts_; }
  bool dark_zero_weight() const { return color_options_.dark_zero_weight; }

  // The skinning method the renderer draws with and skin_mesh uses (a row of
  // rig::skinning_methods()). Changes no weights or colours.
  void set_skinning_method(rig::SkinningMethod method) { skinning_method_ = method; }
  rig::SkinningMethod skinning_method() const { return skinning_method_; }

  // Writes mesh `mesh`'s posed positions (and normals, when out_normals is not null) at the last
  // evaluated pose to the arrays, which hold the mesh's vertex count: the current skinning
  // method's CPU path over the packed top-4 weights, so they land where the GPU draws them.
  // Returns false, writing nothing, for a mesh index outside the rig. Allocates nothing.
  bool skin_mesh(size_t mesh, glm::vec3* out_positions, glm::vec3* out_normals) const;

  // The hand pose: per joint a rotation in its own frame on top of the clip's pose (or the rest
  // pose), which evaluate() applies to every pose but the bind pose, so skinning, colours,
  // picking and framing all follow it. Joint indices outside the rig are ignored; the rotation is
  // normalised (a non-finite or zero one clears the joint). reset() clears every joint.
  void set_hand_rotation(int joint, const glm::quat& rotation);
  void clear_hand_rotation(int joint);
  void clear_hand_pose();
  // The joint's hand rotation (identity when it has none) and whether it has one.
  glm::quat hand_rotation(int joint) const;
  bool hand_posed(int joint) const;
  // How many joints have a hand rotation.
  int hand_posed_count() const { return hand_count_; }

  // Chooses the clip to play (-1 or out of range: none, the rest pose) and resets its cursor.
  void set_clip(int clip);
  int clip() const { return clip_; }
  const rig::Clip* current_clip() const { return clip_ >= 0 ? &rig_.clips[static_cast<size_t>(clip_)] : nullptr; }
  // Poses the rig: the bind pose, or the current clip at time_s in seconds (looped or clamped),
  // or the rest pose when there is no clip, and returns true. Returns false, leaving the rest
  // pose, only if the pose refused the clip as not the one it was reset for, which reset() and
  // set_clip() rule out (a bug in the session). Allocates nothing.
  bool evaluate(float time_s, bool loop, bool bind_pose);
  const rig::Pose& pose() const { return pose_; }

  // Per joint, 1 when the file's weights bind a vertex to it (rig::deforming_joints); set by reset().
  const std::vector<uint8_t>& deforming() const { return deforming_; }

  // Per mesh, under the current scheme.
  const std::vector<rig::VertexWeights>& weights() const { return weights_; }
  const std::vector<rig::PackedWeights>& packed() const { return packed_; }
  const std::vector<std::vector<glm::u8vec4>>& colors() const { return colors_; }
  // Bumped whenever weights or colours change, so a renderer knows when to upload.
  uint64_t weights_version() const { return weights_version_; }
  uint64_t colors_version() const { return colors_version_; }

 private:
  void recompute_weights();
  void recolor();
  void count_weighted_vertices();

  rig::Rig rig_;
  bool loaded_ = false;
  rig::Scheme scheme_ = rig::Scheme::kAuthored;
  rig::Candidates candidates_ = rig::Candidates::kBones;
  rig::SkinningMethod skinning_method_ = rig::SkinningMethod::kLinearBlend;
  rig::CandidateSet candidate_set_;
  render::ColorOptions color_options_;
  int clip_ = -1;
  rig::Pose pose_;
  rig::SchemeScratch scratch_;
  std::vector<uint8_t> deforming_;
  std::vector<uint8_t> hand_posed_;
  std::vector<glm::quat> hand_rotations_;
  int hand_count_ = 0;
  std::vector<uint32_t> weighted_counts_;
  std::vector<glm::u8vec4> joint_colors_;
  // The 4-influences view's values (rig::four_influence_motion), computed when the view is first
  // shown after a load (it skins every clip frame twice); empty until then.
  std::vector<std::vector<float>> four_motion_;
  // Computes four_motion_ when the 4-influences view is the mode and it has not been yet.
  void need_four_motion();
  int heatmap_joint_ = -1;
  std::vector<rig::VertexWeights> weights_;
  std::vector<rig::PackedWeights> packed_;
  std::vector<std::vector<glm::u8vec4>> colors_;
  uint64_t weights_version_ = 0, colors_version_ = 0;
  double last_compute_ms_ = 0.0;
};

}  // namespace session
