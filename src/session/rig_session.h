#pragma once
// The loaded rig and everything derived from it for display: the weights of the chosen scheme,
// their packed GPU form, per-vertex colours for the view mode and the pose; the weights computed
// so far (a cache per scheme, candidates and settings) and the computation running on the
// worker for a slow scheme. Shared by the editor
// and the headless renderer; no GL, so it is tested without a window. What the user selected is
// editor state (session::EditorState); the session only knows which joint the heatmap paints.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/vertex_colors.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"
#include "session/weight_cache.h"
#include "session/weight_job.h"
#include "session/weight_set.h"

namespace session {

class RigSession {
 public:
  // How a switch computes weights that are not in the cache.
  enum class Compute : uint8_t {
    kNow,   // on the calling thread before returning (the command line, tests)
    kAuto,  // the editor: a slow scheme (rig::SchemeInfo::slow), or any scheme on a rig of more
            // than background_vertex_limit() vertices, goes to the worker (session/weight_job.h);
            // the weights shown stay until poll() adopts the new ones
  };

  // Takes the rig (a running computation is cancelled; the cache is cleared), finds what the
  // comparison with its authored weights reads, computes the requested weights and colours and
  // sizes every buffer. With Compute::kAuto a scheme for the worker starts there and the file's
  // weights are shown meanwhile. `progress` (null: none) reports a kNow computation and may
  // cancel it (the file's weights are then shown). Allocates; so do the switches below when they
  // compute, and set_clip, which resizes the pose's sampling cache. Nothing else does.
  void reset(rig::Rig rig, Compute compute = Compute::kNow, rig::SchemeProgress* progress = nullptr);
  bool loaded() const { return loaded_; }
  const rig::Rig& rig() const { return *rig_; }
  // The rig, shared: a computation on the worker holds it until it returns, so a load never
  // waits for one.
  const std::shared_ptr<const rig::Rig>& shared_rig() const { return rig_; }

  // Switches the weighting scheme, the candidate joints of the computed schemes, or the solving
  // schemes' settings: weights computed before for the new (scheme, candidates, settings) are
  // shown at once from the cache, else computed as `compute` says (with `progress` as in
  // reset()). Returns true when the new weights are shown on return; false when they are being
  // computed on the worker (computing()), or `progress` cancelled them (the weights shown stay).
  // A switch cancels a computation still running for another key. Before a load it only records
  // the choice, which reset() computes.
  bool set_scheme(rig::Scheme scheme, Compute compute = Compute::kNow, rig::SchemeProgress* progress = nullptr);
  bool set_candidates(rig::Candidates candidates, Compute compute = Compute::kNow,
                      rig::SchemeProgress* progress = nullptr);
  bool set_settings(const rig::SchemeSettings& settings, Compute compute = Compute::kNow,
                    rig::SchemeProgress* progress = nullptr);
  // What the weights shown were computed with (the pending computation's key is requested()).
  rig::Scheme scheme() const { return shown_key_.scheme; }
  rig::Candidates candidates() const { return shown_key_.candidates; }
  const rig::SchemeSettings& settings() const { return shown_key_.settings; }
  const rig::CandidateSet& candidate_set() const { return candidate_set_; }
  // The computation of the weights shown, in milliseconds (0 for the file's; from the cache:
  // what it took when it was computed).
  double last_compute_ms() const { return shown_->report.compute_ms; }

  // The computation on the worker. poll() is called once a frame: when the pending computation
  // has finished it is cached and shown (packed, recoloured) and poll returns true; otherwise it
  // returns false at once, allocating nothing. cancel_computation() drops it: the weights,
  // scheme and candidates shown stay. A computation that runs out of memory ends like a cancel,
  // with computation_error() saying so.
  bool poll();
  void cancel_computation();
  bool computing() const { return job_ && job_->busy(); }
  // The (scheme, candidates, settings) last asked for: the pending computation's while
  // computing(), else the shown weights'.
  const WeightKey& requested() const { return requested_; }
  // The pending computation's fraction done, 0..1 (0 when none).
  float computation_fraction() const { return computing() ? job_->fraction() : 0.0f; }
  // How many computations were cancelled (by cancel_computation, a switch or a load) since the
  // session was made, and the last failure ("" when none since the last load).
  int cancelled_computations() const { return cancelled_; }
  const std::string& computation_error() const { return error_; }
  // Computations of more vertices than this go to the worker under Compute::kAuto even for a
  // fast scheme (default kDefaultBackgroundVertices, where the per-vertex schemes take about a
  // frame), and so do those whose comparison with the authored weights skins more than ten times
  // as many vertices over the clip frames (rig::comparison_frames x vertices); 0 sends every
  // computation there.
  static constexpr size_t kDefaultBackgroundVertices = 200000;
  void set_background_vertex_limit(size_t vertices) { background_vertices_ = vertices; }
  size_t background_vertex_limit() const { return background_vertices_; }

  // The finished computations of the loaded rig (cleared by reset()), the one shown, and the one
  // of `scheme` under the candidates and settings shown (null when not computed yet): what the
  // Weights panel's statistics and the picked vertex's rows read.
  const WeightCache& cache() const { return cache_; }
  const WeightSet& weight_set() const { return *shown_; }
  const WeightSet* cached(rig::Scheme scheme) const;
  const SchemeReport* scheme_report(rig::Scheme scheme) const {
    const WeightSet* set = cached(scheme);
    return set ? &set->report : nullptr;
  }
  // Whether the loaded rig has weights of its own (rig::has_authored_weights), found by reset().
  bool has_authored_weights() const { return reference_ != nullptr; }

  // View mode, the joint whose weights the heatmap paints and the heatmap's zero-weight toggle;
  // each recolours the meshes. The heatmap joint is a joint index, or -1 for none chosen: the
  // heatmap then paints the joint with the most weighted vertices under the current scheme
  // (painted_joint()); an index outside the rig (or any index before a rig is loaded) is taken as
  // -1. reset() keeps it when the new rig has that joint and clears it otherwise; the editor sets
  // it from its selection (session::select_joint), `rigscope render` from --joint.
  // Also computes the 4-influences view's values the first time that view is shown for a rig
  // (rig::four_influence_motion: every clip frame skinned twice; allocates).
  void set_view_mode(render::ViewMode mode);
  // With the 4-influences view's values computed: how many vertices (over every mesh) keeping
  // their 4 largest influences moves by more than 1% of the model's height at some clip frame;
  // -1 before the view was first shown for this rig.
  long four_influence_moved() const { return four_motion_.empty() ? -1 : static_cast<long>(four_moved_); }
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
  const std::vector<uint32_t>& weighted_vertex_counts() const { return shown_->weighted_counts; }
  bool dark_zero_weight() const { return color_options_.dark_zero_weight; }

  // The skinning method the renderer draws with and skin_mesh uses (a row of
  // rig::skinning_methods()); rebuilds the palette. Changes no weights or colours.
  void set_skinning_method(rig::SkinningMethod method);
  rig::SkinningMethod skinning_method() const { return palette_.method(); }
  // The current skinning method's palette at the last evaluated pose (rebuilt by evaluate(),
  // reset(), set_clip() and set_skinning_method()): what the renderer uploads and skin_mesh reads.
  const rig::SkinningPalette& palette() const { return palette_; }
  // The lbs-dqs view's largest distance between the two methods at the last evaluated pose, in
  // percent of the model's height; 0 in other views.
  float skinning_gap_max() const { return gap_max_; }

  // Writes mesh `mesh`'s posed positions (and normals, when out_normals is not null) at the last
  // evaluated pose to the arrays, which hold the mesh's vertex count: the current skinning
  // method's CPU path over the packed top-4 weights and palette(), so they land where the GPU
  // draws them.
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
  const rig::Clip* current_clip() const { return clip_ >= 0 ? &rig_->clips[static_cast<size_t>(clip_)] : nullptr; }
  // Poses the rig: the bind pose, or the current clip at time_s in seconds (looped or clamped),
  // or the rest pose when there is no clip, and returns true; rebuilds the palette (and in the
  // lbs-dqs view the colours). Returns false, leaving the rest pose, only if the pose refused the
  // clip as not the one it was reset for, which reset() and set_clip() rule out (a bug in the
  // session). Allocates nothing.
  bool evaluate(float time_s, bool loop, bool bind_pose);
  const rig::Pose& pose() const { return pose_; }

  // Per joint, 1 when the file's weights bind a vertex to it (rig::deforming_joints); set by reset().
  const std::vector<uint8_t>& deforming() const { return deforming_; }

  // Per mesh, under the current scheme.
  const std::vector<rig::VertexWeights>& weights() const { return shown_->weights; }
  const std::vector<rig::PackedWeights>& packed() const { return shown_->packed; }
  const std::vector<std::vector<glm::u8vec4>>& colors() const { return colors_; }
  // Bumped whenever weights or colours change, so a renderer knows when to upload.
  uint64_t weights_version() const { return weights_version_; }
  uint64_t colors_version() const { return colors_version_; }

 private:
  // Shows `key`'s weights: from the cache, computed now, or started on the worker (see set_scheme).
  bool request(const WeightKey& key, Compute compute, rig::SchemeProgress* progress);
  // Whether `key` is computed on the worker under Compute::kAuto.
  bool for_worker(const WeightKey& key) const;
  // Makes `set` (computed for `key`) the weights shown: packs nothing (the set is packed),
  // recolours and bumps the versions.
  void adopt(std::shared_ptr<const WeightSet> set, const WeightKey& key);
  void cancel_job();
  // Paints every mesh's vertex colours for the view (from gap_ in the lbs-dqs view).
  void recolor();
  // In the lbs-dqs view, builds gap_palette_ and measures gap_ and gap_max_ at the pose; else
  // sets gap_max_ to 0.
  void update_gap();
  // Rebuilds palette_ from pose_ unless the pose's matrices are the ones it holds, and then in
  // the lbs-dqs view the gap and the colours.
  void pose_changed();

  std::shared_ptr<const rig::Rig> rig_ = std::make_shared<const rig::Rig>();
  bool loaded_ = false;
  WeightKey shown_key_, requested_;
  std::shared_ptr<const WeightSet> shown_ = std::make_shared<const WeightSet>();
  std::shared_ptr<const AuthoredReference> reference_;
  WeightCache cache_;
  std::unique_ptr<WeightJob> job_;  // made with the first computation for the worker
  int cancelled_ = 0;
  std::string error_;
  size_t background_vertices_ = kDefaultBackgroundVertices;
  size_t comparison_frames_ = 1;  // rig::comparison_frames of the rig
  rig::CandidateSet candidate_set_;
  render::ColorOptions color_options_;
  int clip_ = -1;
  rig::Pose pose_;
  rig::SkinningPalette palette_;
  // The lbs-dqs view: the palette of the method not shown (palette_ is the other side), per mesh
  // the gap (rig::skinning_gap), posed scratch for the largest mesh, the model's height; sized by
  // reset().
  rig::SkinningPalette gap_palette_;
  std::vector<std::vector<float>> gap_;
  std::vector<glm::vec3> gap_scratch_a_, gap_scratch_b_;
  float gap_max_ = 0.0f;
  double height_ = 1.0;
  rig::SchemeScratch scratch_;
  std::vector<uint8_t> deforming_;
  std::vector<uint8_t> hand_posed_;
  std::vector<glm::quat> hand_rotations_;
  int hand_count_ = 0;
  std::vector<glm::u8vec4> joint_colors_;
  // The 4-influences view's values (rig::four_influence_motion), computed when the view is first
  // shown after a load (it skins every clip frame twice); empty until then.
  std::vector<std::vector<float>> four_motion_;
  size_t four_moved_ = 0;  // vertices of four_motion_ over 1%
  // Computes four_motion_ when the 4-influences view is the mode and it has not been yet.
  void need_four_motion();
  int heatmap_joint_ = -1;
  std::vector<std::vector<glm::u8vec4>> colors_;
  uint64_t weights_version_ = 0, colors_version_ = 0;
};

}  // namespace session
