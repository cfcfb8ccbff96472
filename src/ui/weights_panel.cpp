#include <algorithm>

#include <imgui.h>

#include "session/editor_state.h"
#include "ui/elide_text.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

WeightsPanelGeometry g_geometry;

// Continues on the same line when an item `width` pixels wide still fits, else on the next: the
// radio rows wrap in a narrow column instead of running past its edge.
void same_line_if_fits(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float next = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  if (next + width <= right) ImGui::SameLine();
}

float radio_width(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}

// The per-scheme statistics, columns narrow enough for the right column at 1280x720; each
// header says in its tooltip what it counts.
void statistics(const session::EditorState& s) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("stats", 6, flags)) return;
  static const char* const kHeads[6] = {"scheme", "max", ">4", "sum", "none", "ms"};
  static const char* const kTips[6] = {"weighting scheme",
                                       "most influences on one vertex",
                                       "vertices with more than 4 influences (the GPU keeps 4)",
                                       "vertices whose weights do not sum to 1 (off by more than 1e-3)",
                                       "vertices without any influence",
                                       "time to compute every mesh's weights, milliseconds"};
  // The names whole (the longest, "two-segment", would be cut in a stretched column at
  // 1280x720); the counts share what is left.
  float names = 0.0f;
  for (const rig::SchemeInfo& row : rig::schemes()) names = std::max(names, ImGui::CalcTextSize(row.name).x);
  ImGui::TableSetupColumn(kHeads[0], ImGuiTableColumnFlags_WidthFixed, names);
  for (int c = 1; c < 6; ++c) ImGui::TableSetupColumn(kHeads[c], ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (int c = 0; c < 6; ++c) {
    ImGui::TableSetColumnIndex(c);
    ImGui::TableHeader(kHeads[c]);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kTips[c]);
  }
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
    if (rig::scheme_info(r.scheme).work == rig::SchemeWork::kFile) {
      ImGui::TextDisabled("-");
    } else {
      ImGui::Text("%.2f", r.compute_ms);
    }
  }
  ImGui::EndTable();
  g_geometry.statistics = last_item_rect();
}

}  // namespace

const WeightsPanelGeometry& weights_panel_geometry() {
  return g_geometry;
}

// Every line is drawn in every mode (disabled where it does not apply), so no control moves
// when the scheme or the view changes.
void draw_weights_panel(session::EditorState& s) {
  if (!place_next(Slot::kWeights)) return;
  ImGui::Begin("Weights", nullptr, kPanelFlags);
  if (!s.session.loaded()) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted("scheme");
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    same_line_if_fits(radio_width(scheme.name));
    if (ImGui::RadioButton(scheme.name, s.session.scheme() == scheme.id) && s.session.scheme() != scheme.id)
      session::switch_scheme(&s, scheme.id);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: %s%s", scheme.label, scheme.summary, scheme.slow ? " (may take seconds)" : "");
  }
  ImGui::TextUnformatted("skinning");
  for (const rig::SkinningMethodInfo& method : rig::skinning_methods()) {
    same_line_if_fits(radio_width(method.label));
    if (ImGui::RadioButton(method.label, s.session.skinning_method() == method.id))
      s.session.set_skinning_method(method.id);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (--skinning=%s)", method.summary, method.name);
  }
  bool all = s.session.candidates() == rig::Candidates::kAllJoints;
  if (ImGui::Checkbox("bind to every joint", &all))
    session::switch_candidates(&s, all ? rig::Candidates::kAllJoints : rig::Candidates::kBones);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("computed schemes may bind to every joint, not only those the file binds vertices to");
  if (rig::scheme_info(s.session.scheme()).work == rig::SchemeWork::kFile) {
    ImGui::TextDisabled("weights from the file, %zu vertices", s.session.rig().vertex_count());
  } else {
    ImGui::Text("computed in %.2f ms, %zu vertices", s.session.last_compute_ms(), s.session.rig().vertex_count());
  }
  // The current scheme against the file's weights (rigscope compare's first figures), on a line
  // that is there for every scheme.
  const size_t current = static_cast<size_t>(s.session.scheme());
  if (current < s.report.schemes.size() && s.report.schemes[current].vs_authored_known) {
    const rig::WeightDifference& d = s.report.schemes[current].vs_authored;
    ImGui::Text("vs authored: L1 %.3f, dominant %.0f%%", d.mean_l1, 100.0 * d.dominant_agreement);
  } else {
    ImGui::TextDisabled(s.report.has_authored_weights ? "vs authored: (the authored weights)"
                                                      : "vs authored: none in the file");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "mean L1 distance to the file's weights over distinct positions (0 the same, 2 disjoint) and the share of "
        "positions with the same dominant joint; the 'difference to authored' view paints it, A switches to the "
        "authored weights and back, rigscope compare gives the rest (docs/WEIGHTS.md)");

  ImGui::Separator();
  const render::ViewModeInfo& view = render::view_mode_info(s.session.view_mode());
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("view").x - ImGui::GetStyle().ItemInnerSpacing.x);
  const bool choosing = ImGui::BeginCombo("view", view.label);
  g_geometry.view_combo = last_item_rect();
  if (choosing) {
    for (const render::ViewModeInfo& row : render::view_modes())
      if (ImGui::Selectable(row.label, row.id == view.id)) s.session.set_view_mode(row.id);
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(!view.uses_joint);
  bool dark = s.session.dark_zero_weight();
  if (ImGui::Checkbox("zero weight dark", &dark)) s.session.set_dark_zero_weight(dark);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("heatmap: draw vertices with no weight on the joint dark, not blue");
  ImGui::SameLine();
  const int painted = s.session.painted_joint();
  if (s.selected_joint() < 0 && painted >= 0) {
    // Cut to what is left of the line ("..."); the tooltip has the whole name.
    const char* name = s.session.rig().skeleton.names[static_cast<size_t>(painted)].c_str();
    char shown[128];
    elide_to_width(name, ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("()").x, shown, sizeof shown);
    ImGui::TextDisabled("(%s)", shown);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: the joint with the most weighted vertices; select a joint for another", name);
  } else {
    ImGui::TextDisabled(" ");
  }
  ImGui::EndDisabled();

  ImGui::Separator();
  statistics(s);
  ImGui::End();
}

}  // namespace ui
