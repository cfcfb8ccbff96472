#include <imgui.h>

#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

void draw_vertex_inspector_panel(session::EditorState& s) {
  if (!place_next(Slot::kVertex)) return;
  ImGui::Begin("Vertex", nullptr, kPanelFlags);
  const session::PickedVertex& v = s.picked;
  if (!s.session.loaded() || v.mesh < 0) {
    ImGui::TextDisabled("Click the mesh to pick the nearest vertex of the current pose.");
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  ImGui::Text("mesh '%s', vertex %d, bind position (%.4f, %.4f, %.4f)",
              r.meshes[static_cast<size_t>(v.mesh)].name.c_str(), v.vertex, v.bind_position.x, v.bind_position.y,
              v.bind_position.z);
  if (ImGui::BeginTable("weights", static_cast<int>(rig::kSchemeCount) + 2,
                        ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("joint");
    for (const rig::SchemeInfo& scheme : rig::schemes()) ImGui::TableSetupColumn(scheme.name);
    ImGui::TableSetupColumn("distance");
    ImGui::TableHeadersRow();
    for (const session::PickedVertex::Row& row : v.rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const int j = static_cast<int>(row.joint);
      if (ImGui::Selectable(r.skeleton.names[row.joint].c_str(), j == s.selected_joint(),
                            ImGuiSelectableFlags_SpanAllColumns))
        session::select_joint(&s, j);
      for (size_t k = 0; k < rig::kSchemeCount; ++k) {
        ImGui::TableNextColumn();
        if (row.has[k]) {
          ImGui::Text("%.4f", row.weight[k]);
        } else {
          // "-": no influence; "?": a global solve that is not the current scheme.
          ImGui::TextDisabled(v.known[k] ? "-" : "?");
        }
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.4f", row.distance);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace ui
