#pragma once
// The editor's first-run panel layout: where each panel opens before imgui.ini remembers the
// user's own arrangement.

namespace ui {

enum class Slot { kScene, kSkeleton, kFiles, kView, kTimeline, kWeights, kJoint, kVertex };

// Sets the position and size of the next ImGui window for `slot` (ImGuiCond_FirstUseEver), from
// the current display size: a left column, a right column and a strip at the bottom.
void place_next(Slot slot);

}  // namespace ui
