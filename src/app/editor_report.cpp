#include "app/editor_report.h"

#include <cstring>

#include <imgui.h>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>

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

}  // namespace

std::string editor_report_json(const session::EditorState& s, const session::ViewHit& hover, int frames,
                               const ui::Rect& viewport, int window_width, int window_height) {
  using nlohmann::json;
  json panels = json::object();
  for (const char* name :
       {"Scene", "Skeleton", "Open", "View", "Timeline", "Weights", "Joint", "Vertex", "Help", "Legend"}) {
    const ImGuiWindow* w = ImGui::FindWindowByName(name);
    if (w && w->Active) panels[name] = rect_json(w);
  }
  const ImGuiWindow* tooltip = ImGui::FindWindowByName("##Tooltip_00");
  const ImGuiWindow* tree = skeleton_tree();
  const bool loaded = s.session.loaded();
  const rig::Skeleton* skeleton = loaded ? &s.session.rig().skeleton : nullptr;
  json report = {
      {"source", loaded ? s.session.rig().source : std::string()},
      {"frames", frames},
      {"window", {window_width, window_height}},
      {"viewport", {viewport.x, viewport.y, viewport.width, viewport.height}},
      {"panels", panels},
      {"tooltip", tooltip && tooltip->Active ? rect_json(tooltip) : json()},
      {"skeleton_tree", tree ? json{{"rect", rect_json(tree)},
                                    {"content", {tree->ContentSize.x, tree->ContentSize.y}},
                                    {"scroll_max", {tree->ScrollMax.x, tree->ScrollMax.y}}}
                             : json()},
      {"selected_joint",
       skeleton && s.selected_joint() >= 0 ? json(skeleton->names[static_cast<size_t>(s.selected_joint())]) : json()},
      {"picked", s.picked.mesh >= 0 ? json{{"mesh", s.picked.mesh}, {"vertex", s.picked.vertex}} : json()},
      {"time_s", s.playback.time_s()},
      {"playing", s.playback.playing()},
      {"clip", s.session.clip()},
      {"scheme", rig::to_string(s.session.scheme())},
      {"view", render::to_string(s.session.view_mode())},
      {"skinning", rig::to_string(s.session.skinning_method())},
      {"show_help", s.show_help},
      {"camera", {{"yaw", s.camera.yaw()}, {"pitch", s.camera.pitch()}, {"distance", s.camera.distance()}}},
      {"hover", skeleton && hover.joint >= 0 ? json{{"joint", skeleton->names[static_cast<size_t>(hover.joint)]}}
                : hover.mesh >= 0            ? json{{"mesh", hover.mesh}, {"vertex", hover.vertex}}
                                             : json()},
  };
  return report.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace app
