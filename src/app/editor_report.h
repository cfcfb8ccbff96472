#pragma once
// What the editor shows at the end of a run (`rigscope FILE --frames=N --report=R.json`): the
// selection, the pick, playback, the display modes, the window, the 3D view's rectangle and
// every open panel's, so that scripted runs (--script) can be checked and compared.

#include <string>

#include "session/editor_state.h"
#include "session/vertex_pick.h"
#include "ui/layout.h"

namespace app {

// The report as JSON text:
//   {"source", "frames" (drawn in all), "frames_with_model" (drawn since the first load ended:
//    the model in, or its failure shown), "window": [w, h], "viewport": [x, y, w, h],
//    "panels": {NAME: [x, y, w, h]}   (window pixels, top-left origin; open panels only),
//    "tooltip": [x, y, w, h] or null  (the tooltip shown in the last frame, if any),
//    "skeleton_tree": {"rect": [x, y, w, h], "content": [w, h], "scroll_max": [x, y]} or null
//                     (the Skeleton panel's scrolling tree: the rows' extent and how far it scrolls),
//    "overflow_x": [NAME...]   (open panels with content wider than they are, or a horizontal
//                               scrollbar in them or in a table inside them; ImGui measures
//                               content a frame late, so a panel that just filled may be listed),
//    "joint_plots": {CHANNEL: {"rect": [x, y, w, h], "time_axis": [x at 0 s, x at the clip's end],
//                    "marker_y": y of the key markers}}   (the Joint panel's plots fully in view;
//                    CHANNEL "translation", "rotation" or "scale"),
//    "weights_controls": {"view_combo", "statistics", "progress", "cancel", "progress_line":
//                         [x, y, w, h]}  (where the Weights panel drew its view combo, statistics
//                        table, and while weights are computed on the worker its progress bar,
//                        cancel button and their line; zeros where it did not draw them in the
//                        last frame),
//    "weights_job": {"running": SCHEME or null (computing on the worker), "fraction": 0..1,
//                    "cancelled": computations cancelled so far,
//                    "cached": [{"scheme", "candidates": "bones" or "all"}...] (the weights
//                    computed for the loaded rig, first computed first), "notes": the shown
//                    weights' notes or ""},
//    "pose_controls": {"save", "load": [x, y, w, h]}, "pose_path"   (the Joint panel's pose file
//                     buttons and its path field's text),
//    "export_controls": {"path", "button": [x, y, w, h]}, "export_path"   (the File panel's export
//                       field and button, and the field's text),
//    "status", "error"   (the Scene panel's last event and the error the editor shows, "" when none),
//    "selected_joint": NAME or null, "picked": {"mesh", "vertex"} or null,
//    "time_s", "playing", "clip", "scheme", "view", "skinning", "show_help", "bind_pose",
//    "vs_authored": {"mean_l1", "dominant_agreement", "share_l1_above_half",
//                    "deformation_skinning": the method the deformation figures used,
//                    "deformation_mean_percent", "deformation_max_percent", "moved_over_1_percent"}
//                   or null   (the Weights panel's figures for the scheme shown, when known),
//    "four_influence_moved": vertices that keeping 4 influences moves over 1% of the height at some
//                            clip frame, -1 before the four-influences view was first shown,
//    "settings": {"max_influences", "prune", "voxel_resolution", "voxel_smoothing"},
//    "non_uniform_joints": joints with non-uniform scale or shear at the pose (dual quaternions;
//                          0 under linear blend), "skinning_gap_max_percent": the lbs-dqs view's
//                          largest gap (0 in other views),
//    "camera": {"yaw", "pitch", "distance"},
//    "hand_pose": {NAME: [x, y, z, w]}   (the joints posed by hand and their rotations),
//    "hover": {"joint": NAME} or {"mesh", "vertex"} or null   (what the cursor is over)}
// Needs the ImGui context of the run (after at least one frame).
std::string editor_report_json(const session::EditorState& state, const session::ViewHit& hover, int frames,
                               int frames_with_model, const ui::Rect& viewport, int window_width, int window_height);

}  // namespace app
