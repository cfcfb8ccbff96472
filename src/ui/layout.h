#pragma once
// The editor's first-run panel layout: where each panel opens before imgui.ini remembers the
// user's own arrangement.

namespace ui {

enum class Slot { kScene, kSkeleton, kFiles, kView, kTimeline, kWeights, kJoint, kVertex };

// Sets the position and size of the next ImGui window for `slot` (ImGuiCond_FirstUseEver), from
// the current display size: a left column, a right column and a strip at the bottom.
void place_next(Slot slot);

// The part of a display of `width` x `height` pixels that the default layout leaves to the 3D
// view, as x, y (from the top-left), width and height; at least 64 x 64.
struct Rect {
  float x, y, width, height;
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};
Rect viewport_rect(float width, float height);

}  // namespace ui
