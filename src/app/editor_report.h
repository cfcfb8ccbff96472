#pragma once
// What the editor shows at the end of a run (`rigscope FILE --frames=N --report=R.json`): the
// selection, the pick, playback, the display modes, the window, the 3D view's rectangle and
// every open panel's, so that scripted runs (--script) can be checked and compared.

#include <string>

#include "session/editor_state.h"
#include "ui/layout.h"

namespace app {

// The report as JSON text:
//   {"source", "frames", "window": [w, h], "viewport": [x, y, w, h],
//    "panels": {NAME: [x, y, w, h]}   (window pixels, top-left origin; open panels only),
//    "overflow_x": [NAME...]   (open panels with content wider than they are, or a horizontal
//                               scrollbar in them or in a table inside them; ImGui measures
//                               content a frame late, so a panel that just filled may be listed),
//    "joint_plots": {CHANNEL: {"rect": [x, y, w, h], "time_axis": [x at 0 s, x at the clip's end],
//                    "marker_y": y of the key markers}}   (the Joint panel's plots fully in view;
//                    CHANNEL "translation", "rotation" or "scale"),
//    "selected_joint": NAME or null, "picked": {"mesh", "vertex"} or null,
//    "time_s", "playing", "clip", "scheme", "view", "skinning", "show_help",
//    "camera": {"yaw", "pitch", "distance"}}
// Needs the ImGui context of the run (after at least one frame).
std::string editor_report_json(const session::EditorState& state, int frames, const ui::Rect& viewport,
                               int window_width, int window_height);

}  // namespace app
