#pragma once
// The editor's ImGui panels, one per file. Each reads and changes the EditorState it is given;
// state that other panels or the loop read lives there, and a panel keeps only its own scratch
// in its file (the Open panel's path field and folder listing, the Skeleton panel's filter).
// None calls GL.

#include <cstddef>

#include "rig/clip.h"
#include "ui/joint_plot.h"
#include "ui/layout.h"

namespace session {
struct EditorState;
struct ViewHit;
}  // namespace session

namespace ui {

// File, meshes, counts, clips and the load warnings; the load progress and the last error.
void draw_scene_panel(session::EditorState& state);
// A folder browser and a path field that start a background load.
void draw_file_panel(session::EditorState& state);
// Where draw_file_panel drew the export field and button in the last frame (window pixels).
struct FilePanelGeometry {
  Rect export_path, export_button;
};
const FilePanelGeometry& file_panel_geometry();
// Scheme switch, candidate joints, view mode and per-scheme statistics.
void draw_weights_panel(session::EditorState& state);
// The joint tree with a search filter; selecting here selects everywhere.
void draw_skeleton_panel(session::EditorState& state);
// Clip choice, play/pause, loop, speed, the scrub bar with the selected joint's key ticks.
void draw_timeline_panel(session::EditorState& state);
// The selected joint at the current time, fitting the right column's default width (about 266
// pixels of content at 1280x720) without sideways scrolling: a line with each
// channel's sampling method, then per channel (T, R, S) a block with the method, the keys before
// and after (index, time, value), the raw and used factor, the negation (rotation) and the result
// (rotation also in XYZ Euler degrees), and a plot of the channel over the clip whose key markers
// jump to their key when clicked; its local, model and skinning matrices.
void draw_joint_inspector_panel(session::EditorState& state);
// Where draw_joint_inspector_panel drew the plot of `channel` in the last frame (for the editor
// report); not visible when it drew none (no joint, no keys, a closed block) or it was scrolled
// out of sight.
const PlotGeometry& joint_panel_plot(rig::Channel channel);
// Where draw_weights_panel drew its view combo, its statistics table, and while weights are
// being computed on the worker its progress bar and cancel button, in the last frame, in window
// pixels (all zero before it drew them; the progress bar's and the button's zero again in a frame
// without a computation): the report gives them so that a test can see that switching the view or
// the scheme leaves them where they were, and click cancel.
struct WeightsPanelGeometry {
  Rect view_combo;
  Rect statistics;
  Rect progress;
  Rect cancel;
  // The line the progress bar and its cancel button (right-aligned) take while weights are
  // computed, and the notes otherwise: in place either way.
  Rect progress_line;
};
const WeightsPanelGeometry& weights_panel_geometry();
// The picked vertex's weights under each scheme side by side, with the distance to each joint.
void draw_vertex_inspector_panel(session::EditorState& state);
// The display toggles (bones, x-ray, wireframe, grid, bind pose), camera views and the help button.
void draw_view_panel(session::EditorState& state);

// The view's legend over the 3D view's bottom-left corner (render::ViewModeInfo::legend): the
// heatmap's colour bar with ticks and its joint, the dominant joints with their colours (hovering
// one dims the other regions), the influence-count swatches, the weight-sum error's bar.
void draw_legend_panel(session::EditorState& state);

// The tooltip under the cursor in the 3D view: a joint's name and how many vertices it weights,
// or the vertex, its weight on the heatmap's joint (the selected or the most weighted one) and all
// its influences under the current scheme. Draws nothing for an empty hit.
void draw_hover_tooltip(const session::EditorState& state, const session::ViewHit& hit);

// The frame-time readout in the 3D view's top-right corner: `frame_ms` (the mean time between
// frames while the editor redraws; 0 when it waits for input) and a short `note` (where it skins).
void draw_frame_readout(float frame_ms, const char* note);

// Posing the selected joint by hand, at the top of the Joint panel: its rotation on top of the
// clip as Euler XYZ degrees and as a quaternion, reset for the joint or for all, the count of
// posed joints, and the pose file's path with "save" and "load" (state.pose_file_action, done by
// the editor loop). Changes go to session::RigSession's hand pose.
void draw_pose_controls(session::EditorState& state);
// Where draw_pose_controls drew its save and load buttons in the last frame, in window pixels
// (all zero before it drew them), for the editor report and the tests that click them.
struct PoseControlsGeometry {
  Rect save, load;
};
const PoseControlsGeometry& pose_controls_geometry();

// One line of the Help panel: the keys and what they do.
struct HelpLine {
  const char* keys;
  const char* what;
};
// The shortcuts and mouse gestures, while state.show_help (F1, or the View panel's button); its
// close button clears it. `lines` holds `count` lines (the app's shortcut table).
void draw_help_panel(session::EditorState& state, const HelpLine* lines, size_t count);

}  // namespace ui
