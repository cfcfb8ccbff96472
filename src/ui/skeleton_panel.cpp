#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "rig/plural.h"
#include "session/editor_state.h"
#include "ui/elide_text.h"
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

// The least indentation per tree level, pixels: below it a level no longer reads as one.
constexpr float kMinIndent = 4.0f;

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

// One row, `indent` pixels in from the tree's left edge: the joint's name as a tree node (`flags`
// say leaf, open, selected), cut with "..." to leave room for its weighted-vertex count after
// it, and its tooltip (whole name, path, count) on hover. Returns whether the node is open. The
// node never pushes a tree level: the caller indents, so that a deep chain cannot push the rows
// past the column's edge.
bool joint_row(SkeletonPanel& p, session::EditorState& s, int joint, float indent, ImGuiTreeNodeFlags flags) {
  const rig::Skeleton& sk = s.session.rig().skeleton;
  if (joint == s.selected_joint()) flags |= ImGuiTreeNodeFlags_Selected;
  flags |= ImGuiTreeNodeFlags_NoTreePushOnOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
  char count[16];
  std::snprintf(count, sizeof count, "%u", s.session.weighted_vertex_counts()[static_cast<size_t>(joint)]);
  const ImGuiStyle& style = ImGui::GetStyle();
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + indent);
  // The label after the arrow (a font height plus frame padding) and before the count.
  const float room = ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() - 2.0f * style.FramePadding.x -
                     style.ItemSpacing.x - ImGui::CalcTextSize(count).x;
  char label[256];
  // The label is formatted, not parsed: a name with "##" in it is shown whole.
  elide_to_width(sk.names[static_cast<size_t>(joint)].c_str(), room, label, sizeof label);
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(joint)), flags, "%s", label);
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) session::select_joint(&s, joint);
  const bool hovered = ImGui::IsItemHovered();
  ImGui::SameLine();
  ImGui::TextDisabled("%s", count);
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

  // The tree fits the column however deep the rig: a name too long for its row is cut ("...")
  // and whole in the row's tooltip with its path, and the indentation per level shrinks (down to
  // kMinIndent) so that the deepest row is indented by at most half the tree's width; rows deeper
  // than that stay at that indentation.
  ImGui::BeginChild("tree", ImVec2(0.0f, 0.0f), false);
  const int row_count = static_cast<int>(rows.joints.size());
  if (!p.filter.empty()) {
    for (int r = 0; r < row_count; ++r) {
      const int j = rows.joints[static_cast<size_t>(r)];
      if (sk.names[static_cast<size_t>(j)].find(p.filter) == std::string::npos) continue;
      joint_row(p, s, j, 0.0f, ImGuiTreeNodeFlags_Leaf);
    }
  } else {
    int deepest = 0;
    for (int d : rows.depths) deepest = std::max(deepest, d);
    const float most = 0.5f * ImGui::GetContentRegionAvail().x;
    const float step =
        deepest > 0 ? std::clamp(most / static_cast<float>(deepest), kMinIndent, ImGui::GetFontSize()) : 0.0f;
    // Rows in pre-order with depths: a closed node hides the rows below it, up to the next row
    // at its depth or above.
    int closed_at = -1;  // the depth of the closed node whose subtree is being skipped
    for (int r = 0; r < row_count; ++r) {
      const int depth = rows.depths[static_cast<size_t>(r)];
      if (closed_at >= 0 && depth > closed_at) continue;
      closed_at = -1;
      const bool leaf = r + 1 >= row_count || rows.depths[static_cast<size_t>(r + 1)] <= depth;
      ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen;
      if (leaf) flags |= ImGuiTreeNodeFlags_Leaf;
      const float indent = std::min(step * static_cast<float>(depth), most);
      const bool open = joint_row(p, s, rows.joints[static_cast<size_t>(r)], indent, flags);
      if (!open && !leaf) closed_at = depth;
    }
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ui
