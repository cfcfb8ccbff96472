#include "app/editor_report.h"

#include <cstring>

#include <imgui.h>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>

#include "ui/panels.h"

namespace app {

namespace {

nlohmann::json rect_json(const ImGuiWindow* w) {
  return {w->Pos.x, w->Pos.y, w->Size.x, w->Size.y};
}

// The Skeleton panel's child window "tree" (ImGui names it "Skeleton/tree_<id>"), or null.
const ImGuiWindow* skeleton_tree() {
  const ImGuiWindow* panel = ImGui::FindWindowByName("Skeleton");
  if (!panel || !panel->Active) return nullptr;
  for (const ImGuiWindow* child : panel->DC.ChildWindows)
    if (child->Active && std::strncmp(child->Name, "Skeleton/tree_", 14) == 0) return child;
  return nullptr;
}

// Whether `panel` or a child window inside it (a table's scrolling region) shows a horizontal
// scrollbar or holds content wider than its visible width: what a user would scroll sideways for.
bool overflows_x(const ImGuiWindow* panel) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  for (const ImGuiWindow* w : g.Windows) {
    if (w->RootWindow != panel || !w->Active) continue;
    if (w->ScrollbarX || w->ContentSize.x > w->ContentRegionRect.GetWidth() + 0.5f) return true;
  }
  return false;
}

}  // namespace

std::string editor_report_json(const session::EditorState& s, const session::ViewHit& hover, int frames,
                               int frames_with_model, const ui::Rect& viewport, int window_width, int window_height) {
  using nlohmann::json;
  json panels = json::object();
  json overflow = json::array();
  for (const char* name :
       {"Scene", "Skeleton", "Open", "View", "Timeline", "Weights", "Joint", "Vertex", "Help", "Legend"}) {
    const ImGuiWindow* w = ImGui::FindWindowByName(name);
    if (!w || !w->Active) continue;
    panels[name] = rect_json(w);
    if (overflows_x(w)) overflow.push_back(name);
  }
  json plots = json::object();
  for (int c = 0; c < rig::kChannelCount; ++c) {
    const ui::PlotGeometry& p = ui::joint_panel_plot(static_cast<rig::Channel>(c));
    if (!p.visible) continue;
    plots[rig::to_string(static_cast<rig::Channel>(c))] = {{"rect", {p.rect.x, p.rect.y, p.rect.width, p.rect.height}},
                                                           {"time_axis", {p.time0_x, p.time1_x}},
                                                           {"marker_y", p.marker_y}};
  }
  const ui::WeightsPanelGeometry& weights = ui::weights_panel_geometry();
  auto rect = [](const ui::Rect& r) { return json{r.x, r.y, r.width, r.height}; };
  const ImGuiWindow* tooltip = ImGui::FindWindowByName("##Tooltip_00");
  const ImGuiWindow* tree = skeleton_tree();
  const bool loaded = s.session.loaded();
  const rig::Skeleton* skeleton = loaded ? &s.session.rig().skeleton : nullptr;
  json hand = json::object();
  for (int j = 0; skeleton && j < skeleton->joint_count(); ++j) {
    if (!s.session.hand_posed(j)) continue;
    const glm::quat q = s.session.hand_rotation(j);
    hand[skeleton->names[static_cast<size_t>(j)]] = {q.x, q.y, q.z, q.w};
  }
  // The Weights panel's line: the current scheme against the authored weights, when known.
  json vs_authored;
  if (const session::SchemeReport* current = s.session.scheme_report(s.session.scheme());
      current && current->vs_authored_known) {
    const rig::DeformationDifference& d = current->deformation[static_cast<size_t>(s.session.skinning_method())];
    vs_authored = {{"mean_l1", current->vs_authored.mean_l1},
                   {"dominant_agreement", current->vs_authored.dominant_agreement},
                   {"share_l1_above_half", current->vs_authored.share_above_half},
                   {"deformation_skinning", rig::to_string(s.session.skinning_method())},
                   {"deformation_mean_percent", d.mean_percent},
                   {"deformation_max_percent", d.max_percent},
                   {"moved_over_1_percent", d.moved_over_1_percent}};
  }
  // The weight worker: what it computes, and what the cache holds for the loaded rig.
  json cached = json::array();
  for (const std::shared_ptr<const session::WeightSet>& set : s.session.cache().sets())
    cached.push_back({{"scheme", rig::to_string(set->key.scheme)},
                      {"candidates", set->key.candidates == rig::Candidates::kBones ? "bones" : "all"}});
  const bool computing = s.session.computing();
  json job = {{"running", computing ? json(rig::to_string(s.session.requested().scheme)) : json()},
              {"fraction", s.session.computation_fraction()},
              {"cancelled", s.session.cancelled_computations()},
              {"cached", cached},
              {"notes", s.session.weight_set().notes}};
  json report = {
      {"source", loaded ? s.session.rig().source : std::string()},
      {"frames", frames},
      {"frames_with_model", frames_with_model},
      {"window", {window_width, window_height}},
      {"viewport", {viewport.x, viewport.y, viewport.width, viewport.height}},
      {"panels", panels},
      {"tooltip", tooltip && tooltip->Active ? rect_json(tooltip) : json()},
      {"skeleton_tree", tree ? json{{"rect", rect_json(tree)},
                                    {"content", {tree->ContentSize.x, tree->ContentSize.y}},
                                    {"scroll_max", {tree->ScrollMax.x, tree->ScrollMax.y}}}
                             : json()},
      {"overflow_x", overflow},
      {"joint_plots", plots},
      {"weights_controls",
       {{"view_combo", rect(weights.view_combo)},
        {"statistics", rect(weights.statistics)},
        {"progress", rect(weights.progress)},
        {"cancel", rect(weights.cancel)},
        {"progress_line", rect(weights.progress_line)}}},
      {"weights_job", job},
      {"pose_controls",
       {{"save", rect(ui::pose_controls_geometry().save)}, {"load", rect(ui::pose_controls_geometry().load)}}},
      {"pose_path", s.pose_path},
      {"export_controls",
       {{"path", rect(ui::file_panel_geometry().export_path)},
        {"button", rect(ui::file_panel_geometry().export_button)}}},
      {"export_path", s.export_path},
      {"status", s.status},
      {"error", s.error},
      {"selected_joint",
       skeleton && s.selected_joint() >= 0 ? json(skeleton->names[static_cast<size_t>(s.selected_joint())]) : json()},
      {"picked", s.picked.mesh >= 0 ? json{{"mesh", s.picked.mesh}, {"vertex", s.picked.vertex}} : json()},
      {"time_s", s.playback.time_s()},
      {"playing", s.playback.playing()},
      {"clip", s.session.clip()},
      {"scheme", rig::to_string(s.session.scheme())},
      {"vs_authored", vs_authored},
      {"four_influence_moved", s.session.four_influence_moved()},
      {"settings",
       {{"max_influences", s.session.requested().settings.max_influences},
        {"prune", s.session.requested().settings.prune_below},
        {"voxel_resolution", s.session.requested().settings.voxel_resolution},
        {"voxel_smoothing", s.session.requested().settings.voxel_smoothing}}},
      {"view", render::to_string(s.session.view_mode())},
      {"skinning", rig::to_string(s.session.skinning_method())},
      // The Weights panel's warning (joints with non-uniform scale or shear, dual quaternions
      // only) and the lbs-dqs view's legend line.
      {"non_uniform_joints", s.session.palette().non_uniform_joints()},
      {"skinning_gap_max_percent", s.session.skinning_gap_max()},
      {"show_help", s.show_help},
      {"bind_pose", s.bind_pose},
      {"hand_pose", hand},
      {"camera", {{"yaw", s.camera.yaw()}, {"pitch", s.camera.pitch()}, {"distance", s.camera.distance()}}},
      {"hover", skeleton && hover.joint >= 0 ? json{{"joint", skeleton->names[static_cast<size_t>(hover.joint)]}}
                : hover.mesh >= 0            ? json{{"mesh", hover.mesh}, {"vertex", hover.vertex}}
                                             : json()},
  };
  return report.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace app
