#include <imgui.h>

#include "session/editor_state.h"
#include "ui/panels.h"

namespace ui {

void draw_help_panel(session::EditorState& s, const HelpLine* lines, size_t count) {
  if (!s.show_help) return;
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(d.x * 0.5f, d.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::Begin("Help", &s.show_help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (size_t i = 0; i < count; ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(lines[i].keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(lines[i].what);
    }
    ImGui::EndTable();
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Mouse in the 3D view: left drag orbits, middle drag or Shift+left drag pans,");
  ImGui::TextUnformatted("the wheel zooms, a click picks a bone (when shown) or the nearest vertex.");
  ImGui::End();
}

}  // namespace ui
