#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

// The panel's own scratch: the name filter typed into it.
std::string& skeleton_filter() {
  static std::string filter;
  return filter;
}

}  // namespace

void draw_skeleton_panel(session::EditorState& s) {
  std::string& filter = skeleton_filter();
  if (!place_next(Slot::kSkeleton)) return;
  ImGui::Begin("Skeleton", nullptr, kPanelFlags);
  if (!s.session.loaded()) {
    ImGui::End();
    return;
  }
  const rig::Skeleton& sk = s.session.rig().skeleton;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##filter", "filter joints by name", &filter);
  const int selected = s.selected_joint();
  ImGui::BeginChild("tree");
  if (!filter.empty()) {
    for (int j = 0; j < sk.joint_count(); ++j) {
      if (sk.names[j].find(filter) == std::string::npos) continue;
      ImGui::PushID(j);
      if (ImGui::Selectable(sk.names[j].c_str(), j == selected)) session::select_joint(&s, j);
      ImGui::PopID();
    }
  } else {
    // Depth-first pre-order (checked by rig::validate) with depths: walk it once, pushing a tree
    // level per open node.
    int open_levels = 0;
    for (int j = 0; j < sk.joint_count(); ++j) {
      const int depth = s.joint_depth[j];
      if (depth > open_levels) continue;  // inside a closed node
      while (open_levels > depth) {
        ImGui::TreePop();
        --open_levels;
      }
      const bool leaf = j + 1 >= sk.joint_count() || s.joint_depth[j + 1] <= depth;
      ImGuiTreeNodeFlags flags =
          ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_DefaultOpen;
      if (leaf) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
      if (j == selected) flags |= ImGuiTreeNodeFlags_Selected;
      const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(j)), flags, "%s%s",
                                          sk.names[j].c_str(), sk.is_bone(j) ? "" : "  (no weights)");
      if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) session::select_joint(&s, j);
      if (open && !leaf) ++open_levels;
    }
    while (open_levels-- > 0) ImGui::TreePop();
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ui
