#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "rig/plural.h"
#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"
#include "ui/wrap_text.h"

namespace ui {

namespace {

// The panel's own scratch: the name filter typed into it, the "deforming only" toggle, and the
// hovered joint's ancestors and path for its tooltip (grown to the deepest path once, then reused).
struct SkeletonPanel {
  std::string filter;
  bool deforming_only = false;
  std::vector<int> chain;
  std::string path;
};

SkeletonPanel& skeleton_panel() {
  static SkeletonPanel panel;
  return panel;
}

// A path longer than this many joints shows its first kPathHead and last kPathTail (a 300-joint
// chain would fill the screen).
constexpr size_t kPathHead = 3, kPathTail = 12;

// The tooltip of joint `joint`'s row: its whole name, its path from the root, and the vertices it
// weights under the current scheme.
void joint_tooltip(SkeletonPanel& p, const session::EditorState& s, int joint) {
  const rig::Skeleton& sk = s.session.rig().skeleton;
  p.chain.clear();
  for (int j = joint; j >= 0; j = sk.parents[static_cast<size_t>(j)]) p.chain.push_back(j);
  p.path.clear();
  const size_t n = p.chain.size();
  for (size_t from_root = 0; from_root < n; ++from_root) {
    if (n > kPathHead + kPathTail && from_root == kPathHead) {
      char skipped[48];
      std::snprintf(skipped, sizeof skipped, "... (%zu more) / ", n - kPathHead - kPathTail);
      p.path += skipped;
      from_root = n - kPathTail;
    }
    p.path += sk.names[static_cast<size_t>(p.chain[n - 1 - from_root])];
    if (from_root + 1 < n) p.path += " / ";
  }
  const uint32_t count = s.session.weighted_vertex_counts()[static_cast<size_t>(joint)];
  const float width = ImGui::GetFontSize() * 32.0f;
  ImGui::BeginTooltip();
  text_wrapped_at_spaces(sk.names[static_cast<size_t>(joint)].c_str(), nullptr, width);
  ImGui::Separator();
  ImGui::TextDisabled("path (depth %zu):", n - 1);
  text_wrapped_at_spaces(p.path.data(), p.path.data() + p.path.size(), width);
  ImGui::Separator();
  if (count > 0)
    ImGui::Text("weights %u %s (%s)", count, rig::plural(count, "vertex", "vertices"),
                rig::scheme_info(s.session.scheme()).label);
  else
    ImGui::Text("weights no vertex (%s)", rig::scheme_info(s.session.scheme()).label);
  if (!sk.is_bone(joint)) ImGui::TextDisabled("not a bone in the file");
  ImGui::EndTooltip();
}

// One row: the joint's name as a tree node (`flags` say leaf, open, selected), its weighted-vertex
// count after it, and its tooltip on hover. Returns whether the node is open.
bool joint_row(SkeletonPanel& p, session::EditorState& s, int joint, ImGuiTreeNodeFlags flags) {
  const rig::Skeleton& sk = s.session.rig().skeleton;
  if (joint == s.selected_joint()) flags |= ImGuiTreeNodeFlags_Selected;
  // The label is formatted, not parsed: a name with "##" in it is shown whole.
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(joint)), flags, "%s",
                                      sk.names[static_cast<size_t>(joint)].c_str());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) session::select_joint(&s, joint);
  const bool hovered = ImGui::IsItemHovered();
  ImGui::SameLine();
  ImGui::TextDisabled("%u", s.session.weighted_vertex_counts()[static_cast<size_t>(joint)]);
  if (hovered) joint_tooltip(p, s, joint);
  return open;
}

}  // namespace

void draw_skeleton_panel(session::EditorState& s) {
  SkeletonPanel& p = skeleton_panel();
  if (!place_next(Slot::kSkeleton)) return;
  ImGui::Begin("Skeleton", nullptr, kPanelFlags);
  if (!s.session.loaded()) {
    ImGui::End();
    return;
  }
  const rig::Skeleton& sk = s.session.rig().skeleton;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##filter", "filter joints by name", &p.filter);
  ImGui::Checkbox("deforming only", &p.deforming_only);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Show only the joints that weight a vertex under the current scheme;\n"
        "the others are left out and their children move up.\n"
        "The number after each name is how many vertices it weights.");
  const session::JointRows& rows = p.deforming_only ? s.deforming_rows : s.joint_rows;
  ImGui::SameLine();
  ImGui::TextDisabled("%zu/%d", rows.joints.size(), sk.joint_count());

  // Names stay whole however deep the joint: the tree scrolls sideways, and each row's tooltip
  // holds the name and its path.
  ImGui::BeginChild("tree", ImVec2(0.0f, 0.0f), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::PushStyleVar(ImGuiStyleVar_IndentSpacing, ImGui::GetFontSize());
  const int row_count = static_cast<int>(rows.joints.size());
  if (!p.filter.empty()) {
    for (int r = 0; r < row_count; ++r) {
      const int j = rows.joints[static_cast<size_t>(r)];
      if (sk.names[static_cast<size_t>(j)].find(p.filter) == std::string::npos) continue;
      joint_row(p, s, j,
                ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen | ImGuiTreeNodeFlags_SpanAvailWidth);
    }
  } else {
    // Rows in pre-order with depths: walk them once, pushing a tree level per open node.
    int open_levels = 0;
    for (int r = 0; r < row_count; ++r) {
      const int depth = rows.depths[static_cast<size_t>(r)];
      if (depth > open_levels) continue;  // inside a closed node
      while (open_levels > depth) {
        ImGui::TreePop();
        --open_levels;
      }
      const bool leaf = r + 1 >= row_count || rows.depths[static_cast<size_t>(r + 1)] <= depth;
      ImGuiTreeNodeFlags flags =
          ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_DefaultOpen;
      if (leaf) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
      const bool open = joint_row(p, s, rows.joints[static_cast<size_t>(r)], flags);
      if (open && !leaf) ++open_levels;
    }
    while (open_levels-- > 0) ImGui::TreePop();
  }
  ImGui::PopStyleVar();
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ui
