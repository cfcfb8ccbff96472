#include <imgui.h>

#include "rig/euler.h"
#include "session/editor_state.h"
#include "ui/panels.h"

namespace ui {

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
  ImGui::TextDisabled("%d posed", session.hand_posed_count());
  if (s.bind_pose) ImGui::TextDisabled("the bind pose shows no hand pose");
}

}  // namespace ui
