#include <algorithm>
#include <cstdio>
#include <string>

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
  for (const rig::SchemeInfo& row : rig::schemes()) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(row.name);
    const session::SchemeReport* report = s.session.scheme_report(row.id);
    if (!report) {
      // Computed when first shown (each scheme when asked for, never all at a load).
      for (int c = 1; c < 6; ++c) {
        ImGui::TableNextColumn();
        ImGui::TextDisabled("-");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("not computed yet: choose the scheme to compute it");
      }
      continue;
    }
    const session::SchemeReport& r = *report;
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

// The line under the schemes: while weights are computed on the worker, a progress bar naming
// the scheme and a cancel button; otherwise what the shown scheme had to say (its notes: a
// fallback and how many vertices took it), or nothing. One line of the same height either way.
void progress_line(session::EditorState& s) {
  g_geometry.progress = g_geometry.cancel = Rect{};
  if (s.session.computing()) {
    const char* cancel = "cancel";
    const float button = ImGui::CalcTextSize(cancel).x + 2.0f * ImGui::GetStyle().FramePadding.x;
    char overlay[96];
    const float fraction = s.session.computation_fraction();
    std::snprintf(overlay, sizeof overlay, "%s %.0f%%", rig::scheme_info(s.session.requested().scheme).label,
                  100.0f * fraction);
    ImGui::ProgressBar(fraction, ImVec2(-button - ImGui::GetStyle().ItemSpacing.x, 0.0f), overlay);
    g_geometry.progress = last_item_rect();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("computing on a worker; the weights shown stay until the new ones are ready");
    ImGui::SameLine();
    if (ImGui::Button(cancel)) session::cancel_weights(&s);
    g_geometry.cancel = last_item_rect();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("stop computing; keep the weights shown");
    return;
  }
  const std::string& notes = s.session.weight_set().notes;
  ImGui::AlignTextToFramePadding();
  if (notes.empty()) {
    ImGui::TextDisabled("no notes");
    return;
  }
  char shown[256];
  elide_to_width(notes.c_str(), ImGui::GetContentRegionAvail().x, shown, sizeof shown);
  ImGui::TextUnformatted(shown);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", notes.c_str());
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
  const bool computing = s.session.computing();
  const rig::Scheme pending = s.session.requested().scheme;
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    same_line_if_fits(radio_width(scheme.name));
    // The scheme being computed is marked by colour, not by another label, so nothing moves.
    const bool marked = computing && scheme.id == pending;
    if (marked) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
    // A click on the scheme shown while another computes cancels that and keeps this one.
    if (ImGui::RadioButton(scheme.name, s.session.scheme() == scheme.id) &&
        (s.session.scheme() != scheme.id || computing))
      session::switch_scheme(&s, scheme.id);
    if (marked) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: %s%s%s", scheme.label, scheme.summary, scheme.slow ? " (may take seconds)" : "",
                        marked ? "; being computed, the weights shown stay until it is done" : "");
  }
  progress_line(s);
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
  const session::SchemeReport* current = s.session.scheme_report(s.session.scheme());
  if (current && current->vs_authored_known) {
    const rig::WeightDifference& d = current->vs_authored;
    ImGui::Text("vs authored: L1 %.3f, dominant %.0f%%", d.mean_l1, 100.0 * d.dominant_agreement);
  } else {
    ImGui::TextDisabled(s.session.has_authored_weights() ? "vs authored: (the authored weights)"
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
