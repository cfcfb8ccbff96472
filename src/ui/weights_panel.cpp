#include <imgui.h>

#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

void draw_weights_panel(session::EditorState& s) {
  if (!place_next(Slot::kWeights)) return;
  ImGui::Begin("Weights", nullptr, kPanelFlags);
  if (!s.session.loaded()) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted("Scheme");
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    ImGui::SameLine();
    if (ImGui::RadioButton(scheme.name, s.session.scheme() == scheme.id) && s.session.scheme() != scheme.id)
      session::switch_scheme(&s, scheme.id);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: %s%s", scheme.label, scheme.summary, scheme.slow ? " (may take seconds)" : "");
  }
  ImGui::TextUnformatted("Skinning");
  for (const rig::SkinningMethodInfo& method : rig::skinning_methods()) {
    ImGui::SameLine();
    if (ImGui::RadioButton(method.label, s.session.skinning_method() == method.id))
      s.session.set_skinning_method(method.id);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (--skinning=%s)", method.summary, method.name);
  }
  bool all = s.session.candidates() == rig::Candidates::kAllJoints;
  if (ImGui::Checkbox("computed schemes may use every joint (not only bones)", &all))
    session::switch_candidates(&s, all ? rig::Candidates::kAllJoints : rig::Candidates::kBones);
  if (s.session.scheme() != rig::Scheme::kAuthored)
    ImGui::Text("last switch: %.3f ms for %zu vertices", s.session.last_compute_ms(), s.session.rig().vertex_count());

  ImGui::Separator();
  const render::ViewModeInfo& view = render::view_mode_info(s.session.view_mode());
  if (ImGui::BeginCombo("view", view.label)) {
    for (const render::ViewModeInfo& row : render::view_modes())
      if (ImGui::Selectable(row.label, row.id == view.id)) s.session.set_view_mode(row.id);
    ImGui::EndCombo();
  }
  bool dark = s.session.dark_zero_weight();
  if (view.uses_joint) {
    if (ImGui::Checkbox("zero weight drawn dark", &dark)) s.session.set_dark_zero_weight(dark);
    const int painted = s.session.painted_joint();
    if (s.selected_joint() < 0 && painted >= 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("showing %s", s.session.rig().skeleton.names[static_cast<size_t>(painted)].c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the joint with the most weighted vertices; select a joint for another");
    }
  }
  if (view.legend[0] != '\0') ImGui::TextUnformatted(view.legend);

  ImGui::Separator();
  if (ImGui::BeginTable("stats", 6, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("scheme");
    ImGui::TableSetupColumn("max infl.");
    ImGui::TableSetupColumn(">4");
    ImGui::TableSetupColumn("sum off 1");
    ImGui::TableSetupColumn("unweighted");
    ImGui::TableSetupColumn("ms");
    ImGui::TableHeadersRow();
    for (const session::SchemeReport& r : s.report.schemes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(rig::to_string(r.scheme));
      ImGui::TableNextColumn();
      ImGui::Text("%u", r.stats.max_influences);
      ImGui::TableNextColumn();
      ImGui::Text("%zu", r.stats.over_four);
      ImGui::TableNextColumn();
      ImGui::Text("%zu", r.stats.sum_off);
      ImGui::TableNextColumn();
      ImGui::Text("%zu", r.stats.unweighted);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", r.compute_ms);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace ui
