#include <imgui.h>

#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

void draw_weights_panel(session::EditorState& s) {
  place_next(Slot::kWeights);
  ImGui::Begin("Weights");
  if (!s.session.loaded()) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted("Scheme");
  for (rig::Scheme scheme : {rig::Scheme::kAuthored, rig::Scheme::kNearest, rig::Scheme::kTwoBone}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(rig::to_string(scheme), s.session.scheme() == scheme) && s.session.scheme() != scheme)
      session::switch_scheme(&s, scheme);
  }
  bool all = s.session.candidates() == rig::Candidates::kAllJoints;
  if (ImGui::Checkbox("computed schemes may use every joint (not only bones)", &all))
    session::switch_candidates(&s, all ? rig::Candidates::kAllJoints : rig::Candidates::kBones);
  if (s.session.scheme() != rig::Scheme::kAuthored)
    ImGui::Text("last switch: %.3f ms for %zu vertices", s.session.last_compute_ms(), s.session.rig().vertex_count());

  ImGui::Separator();
  int mode = static_cast<int>(s.session.view_mode());
  const char* kModes[] = {"shaded", "heatmap of the selected joint", "dominant joint", "influence count",
                          "weight-sum error"};
  if (ImGui::Combo("view", &mode, kModes, IM_ARRAYSIZE(kModes)))
    s.session.set_view_mode(static_cast<render::ViewMode>(mode));
  bool dark = s.session.dark_zero_weight();
  if (s.session.view_mode() == render::ViewMode::kHeatmap) {
    if (ImGui::Checkbox("zero weight drawn dark", &dark)) s.session.set_dark_zero_weight(dark);
    if (s.selected_joint() < 0) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "select a joint to see its weights");
  }
  if (s.session.view_mode() == render::ViewMode::kInfluences)
    ImGui::TextUnformatted("1 blue, 2 green, 3 yellow, 4 orange, >4 magenta, none grey");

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
