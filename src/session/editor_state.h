#pragma once
// Everything the editor's panels read and change: the rig session, playback, display toggles,
// selection, load status and messages. The editor loop owns it; a panel keeps only its own
// scratch (a text field, a folder listing) in its file.

#include <array>
#include <string>
#include <vector>

#include "render/orbit_camera.h"
#include "rig/clip.h"
#include "session/async_loader.h"
#include "session/joint_rows.h"
#include "session/playback.h"
#include "session/rig_session.h"

namespace session {

// The vertex the user picked, with its weights under every scheme of the table (computed on
// click): one row per joint that any scheme gives it, with the joint's bind-pose distance in model
// units. Arrays are indexed by rig::Scheme.
struct PickedVertex {
  struct Row {
    uint32_t joint = 0;
    std::array<float, rig::kSchemeCount> weight{};
    std::array<bool, rig::kSchemeCount> has{};  // the scheme gives this joint an influence
    float distance = 0.0f;
  };
  int mesh = -1;
  int vertex = -1;
  glm::vec3 bind_position{0.0f};
  // Whether each scheme's weights are known for the vertex: a global solve's only once computed
  // for the candidates and settings shown (it cannot be computed for one vertex alone).
  std::array<bool, rig::kSchemeCount> known{};
  std::vector<Row> rows;
};

struct EditorState {
  // The rig and its weights; every scheme's statistics, computed when the scheme is first shown,
  // are in its cache (RigSession::scheme_report).
  RigSession session;
  Playback playback;
  render::OrbitCamera camera;

  // Display toggles.
  bool show_bones = true;
  bool xray = false;
  bool wireframe = false;
  bool show_grid = true;
  bool bind_pose = false;
  bool show_help = false;       // the Help panel (F1)
  bool deforming_only = false;  // bones: only the joints that weight a vertex
  bool show_gizmo = true;       // the selected joint's rotation gizmo (R)

  // The computed scheme the A key returns to from the authored weights (the last one shown).
  rig::Scheme last_computed = rig::Scheme::kSegment;

  // The hand pose's file (app/pose_file.h): the path in the Pose controls' field (set on load to
  // MODEL_STEM.pose.json in the current folder) and what its buttons asked for, done by the
  // editor loop after the panels (it writes through app::write_output, never over the model).
  enum class PoseFileAction : uint8_t { kNone, kSave, kLoad };
  std::string pose_path;
  PoseFileAction pose_file_action = PoseFileAction::kNone;

  // The export (issue 14): the path in the Open panel's export field (set on load to
  // MODEL_STEM_export.glb in the current folder; its extension picks the format) and whether its
  // button asked to write the model with the weights shown, done by the editor loop after the
  // panels (through app::write_output, never over the model's files).
  std::string export_path;
  bool export_requested = false;

  // The selection: the picked vertex (set by pick_vertex) and the selected joint, which only
  // select_joint changes so that the heatmap, gizmos, inspector and skeleton tree agree.
  PickedVertex picked;
  // The selected joint's index into the rig's skeleton, or -1 when none is selected (also after a
  // load).
  int selected_joint() const { return selected_joint_; }

  // Loading and messages.
  AsyncLoader loader;
  std::string status;            // the last event, shown in the Scene panel
  std::string error;             // the last failure (load, shader, ...), shown until the next success
  std::vector<float> key_times;  // the selected joint's key times, refreshed when joint or clip change
  int key_times_joint = -2, key_times_clip = -2;
  // The Skeleton panel's tree: every joint at its depth (set on load), and the joints the current
  // weights use with the depths they take when the others are left out (refresh_weighted_vertices,
  // from the session's weighted_vertex_counts()).
  JointRows joint_rows, deforming_rows;
  bool frame_requested = true;            // frame the whole model next frame (F)
  bool frame_selected_requested = false;  // frame the selected joint's region next frame (.)

  // Per-joint channel curves of the selected joint over the clip, for the inspector plots:
  // 3 channels x 3 components x kCurveSamples values, refreshed when selection or clip changes.
  static constexpr int kCurveSamples = 128;
  std::vector<float> curves;
  int curves_joint = -2, curves_clip = -2;

 private:
  friend void select_joint(EditorState* state, int joint);
  int selected_joint_ = -1;
};

// Applies a finished load: on success the new rig replaces the old (selection, playback and
// picking reset, camera reframed, the weight cache cleared and the current scheme computed, on
// the worker when it is slow); on failure the old rig stays,
// `error` says why ("cannot load 'SOURCE': REASON") and `status` names the model kept, or is
// empty when there is none (the Scene panel then says that no model is loaded). Allocates;
// called once per load.
void apply_load_result(EditorState* state, io::LoadResult result, const std::string& source);

// The default name of `source`'s hand pose file: the model's file name without its extension (a
// demo's or synthetic rig's name with ':' as '_') and ".pose.json", e.g. "cesium_man.pose.json".
std::string pose_file_name(const std::string& source);

// The default name of `source`'s export: the stem as pose_file_name takes it and "_export.glb",
// e.g. "cesium_man_export.glb".
std::string export_file_name(const std::string& source);

// Starts loading `source` in the background (a drop or the File panel): while another load is
// running nothing starts and `status` says so; the current rig stays either way.
void request_load(EditorState* state, const std::string& source);

// Switches between the file's authored weights and the last computed scheme (the A key: compare a
// scheme with what the artist painted, on any view); the status line says which is shown.
void toggle_authored(EditorState* state);

// Selects joint index `joint` everywhere at once: the selection the panels read, the session's
// heatmap joint, and through them the gizmos, inspector and skeleton tree. -1 clears the
// selection; an index outside the loaded rig, or any index while no rig is loaded, clears it too.
void select_joint(EditorState* state, int joint);

// Switches the scheme: weights computed before (the session's cache) or of a fast scheme are
// shown at once, a slow scheme's are computed on the worker while the current ones stay
// (RigSession::Compute::kAuto; poll_weights shows them when done). When shown, what derives from
// the weights is refreshed (the picked vertex's weights and deforming_rows; the session recounts
// its weighted vertices) and `status` says how long a computed scheme took ("nearest weights
// computed in 0.204 ms", also when taken from the cache) or that the file's weights are shown
// ("authored weights (from the file)"): those are copied, not computed. While computing it says
// "computing heat weights".
void switch_scheme(EditorState* state, rig::Scheme scheme);

// Switches which joints the computed schemes may bind to, like switch_scheme.
void switch_candidates(EditorState* state, rig::Candidates candidates);

// Switches the solving schemes' settings (clamped to their ranges), like switch_scheme: the
// scheme shown is recomputed under them when it reads them (heat, voxel), else only recorded.
void switch_settings(EditorState* state, const rig::SchemeSettings& settings);

// Once a frame: when the worker has finished the pending weights, shows them and refreshes what
// derives from them as switch_scheme does. Allocates nothing when nothing finished.
void poll_weights(EditorState* state);

// Cancels the pending computation: the weights, scheme and candidates shown stay; `status` says
// so. Nothing when none is pending.
void cancel_weights(EditorState* state);

// Rebuilds deforming_rows from the session's weighted-vertex counts (empty without a rig).
// Allocates only to grow; apply_load_result, switch_scheme and switch_candidates call it.
void refresh_weighted_vertices(EditorState* state);

// Plays clip `clip` (-1 or out of range: none, the rest pose) from its start, and refreshes what
// derives from the clip at once: the session's pose cache, the playback time, the selected
// joint's key times and curves.
void switch_clip(EditorState* state, int clip);

// The frame rate frames are counted at for `clip`: its ticks per second when the file keys in
// frames (at most 120 ticks/s: 24, 25, 30...), else 30 (glTF's 1000 and .X's 4800 ticks/s).
double clip_fps(const rig::Clip& clip);

// Moves the playback time by `frames` frames of the current clip (negative: back), clamped to
// the clip, and pauses so the frame stays. Nothing without a clip.
void step_frames(EditorState* state, int frames);

// Moves the playback time to the selected joint's next key (direction > 0) or previous key
// (direction < 0) in the current clip, if there is one that way; keeps playing or not.
void jump_to_key(EditorState* state, int direction);

// Picks vertex `vertex` of mesh `mesh` and gathers its weights under every scheme of the table:
// the file's, a per-vertex scheme's computed for the vertex alone, a global solve's from the
// session's cache when it has been computed for the candidates and settings shown (else not
// known). Allocates; called per click.
void pick_vertex(EditorState* state, int mesh, int vertex);

// Refreshes `curves` for the selected joint and current clip if either changed: translation in
// model units, rotation as Euler XYZ degrees unwrapped along the clip (continuous across +-180,
// so a value may lie outside [-180, 180]), scale.
void refresh_curves(EditorState* state);

// Refreshes `key_times` for the selected joint and current clip if either changed.
void refresh_key_times(EditorState* state);

// The key times (seconds) of the selected joint in the current clip, sorted and unique, into
// `out` (cleared; storage reused).
void selected_key_times(const EditorState& state, std::vector<float>* out);

// The key times of one channel of one joint: `count` times in seconds, ascending, at `times_s`.
struct KeyTimes {
  const float* times_s = nullptr;
  int count = 0;
};

// The key times of channel `channel` of the selected joint in the current clip: a view into the
// clip's own key array, valid until the rig or the clip changes, so that reading it every frame
// neither copies nor allocates. Empty (count 0) when no joint is selected, no clip plays or the
// channel has no keys.
KeyTimes channel_key_times(const EditorState& state, rig::Channel channel);

// Moves the playback time to key `key` (0: the channel's first) of channel `channel` of the
// selected joint in the current clip, and pauses so that the key's pose stays (a click on a key
// marker in the Joint panel). Nothing when there is no such key, joint or clip.
void jump_to_channel_key(EditorState* state, rig::Channel channel, int key);

}  // namespace session
