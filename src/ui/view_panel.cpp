#include <algorithm>

#include <imgui.h>

#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

void draw_view_panel(session::EditorState& s) {
  if (!place_next(Slot::kView)) return;
  ImGui::Begin("View", nullptr, kPanelFlags);
  if (ImGui::ArrowButton("##left_side", side_open(true) ? ImGuiDir_Left : ImGuiDir_Right)) toggle_side(true);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(side_open(true) ? "hide the left panels" : "show the left panels");
  ImGui::SameLine();
  ImGui::Checkbox("bones", &s.show_bones);
  ImGui::SameLine();
  ImGui::Checkbox("x-ray", &s.xray);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe", &s.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &s.show_grid);
  ImGui::SameLine();
  ImGui::Checkbox("deforming only", &s.deforming_only);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("bones: hide the joints that weight no vertex (scene roots, helpers)");
  ImGui::SameLine();
  ImGui::Checkbox("gizmo", &s.show_gizmo);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the selected joint's rotation rings: drag one to pose the joint (R)");
  ImGui::SameLine();
  ImGui::Checkbox("bind pose", &s.bind_pose);
  // The right side's toggle at the bar's right end.
  const float after = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x;
  ImGui::SameLine(std::max(ImGui::GetWindowContentRegionMax().x - ImGui::GetFrameHeight(), after));
  if (ImGui::ArrowButton("##right_side", side_open(false) ? ImGuiDir_Right : ImGuiDir_Left)) toggle_side(false);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(side_open(false) ? "hide the right panels" : "show the right panels");
  if (ImGui::Button("front (1)")) s.camera.view_front();
  ImGui::SameLine();
  if (ImGui::Button("side (3)")) s.camera.view_side();
  ImGui::SameLine();
  if (ImGui::Button("top (7)")) s.camera.view_top();
  ImGui::SameLine();
  if (ImGui::Button("frame (F)")) s.frame_requested = true;
  ImGui::SameLine();
  if (ImGui::Button("selected (.)")) s.frame_selected_requested = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("frame the selected joint and the vertices it weights");
  ImGui::SameLine();
  if (ImGui::Button("help (F1)")) s.show_help = !s.show_help;
  ImGui::SameLine();
  if (ImGui::Button("reset layout")) reset_layout();
  ImGui::End();
}

}  // namespace ui
