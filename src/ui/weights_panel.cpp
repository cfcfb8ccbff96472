#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include <imgui.h>

#include "rig/plural.h"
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
  const ImVec2 at = ImGui::GetCursorScreenPos();
  g_geometry.progress_line = Rect{at.x, at.y, ImGui::GetContentRegionAvail().x, ImGui::GetFrameHeight()};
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

// The solving schemes' settings (rig::SchemeSettings) on one line that wraps in a narrow column,
// each field naming itself. A drag edits a copy; the session gets it when the drag ends, so one
// drag is one computation.
void settings_line(session::EditorState& s) {
  static rig::SchemeSettings edited;
  static bool editing = false;
  if (!editing) edited = s.session.requested().settings;
  bool active = false, done = false;
  // The next field, as wide as `sample`, on this line when it fits.
  const auto field = [&](const char* sample) {
    const float width = ImGui::CalcTextSize(sample).x + 2.0f * ImGui::GetStyle().FramePadding.x;
    same_line_if_fits(width);
    ImGui::SetNextItemWidth(width);
  };
  const auto track = [&](const char* tip) {
    active |= ImGui::IsItemActive();
    done |= ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s; for the solving schemes (heat, voxel): drag, or double-click to type", tip);
  };
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("max 8").x + 2.0f * ImGui::GetStyle().FramePadding.x);
  ImGui::DragInt("##max", &edited.max_influences, 0.05f, 1, 8, "max %d", ImGuiSliderFlags_AlwaysClamp);
  track("most influences kept per vertex, the largest, renormalised (--max-influences)");
  field("prune 0.000");
  ImGui::DragFloat("##prune", &edited.prune_below, 0.0005f, 0.0f, 0.5f, "prune %.3f", ImGuiSliderFlags_AlwaysClamp);
  track("weights below this share of a vertex's sum are dropped (--prune)");
  field("voxels 1024");
  ImGui::DragInt("##voxels", &edited.voxel_resolution, 0.5f, 0, 1024,
                 edited.voxel_resolution == 0 ? "voxels auto" : "voxels %d", ImGuiSliderFlags_AlwaysClamp);
  track("voxel: cells along the model's longest side; auto chooses from its size (--voxel-resolution)");
  field("smooth 16");
  ImGui::DragInt("##smooth", &edited.voxel_smoothing, 0.05f, 0, 16, "smooth %d", ImGuiSliderFlags_AlwaysClamp);
  track("voxel: smoothing passes over the mesh's edges after binding (--voxel-smoothing)");
  editing = active;
  if (done && edited != s.session.requested().settings) session::switch_settings(&s, edited);
}

// One line of text cut to the panel's width ("..."), the whole of it in the tooltip with `tip`.
// Allocates nothing.
void fitted_line(const char* text, const char* tip) {
  char shown[256];
  elide_to_width(text, ImGui::GetContentRegionAvail().x, shown, sizeof shown);
  ImGui::TextUnformatted(shown);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", text, tip);
}

// One line under the skinning methods, there for every method so nothing below moves: under dual
// quaternions the joints with non-uniform scale or shear at this pose (a warning: they are
// applied linearly, as linear blend does), greyed otherwise.
void scale_line(const session::EditorState& s) {
  const char* tip =
      "dual quaternions blend rotations and translations; each joint's scale and shear is split off and "
      "blended linearly before them (Kavan et al. 2008), so a joint that scales non-uniformly deforms there as "
      "under linear blend";
  const int stretched = s.session.palette().non_uniform_joints();
  if (s.session.skinning_method() != rig::SkinningMethod::kDualQuaternion || stretched == 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    fitted_line(s.session.skinning_method() == rig::SkinningMethod::kDualQuaternion ? "scale: uniform on every joint"
                                                                                    : "scale: blended with rotation",
                tip);
  } else {
    char line[96];
    std::snprintf(line, sizeof line, "%d %s non-uniformly", stretched,
                  rig::plural(static_cast<size_t>(stretched), "joint scales", "joints scale"));
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));  // the warning amber
    fitted_line(line, tip);
  }
  ImGui::PopStyleColor();
}

// The scheme shown against the file's weights: rigscope compare's figures, on three lines that
// are there for every scheme (greyed when there is nothing to compare).
void comparison_lines(const session::EditorState& s) {
  const session::SchemeReport* current = s.session.scheme_report(s.session.scheme());
  if (!current || !current->vs_authored_known) {
    ImGui::TextDisabled(s.session.has_authored_weights() ? "vs authored: (the authored weights)"
                                                         : "vs authored: none in the file");
    ImGui::TextDisabled("deformed: -");
    ImGui::TextDisabled("differs most: -");
    return;
  }
  const rig::WeightDifference& d = current->vs_authored;
  char line[256];
  std::snprintf(line, sizeof line, "vs authored: L1 %.3f, dominant %.0f%%, %.0f%% > 0.5", d.mean_l1,
                100.0 * d.dominant_agreement, 100.0 * d.share_above_half);
  fitted_line(line,
              "mean L1 distance to the file's weights over distinct positions (0 the same, 2 disjoint), the share of "
              "positions with the same dominant joint and of those more than 0.5 apart; the 'difference to "
              "authored' view paints it, A switches to the authored weights and back (docs/WEIGHTS.md)");
  const rig::SkinningMethod method = s.session.skinning_method();
  const rig::DeformationDifference& m = current->deformation[static_cast<size_t>(method)];
  std::snprintf(line, sizeof line, "deformed (%s): %.2f%% mean, %.2f%% max, %zu > 1%%", rig::to_string(method),
                m.mean_percent, m.max_percent, m.moved_over_1_percent);
  fitted_line(line,
              "distance between the vertices skinned with these weights and with the file's, both by the skinning "
              "method chosen above, over every clip at 30 poses per second, in % of the model's height: mean, "
              "maximum, and the positions that move apart by more than 1% at some pose");
  char most[512] = "differs most:";
  size_t used = std::strlen(most);
  const rig::Skeleton& skeleton = s.session.rig().skeleton;
  for (size_t k = 0; k < d.joints.size() && k < 5 && used < sizeof most; ++k) {
    const int n = std::snprintf(most + used, sizeof most - used, "%s %s %.0f", k ? "," : "",
                                skeleton.names[d.joints[k].joint].c_str(), d.joints[k].l1);
    if (n < 0) break;
    used += static_cast<size_t>(n);
  }
  fitted_line(most, "per joint, the L1 distance of its weight summed over the positions");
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
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (--skinning=%s, Q switches)", method.summary, method.name);
  }
  scale_line(s);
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
  settings_line(s);
  comparison_lines(s);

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
