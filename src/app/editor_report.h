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
//    "weights_controls": {"view_combo", "statistics", "progress", "cancel": [x, y, w, h]}
//                        (where the Weights panel drew its view combo, statistics table, and while
//                        weights are computed on the worker its progress bar and cancel button;
//                        zeros where it did not draw them in the last frame),
//    "weights_job": {"running": SCHEME or null (computing on the worker), "fraction": 0..1,
//                    "cancelled": computations cancelled so far,
//                    "cached": [{"scheme", "candidates": "bones" or "all"}...] (the weights
//                    computed for the loaded rig, first computed first), "notes": the shown
//                    weights' notes or ""},
//    "selected_joint": NAME or null, "picked": {"mesh", "vertex"} or null,
//    "time_s", "playing", "clip", "scheme", "view", "skinning", "show_help",
//    "camera": {"yaw", "pitch", "distance"},
//    "hand_pose": {NAME: [x, y, z, w]}   (the joints posed by hand and their rotations),
//    "hover": {"joint": NAME} or {"mesh", "vertex"} or null   (what the cursor is over)}
// Needs the ImGui context of the run (after at least one frame).
std::string editor_report_json(const session::EditorState& state, const session::ViewHit& hover, int frames,
                               int frames_with_model, const ui::Rect& viewport, int window_width, int window_height);

}  // namespace app
