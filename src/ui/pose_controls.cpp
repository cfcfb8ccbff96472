#include <imgui.h>
#include <imgui_stdlib.h>

#include "rig/euler.h"
#include "session/editor_state.h"
#include "ui/panels.h"

namespace ui {

namespace {

PoseControlsGeometry g_geometry;

}  // namespace

const PoseControlsGeometry& pose_controls_geometry() {
  return g_geometry;
}

void draw_pose_controls(session::EditorState& s) {
  const int j = s.selected_joint();
  if (!s.session.loaded() || j < 0) return;
  session::RigSession& session = s.session;
  const bool posed = session.hand_posed(j);
  if (!ImGui::CollapsingHeader("Pose by hand", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::BeginDisabled(s.bind_pose);
  const glm::quat q = session.hand_rotation(j);
  glm::vec3 euler = rig::euler_xyz_degrees(q);
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("XYZ deg").x - ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::DragFloat3("XYZ deg", &euler.x, 0.5f, -180.0f, 180.0f, "%.1f"))
    session.set_hand_rotation(j, rig::quat_from_euler_xyz_degrees(euler));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the joint's rotation on top of the clip, Euler XYZ in degrees (drag, or double-click to type)");
  float xyzw[4] = {q.x, q.y, q.z, q.w};
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("XYZ deg").x - ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::InputFloat4("quat", xyzw, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue))
    session.set_hand_rotation(j, glm::quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the same rotation as a quaternion x, y, z, w (Enter applies it)");
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!posed);
  if (ImGui::Button("reset joint")) session.clear_hand_rotation(j);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(session.hand_posed_count() == 0);
  if (ImGui::Button("reset all")) session.clear_hand_pose();
  ImGui::EndDisabled();
  ImGui::SameLine();
  // On the same line in both modes, so that nothing below moves when the bind pose is toggled.
  ImGui::TextDisabled(s.bind_pose ? "%d posed, hidden" : "%d posed", session.hand_posed_count());
  if (s.bind_pose && ImGui::IsItemHovered()) ImGui::SetTooltip("the bind pose shows no hand pose");

  // The pose file: every hand-posed joint by name, to stress the same joints on another run, in
  // `rigscope render --pose`, or on another model with the same joint names.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float buttons = ImGui::CalcTextSize("save").x + ImGui::CalcTextSize("load").x + 4.0f * style.FramePadding.x +
                        2.0f * style.ItemSpacing.x;
  ImGui::SetNextItemWidth(-buttons);
  ImGui::InputText("##pose_file", &s.pose_path);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the hand pose file (JSON, joints by name; docs/EDITOR.md), relative to the current folder");
  ImGui::SameLine();
  ImGui::BeginDisabled(s.pose_path.empty() || session.hand_posed_count() == 0);
  if (ImGui::Button("save")) s.pose_file_action = session::EditorState::PoseFileAction::kSave;
  g_geometry.save = last_item_rect();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("write the posed joints' rotations to the file (never over the model)");
  ImGui::SameLine();
  ImGui::BeginDisabled(s.pose_path.empty());
  if (ImGui::Button("load")) s.pose_file_action = session::EditorState::PoseFileAction::kLoad;
  g_geometry.load = last_item_rect();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("replace the hand pose by the file's");
}

}  // namespace ui
