#include <imgui.h>

#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

void draw_view_panel(session::EditorState& s) {
  place_next(Slot::kView);
  ImGui::Begin("View");
  ImGui::Checkbox("bones", &s.show_bones);
  ImGui::SameLine();
  ImGui::Checkbox("x-ray", &s.xray);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe", &s.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &s.show_grid);
  ImGui::Checkbox("bind pose", &s.bind_pose);
  if (ImGui::Button("front (1)")) s.camera.view_front();
  ImGui::SameLine();
  if (ImGui::Button("side (3)")) s.camera.view_side();
  ImGui::SameLine();
  if (ImGui::Button("top (7)")) s.camera.view_top();
  ImGui::SameLine();
  if (ImGui::Button("frame (F)")) s.frame_requested = true;
  ImGui::SameLine();
  if (ImGui::Button("help (F1)")) s.show_help = !s.show_help;
  ImGui::TextDisabled("orbit: left drag, pan: middle drag or shift+left, zoom: wheel, pick: click");
  ImGui::End();
}

}  // namespace ui
