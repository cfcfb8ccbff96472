#include "ui/layout.h"

#include <algorithm>

#include <imgui.h>

namespace ui {

void place_next(Slot slot) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float left = 330.0f, right = 470.0f, strip = 120.0f;
  const float middle = std::max(d.x - left - right, 200.0f);
  ImVec2 pos, size;
  switch (slot) {
    case Slot::kScene: pos = {0, 0}, size = {left, d.y * 0.38f}; break;
    case Slot::kSkeleton: pos = {0, d.y * 0.38f}, size = {left, d.y * 0.40f}; break;
    case Slot::kFiles: pos = {0, d.y * 0.78f}, size = {left, d.y * 0.22f}; break;
    case Slot::kView: pos = {left, 0}, size = {middle, 80}; break;
    case Slot::kTimeline: pos = {left, d.y - strip}, size = {middle, strip}; break;
    case Slot::kWeights: pos = {d.x - right, 0}, size = {right, 250}; break;
    case Slot::kJoint: pos = {d.x - right, 250}, size = {right, d.y * 0.72f - 250}; break;
    case Slot::kVertex: pos = {d.x - right, d.y * 0.72f}, size = {right, d.y * 0.28f}; break;
  }
  ImGui::SetNextWindowPos(pos, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(size, ImGuiCond_FirstUseEver);
}

}  // namespace ui
