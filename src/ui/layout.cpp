#include "ui/layout.h"

#include <algorithm>

#include <imgui.h>

namespace ui {

namespace {
constexpr float kLeft = 330.0f, kRight = 470.0f, kTop = 104.0f, kStrip = 120.0f;
}  // namespace

Rect viewport_rect(float width, float height) {
  const float w = std::max(width - kLeft - kRight, 64.0f), h = std::max(height - kTop - kStrip, 64.0f);
  return {width - kLeft - kRight >= 64.0f ? kLeft : 0.0f, height - kTop - kStrip >= 64.0f ? kTop : 0.0f, w, h};
}

void place_next(Slot slot) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float left = kLeft, right = kRight, strip = kStrip;
  const float middle = std::max(d.x - left - right, 200.0f);
  ImVec2 pos, size;
  switch (slot) {
    case Slot::kScene:
      pos = {0, 0}, size = {left, d.y * 0.38f};
      break;
    case Slot::kSkeleton:
      pos = {0, d.y * 0.38f}, size = {left, d.y * 0.40f};
      break;
    case Slot::kFiles:
      pos = {0, d.y * 0.78f}, size = {left, d.y * 0.22f};
      break;
    case Slot::kView:
      pos = {left, 0}, size = {middle, kTop};
      break;
    case Slot::kTimeline:
      pos = {left, d.y - strip}, size = {middle, strip};
      break;
    case Slot::kWeights:
      pos = {d.x - right, 0}, size = {right, 250};
      break;
    case Slot::kJoint:
      pos = {d.x - right, 250}, size = {right, d.y * 0.72f - 250};
      break;
    case Slot::kVertex:
      pos = {d.x - right, d.y * 0.72f}, size = {right, d.y * 0.28f};
      break;
  }
  ImGui::SetNextWindowPos(pos, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(size, ImGuiCond_FirstUseEver);
}

}  // namespace ui
