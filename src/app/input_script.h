#pragma once
// A recorded session of input the editor replays frame by frame (`rigscope FILE --script=S`):
// what a user would do, for tests, demos and bug reports. One step per line:
//
//   FRAME move X Y        the cursor to window pixel (X, Y), from the top-left
//   FRAME press BUTTON    left, middle or right, at the cursor
//   FRAME release BUTTON
//   FRAME click BUTTON    press and release in the same frame
//   FRAME key KEY         a press and release: a letter, a digit, space, left, right, up, down,
//                         home, end, escape, enter, tab, period, f1..f12; "shift+left", "ctrl+a" add
//                         modifiers (shift, ctrl, alt)
//   FRAME scroll DY       the wheel, DY notches up (negative: down)
//   FRAME resize W H      the window to W x H pixels
//
// FRAME counts frames from 1, the first frame with the first model loaded; steps of one frame
// run in the order written, before that frame's input is handled. "#" starts a comment.

#include <string>
#include <vector>

#include "app/input_queue.h"

namespace app {

struct ScriptStep {
  enum class Op : uint8_t { kEvent, kResize };
  int frame = 1;
  Op op = Op::kEvent;
  InputEvent event;           // kEvent: what is fed to the window, as if from GLFW
  int width = 0, height = 0;  // kResize
};

// Parses a script's text into steps ordered by frame (stable within a frame). Returns "" or
// "line N: what is wrong" for the first bad line; `out` is then left empty.
std::string parse_input_script(const std::string& text, std::vector<ScriptStep>* out);

}  // namespace app
