#include <cstdio>
#include <string>

#include <imgui.h>

#include "session/editor_state.h"
#include "session/missing_parts.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

// Shows `text` whole, wrapped at the panel's right edge. Not TextWrapped("%s", ...): ImGui 1.86
// formats through a 3 KiB buffer and would cut a longer reason (a long path, an importer's
// message) short.
void show_wrapped(const std::string& text) {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text.data(), text.data() + text.size());
  ImGui::PopTextWrapPos();
}

}  // namespace

void draw_scene_panel(session::EditorState& s) {
  if (!place_next(Slot::kScene)) return;
  ImGui::Begin("Scene", nullptr, kPanelFlags);
  if (s.loader.busy()) {
    static const char kSpinner[] = "|/-\\";
    const int frame = static_cast<int>(s.loader.elapsed_s() * 8.0f) % 4;
    ImGui::Text("%c loading (%.1f s)", kSpinner[frame], s.loader.elapsed_s());
    show_wrapped(s.loader.source());
  }
  if (!s.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
    show_wrapped(s.error);
    ImGui::PopStyleColor();
  }
  if (!s.status.empty()) show_wrapped(s.status);
  if (!s.session.loaded()) {
    ImGui::TextDisabled("No model loaded.");
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  ImGui::Separator();
  ImGui::TextWrapped("%s", r.source.c_str());
  int bones = 0;
  for (int j = 0; j < r.skeleton.joint_count(); ++j) bones += r.skeleton.is_bone(j) ? 1 : 0;
  ImGui::Text("%zu meshes, %zu vertices, %zu triangles", r.meshes.size(), r.vertex_count(), r.triangle_count());
  ImGui::Text("%d joints (%d bones), %zu clips", r.skeleton.joint_count(), bones, r.clips.size());
  const char* missing[session::kMaxMissingParts];
  const int missing_count = session::missing_parts(r, missing);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.3f, 1));
  for (int i = 0; i < missing_count; ++i) ImGui::TextWrapped("%s", missing[i]);
  ImGui::PopStyleColor();
  if (ImGui::TreeNode("Meshes")) {
    for (const rig::Mesh& m : r.meshes) {
      ImGui::BulletText("%s: %zu vertices, %zu triangles", m.name.c_str(), m.vertex_count(), m.triangle_count());
      if (m.texture >= 0 && static_cast<size_t>(m.texture) < r.textures.size()) {
        const rig::Texture& t = r.textures[static_cast<size_t>(m.texture)];
        ImGui::Indent();
        ImGui::TextWrapped("texture %s, %d x %d", t.name.c_str(), t.width, t.height);
        ImGui::Unindent();
      }
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Clips")) {
    for (const rig::Clip& c : r.clips)
      ImGui::BulletText("%s: %.3f s, %.6g ticks at %.6g/s (file: %.6g), %d channels",
                        c.name.empty() ? "(unnamed)" : c.name.c_str(), c.duration_s, c.duration_ticks,
                        c.ticks_per_second, c.ticks_per_second_raw, c.channel_count());
    ImGui::TreePop();
  }
  char header[64];  // formatted here, not in a std::string: a frame allocates nothing
  std::snprintf(header, sizeof header, "Warnings (%zu)###warnings", r.warnings.size());
  if (ImGui::CollapsingHeader(header, r.warnings.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen)) {
    for (const rig::Diagnostic& d : r.warnings) {
      ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "[%s]", d.code.c_str());
      ImGui::SameLine();
      ImGui::TextWrapped("%s", d.message.c_str());
    }
  }
  ImGui::End();
}

}  // namespace ui
